// png_check FILE WIDTH HEIGHT [CHECK ...]: checks a screenshot written by `bhadyn gui` (script
// `screenshot`) or `bhadyn render --layout FILE.layout` by content. Always: the size, not blank
// (many colours) and dark text pixels in the top band. The plot checks are geometric: they read
// the panels' data -> pixel transforms from FILE.layout (render::layout_text) and look for a
// plotted value at the pixel it maps to, so a wrong plotted value fails them
// (docs/validation.md, "PNG tests"). P is the panel's index in drawing order, COLOR a palette
// series index, `line` (reference-line grey), `band` (the band colour over white) or `axis`.
//   at:P:COLOR:X:Y[:R]   a pixel of COLOR within 3 px (R px) of data point (X, Y); R for a point
//                        where other curves cross or an annotation dot covers the curve
//   not-at:P:COLOR:X:Y   no pixel of COLOR within 3 px of it (the value is not drawn elsewhere)
//   xline:P:COLOR:X      a vertical line of COLOR over most of the data area's height at X
//   xband:P:FROM:TO      the band colour between FROM and TO on x and not just outside
//   xtick:P:X / ytick:P:Y   an axis tick mark with a label at that axis value
//   heat:MIN             at least MIN pixels of the heat-map colour scale (9 viridis stops)
// Exit 0 when all hold, 1 with the reason otherwise, 2 on a usage error.
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/image_checks.hpp"

namespace {

namespace ts = bhadyn::test_support;
using bhadyn::render::Rgba;

std::vector<ts::PlotFrame> read_layout(const std::string& path) {
  std::vector<ts::PlotFrame> frames;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string word;
    ts::PlotFrame f;
    if (s >> word >> f.px0 >> f.py0 >> f.px1 >> f.py1 >> f.x_min >> f.x_max >> f.y_min >> f.y_max &&
        word == "panel") {
      frames.push_back(f);
    }
  }
  return frames;
}

bool parse_color(const std::string& name, Rgba& c, int& tolerance) {
  tolerance = 20;
  if (name == "line") {
    c = bhadyn::render::kMarkerLineColor;
  } else if (name == "band") {
    c = ts::over_white(bhadyn::render::kBandColor);
    tolerance = 3;
  } else if (name == "axis") {
    c = bhadyn::render::kAxisColor;
    tolerance = 60;
  } else {
    char* end = nullptr;
    const long i = std::strtol(name.c_str(), &end, 10);
    if (end == name.c_str() || *end != '\0') return false;
    c = bhadyn::render::series_color(static_cast<int>(i));
  }
  return true;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ':'))
    out.push_back(part);
  return out;
}

// One check; returns the reason it fails ("" when it holds), or "usage: ..." when malformed.
std::string check(const bhadyn::render::Image& img, const std::vector<ts::PlotFrame>& frames,
                  const std::string& arg) {
  const std::vector<std::string> a = split(arg);
  if (a.empty()) return "usage: empty check";
  const std::string& kind = a[0];
  if (kind == "heat" && a.size() == 2) {
    long found = 0;
    for (int k = 0; k <= 8; ++k)
      found += ts::count_color(img, bhadyn::render::color_scale(k / 8.0), 12, ts::whole(img));
    return found >= std::atol(a[1].c_str()) ? "" : "only " + std::to_string(found) + " pixels";
  }
  if (a.size() < 2) return "usage: no panel";
  const int p = std::atoi(a[1].c_str());
  if (p < 0 || p >= static_cast<int>(frames.size()))
    return "no panel " + a[1] + " in the layout (" + std::to_string(frames.size()) + " panels)";
  const ts::PlotFrame& f = frames[p];
  const auto num = [&](std::size_t i) { return std::atof(a[i].c_str()); };
  Rgba c;
  int tol = 20;
  if ((kind == "at" || kind == "not-at") && (a.size() == 5 || a.size() == 6)) {
    if (!parse_color(a[2], c, tol)) return "usage: colour " + a[2];
    const int radius = a.size() == 6 ? std::atoi(a[5].c_str()) : 3;
    const bool seen = ts::plotted_at(img, f, c, num(3), num(4), radius, tol);
    char where[96];
    std::snprintf(where, sizeof where, " at pixel (%.1f, %.1f)", f.px(num(3)), f.py(num(4)));
    if (kind == "at") return seen ? "" : std::string("no such pixel") + where;
    return seen ? std::string("a pixel of that colour") + where : "";
  }
  if (kind == "xline" && a.size() == 4) {
    if (!parse_color(a[2], c, tol)) return "usage: colour " + a[2];
    // Dashed lines cover about half the rows; a 1.5 px line is anti-aliased over two columns.
    const double share = ts::column_share(img, f, c, 2 * tol, f.px(num(3)));
    return share >= 0.35 ? "" : "only " + std::to_string(share) + " of the rows at that column";
  }
  if (kind == "xband" && a.size() == 4) {
    return ts::band_check(img, f, ts::over_white(bhadyn::render::kBandColor), num(2), num(3));
  }
  if (kind == "xtick" && a.size() == 3) return ts::x_tick_at(img, f, num(2)) ? "" : "no tick";
  if (kind == "ytick" && a.size() == 3) return ts::y_tick_at(img, f, num(2)) ? "" : "no tick";
  return "usage: bad check";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: png_check FILE WIDTH HEIGHT [CHECK ...] (see the source)\n");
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
  const int colors = ts::distinct_colors(img);
  const long text = ts::count_dark(img, {0, 0, w, std::min(h, 60)});
  const std::vector<ts::PlotFrame> frames = read_layout(std::string(argv[1]) + ".layout");
  std::printf("%s: %dx%d, %d colours, %ld dark pixels on top, %zu plot panels\n", argv[1], w, h,
              colors, text, frames.size());
  if (w != std::atoi(argv[2]) || h != std::atoi(argv[3]))
    return std::fprintf(stderr, "wrong size\n"), 1;
  if (colors < 20) return std::fprintf(stderr, "blank or nearly blank\n"), 1;
  if (text < 50) return std::fprintf(stderr, "no text at the top\n"), 1;
  int failed = 0;
  for (int i = 4; i < argc; ++i) {
    const std::string why = check(img, frames, argv[i]);
    if (why.rfind("usage:", 0) == 0) {
      std::fprintf(stderr, "bad check '%s': %s\n", argv[i], why.c_str());
      return 2;
    }
    std::printf("  %s: %s\n", argv[i], why.empty() ? "ok" : why.c_str());
    if (!why.empty()) {
      std::fprintf(stderr, "%s: %s\n", argv[i], why.c_str());
      ++failed;
    }
  }
  return failed == 0 ? 0 : 1;
}
