#include "bhadyn/render/image.hpp"

#include <GL/gl.h>
#include <stb_image_write.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "bhadyn/io/atomic_file.hpp"

namespace bhadyn::render {

Image read_framebuffer(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> raw(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  img.rgba.resize(raw.size());
  // GL's origin is the bottom-left corner; images start at the top row.
  for (int y = 0; y < height; ++y) {
    std::memcpy(img.rgba.data() + static_cast<std::size_t>(y) * row,
                raw.data() + static_cast<std::size_t>(height - 1 - y) * row, row);
  }
  for (std::size_t i = 3; i < img.rgba.size(); i += 4)
    img.rgba[i] = 255;
  return img;
}

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("empty or inconsistent image");
  }
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0) {
    throw std::runtime_error("cannot encode the PNG");
  }
  return png;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  // Encode in memory, then write through a temporary file renamed over the target (as the case
  // saves do): a failed write never leaves a truncated PNG where a good one was.
  std::string png;
  try {
    png = encode_png(image);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  io::write_file_atomic(path, png);
}

}  // namespace bhadyn::render
