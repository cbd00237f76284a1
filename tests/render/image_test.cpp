// write_png is atomic: a PNG that exists survives a failed write (regression: stb's writer opened
// the target with "wb", so a write that failed part-way left a truncated file behind).

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/render/image.hpp"

namespace bhadyn::render {
namespace {

Image noise(int w, int h, unsigned seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  unsigned x = seed;
  for (std::uint8_t& b : img.rgba) {
    x = x * 1664525u + 1013904223u;  // LCG: incompressible enough for a large PNG
    b = static_cast<std::uint8_t>(x >> 24);
  }
  return img;
}

TEST(WritePng, ExistingPngSurvivesAFailedWrite) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bhadyn_png_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "plot.png";
  write_png(path, noise(16, 16, 1));
  const std::string before = io::read_file(path);
  ASSERT_GT(before.size(), 100u);

  // The file system refuses writes beyond 4 kB (RLIMIT_FSIZE: EFBIG, for root too); the new PNG
  // is about 256 kB.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_png(path, noise(256, 256, 2));
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("plot.png"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous_handler);

  EXPECT_TRUE(threw);
  EXPECT_EQ(io::read_file(path), before);  // byte for byte the old PNG
  // No temporary file is left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
    ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(WritePng, WritesAReadablePng) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "bhadyn_png_ok.png";
  write_png(path, noise(32, 8, 3));
  const std::string bytes = io::read_file(path);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  std::filesystem::remove(path);
}

TEST(WritePng, InconsistentImageIsRefused) {
  Image img;
  img.width = 4;
  img.height = 4;
  EXPECT_THROW(write_png(std::filesystem::temp_directory_path() / "bhadyn_bad.png", img),
               std::runtime_error);
}

}  // namespace
}  // namespace bhadyn::render
