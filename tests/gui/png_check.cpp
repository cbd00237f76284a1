// png_check FILE WIDTH HEIGHT [series:I:MIN | band:MIN | heat:MIN ...]: checks a screenshot written
// by `bhadyn gui` or `bhadyn render` by content: the size, not blank (many colours), the palette's
// first series colour present (the plots), and dark text pixels in the top band. Checks given
// replace the series-colour one: at least MIN pixels of series colour I, or of the translucent
// band colour over white, or of the heat-map colour scale (near one of its 9 viridis stops).
// Exit 0 when all hold, 1 with the reason otherwise.
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>

#include "support/image_checks.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: png_check FILE WIDTH HEIGHT [series:I:MIN | band:MIN | heat:MIN ...]\n");
    return 2;
  }
  int w = 0;
  int h = 0;
  int n = 0;
  unsigned char* data = stbi_load(argv[1], &w, &h, &n, 4);
  if (data == nullptr) {
    std::fprintf(stderr, "%s: cannot read the PNG\n", argv[1]);
    return 1;
  }
  bhadyn::render::Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  namespace ts = bhadyn::test_support;
  const int want_w = std::atoi(argv[2]);
  const int want_h = std::atoi(argv[3]);
  const int colors = ts::distinct_colors(img);
  const long series = ts::count_color(img, bhadyn::render::series_color(0), 20, ts::whole(img));
  const long text = ts::count_dark(img, {0, 0, w, std::min(h, 60)});
  std::printf("%s: %dx%d, %d colours, %ld series-blue pixels, %ld dark pixels on top\n", argv[1], w,
              h, colors, series, text);
  if (w != want_w || h != want_h) return std::fprintf(stderr, "wrong size\n"), 1;
  if (colors < 20) return std::fprintf(stderr, "blank or nearly blank\n"), 1;
  if (argc == 4 && series < 200) return std::fprintf(stderr, "no plot series colour\n"), 1;
  if (text < 50) return std::fprintf(stderr, "no text at the top\n"), 1;
  for (int i = 4; i < argc; ++i) {
    int index = 0;
    long min = 0;
    bhadyn::render::Rgba c;
    if (std::sscanf(argv[i], "series:%d:%ld", &index, &min) == 2) {
      c = bhadyn::render::series_color(index);
    } else if (std::sscanf(argv[i], "band:%ld", &min) == 1) {
      c = ts::over_white(bhadyn::render::kBandColor);
    } else if (std::sscanf(argv[i], "heat:%ld", &min) == 1) {
      long found = 0;
      for (int k = 0; k <= 8; ++k)
        found += ts::count_color(img, bhadyn::render::color_scale(k / 8.0), 12, ts::whole(img));
      std::printf("  %s: %ld pixels of the colour scale\n", argv[i], found);
      if (found < min) return std::fprintf(stderr, "%s: only %ld pixels\n", argv[i], found), 1;
      continue;
    } else {
      return std::fprintf(stderr, "bad check '%s'\n", argv[i]), 2;
    }
    const long found = ts::count_color(img, c, 12, ts::whole(img));
    std::printf("  %s: %ld pixels of (%d, %d, %d)\n", argv[i], found, c.r, c.g, c.b);
    if (found < min) return std::fprintf(stderr, "%s: only %ld pixels\n", argv[i], found), 1;
  }
  return 0;
}
