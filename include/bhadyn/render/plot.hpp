#pragma once
// A generic, data-driven 2D plot drawn with an ImDrawList: the same PlotSpec is shown in the GUI
// and exported as a PNG. Values are in display units (the builders convert from SI); each axis
// carries its label and unit, drawn as "Label [unit]".
//
//   PlotSpec spec;
//   spec.x = {"Distance from bit", "ft"};
//   spec.series.push_back({.label = "Mode 1", .x = xs, .y = ys});
//   draw_plot(ImGui::GetWindowDrawList(), min, max, spec);

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "bhadyn/render/heat_map.hpp"
#include "bhadyn/render/palette.hpp"
#include "bhadyn/render/schematic.hpp"
#include "bhadyn/render/ticks.hpp"

namespace bhadyn::render {

struct Axis {
  std::string label;            // "Distance from bit"
  std::string unit;             // "ft"; empty for dimensionless
  std::optional<double> min{};  // fixed bounds; otherwise from the data, rounded to ticks
  std::optional<double> max{};
  bool include_zero = false;  // extend the automatic range to 0
  bool reversed = false;      // values increase downwards / leftwards (TVD)
  std::string title() const { return unit.empty() ? label : label + " [" + unit + "]"; }
};

enum class SeriesStyle { kLine, kMarkers, kLineMarkers, kStems };
enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kCross };
enum class Dash { kSolid, kDashed, kDotted };

struct Series {
  std::string label{};  // legend entry; empty = not in the legend
  std::vector<double> x{};
  std::vector<double> y{};  // a non-finite x or y breaks a line (a gap)
  SeriesStyle style = SeriesStyle::kLine;
  int color_index = -1;         // palette index; -1 = the series' position
  std::optional<Rgba> color{};  // explicit colour, overrides color_index
  MarkerShape marker = MarkerShape::kCircle;
  Dash dash = Dash::kSolid;
  float line_width = 2.0f;   // [px] at scale 1
  float marker_size = 4.0f;  // [px] radius at scale 1
};

// The colour a series is drawn in: its explicit colour, else its palette index, else the palette
// colour of its position in PlotSpec::series.
inline Rgba drawn_color(const Series& s, int position) {
  if (s.color) return *s.color;
  return series_color(s.color_index >= 0 ? s.color_index : position);
}

enum class PlotAxisId { kX, kY };

// A shaded range of x (vertical strip) or of y (horizontal strip), e.g. a critical-speed band.
struct Band {
  PlotAxisId axis = PlotAxisId::kX;
  double from = 0.0;
  double to = 0.0;
  std::string label{};  // drawn at the top (x bands) or left (y bands) inside the band
  Rgba color = kBandColor;
  std::string legend{};  // a legend entry for the band (one per distinct text is shown)
};

// A vertical (axis kX: x = value) or horizontal (kY: y = value) reference line with a label.
struct MarkerLine {
  PlotAxisId axis = PlotAxisId::kX;
  double value = 0.0;
  std::string label{};
  Rgba color = kMarkerLineColor;
  Dash dash = Dash::kDashed;
};

// A shaded area between two curves over the same x (e.g. the avoid band around a critical-speed
// curve); drawn behind the series. A non-empty label gives it a legend entry.
struct FillBetween {
  std::vector<double> x{};
  std::vector<double> lower{};
  std::vector<double> upper{};
  std::string label{};
  Rgba color = kBandColor;
};

// A text at a data point, with a small dot at the point when `dot` is set.
struct Annotation {
  double x = 0.0;
  double y = 0.0;
  std::string text{};
  bool dot = true;
  Rgba color = kTextColor;
};

// kAuto picks the corner that hides the fewest data points (top right on ties), or goes outside
// to the right of the data area when the legend would take more than 40 % of its height.
enum class LegendPosition {
  kAuto,
  kTopRight,
  kTopLeft,
  kBottomRight,
  kBottomLeft,
  kOutsideRight,
  kNone
};

struct PlotSpec {
  std::string title;
  Axis x;
  Axis y;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<FillBetween> fills;
  std::vector<MarkerLine> lines;
  std::vector<Annotation> annotations;
  LegendPosition legend = LegendPosition::kAuto;
  bool equal_aspect = false;  // same scale on both axes (plan view)
  bool grid = true;
  // BHA plots: the schematic strip under the x axis; x is distance from bit, one x unit being
  // `schematic_x_unit` metres.
  std::optional<BhaSchematic> schematic;
  double schematic_x_unit = 1.0;
  // Cells coloured by value behind the series (no grid), with a colour bar right of the data
  // area (heat_map.hpp); its cell edges count towards the automatic axis ranges.
  std::optional<HeatMap> heat_map;
};

// Label placement (reference-line labels, band labels, annotations): each label takes the first
// free slot from its list of candidate positions (annotations: the four sides of the point, then
// rows further above and below with a leader line; vertical-line labels: right or left of the
// line in rows from the top; horizontal-line labels: above or below the line at either end;
// band labels: rows from the top inside the band), a slot being free when it lies inside the data
// area and overlaps neither an earlier label, an annotation's dot nor the legend. A label with no
// free slot becomes a legend entry instead (identical entries are shown once).
struct PlacedLabel {
  std::string text;
  ImVec2 min, max;         // its box in pixels (undefined when in_legend)
  bool in_legend = false;  // no room: shown as a legend entry
};

// Where things ended up, for callers (hit tests, GUI tooltips) and tests.
struct PlotLayout {
  ImVec2 area_min, area_max;  // the data area in pixels
  TickSet x_ticks, y_ticks;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;  // visible data range
  ImVec2 to_pixels(double x, double y) const;
  ImVec2 legend_min, legend_max;  // the legend box (empty when there is none)
  std::vector<PlacedLabel> labels;
};

struct PlotStyle {
  float scale = 1.0f;            // high-DPI factor for line widths, markers and margins
  ImFont* font = nullptr;        // nullptr = the current ImGui font
  float font_size = 0.0f;        // 0 = the font's own size
  float title_font_size = 0.0f;  // 0 = 1.15 x font_size
};

// Draws `spec` into the rectangle [min, max] (pixels). Needs a current ImGui context with a built
// font atlas. Returns the layout used.
PlotLayout draw_plot(ImDrawList* draw, ImVec2 min, ImVec2 max, const PlotSpec& spec,
                     const PlotStyle& style = {});

// The axis ranges draw_plot would use, without drawing (data bounds, fixed bounds, include_zero,
// rounded to nice ticks).
struct AxisRange {
  double lo = 0.0, hi = 1.0;
  TickSet ticks;
};
AxisRange axis_range(const PlotSpec& spec, PlotAxisId axis, int target_ticks = 6);

}  // namespace bhadyn::render
