#pragma once
// RGBA images read back from GL and written as PNG (stb_image_write).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bhadyn::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, 4 bytes per pixel
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// Reads the current GL context's colour buffer (glReadPixels), flips it to top-row-first and
// forces alpha to 255 (ImGui blends into a transparent clear colour otherwise).
Image read_framebuffer(int width, int height);

// The PNG file bytes of an image (stb_image_write); throws std::runtime_error on an empty image.
std::string encode_png(const Image& image);

// Writes a PNG atomically (io::write_file_atomic: a temporary file renamed over the target, so an
// existing file survives a failed write); throws std::runtime_error (InputError for the file
// system) naming the path when it cannot.
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace bhadyn::render
