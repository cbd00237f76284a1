#pragma once
// Private to draw_plot (plot.cpp) and its label placement (plot_labels.cpp): the pen and sizes of
// one panel, legend entries, labels waiting for a place, and the placement of labels and legend.

#include <limits>
#include <string>
#include <vector>

#include "bhadyn/render/plot.hpp"

namespace bhadyn::render::detail {

struct Pen {
  ImDrawList* draw;
  ImFont* font;
  float size;
  float scale;
  ImVec2 text_size(const std::string& s) const {
    return font->CalcTextSizeA(size, std::numeric_limits<float>::max(), 0.0f, s.c_str());
  }
  void text(ImVec2 pos, Rgba c, const std::string& s, float font_size = 0.0f) const;
};

// Sizes of one panel from its style (pixels).
struct PanelMetrics {
  Pen pen;
  float fs;          // body font size
  float title_fs;    // title font size
  float s;           // high-DPI scale
  float pad;         // padding
  float tick_len;    // tick length
  float swatch;      // legend swatch width
  float legend_row;  // legend row height
  float row_h;       // label row height
};

// A legend entry: a series, a shaded area, or a label that found no room on the plot.
struct LegendItem {
  enum Kind { kSeries, kFill, kLine, kDot } kind = kSeries;
  std::string text;
  Rgba color;
  const Series* series = nullptr;  // kSeries
  Dash dash = Dash::kSolid;        // kLine
};

// A label waiting for a place: what it labels, where (pixels) and its size.
struct LabelRequest {
  enum Kind { kAnnotation, kVerticalLine, kHorizontalLine, kXBand, kYBand } kind = kAnnotation;
  std::string text;
  Rgba color;
  Dash dash = Dash::kSolid;
  ImVec2 at;    // the point, a point of the line, or the band's centre
  ImVec2 size;  // text size
  bool dot = false;
  Rgba band_color = kBandColor;
};

// Where the labels and the legend went.
struct LabelPlacement {
  std::vector<LegendItem> items;       // the legend: series and fills, then labels with no room
  std::vector<LabelRequest> requests;  // every label, in priority order
  std::vector<PlacedLabel> placed;     // one per request
  std::vector<bool> leader;            // one per request: drawn away from its point, with a line
  ImVec2 legend_min{0, 0}, legend_max{0, 0};  // empty when there is no legend
};

// Places the labels of `spec` (annotations, then reference-line labels, then band labels) in
// the data area of `layout` clear of each other and of the legend; a label with no room becomes
// a legend entry. The legend goes outside right (`legend_outside`), in its corner, or (kAuto) in
// the corner that hides the fewest data points.
LabelPlacement place_labels(const PlotSpec& spec, const PlotLayout& layout, const PanelMetrics& m,
                            bool legend_outside);

}  // namespace bhadyn::render::detail
