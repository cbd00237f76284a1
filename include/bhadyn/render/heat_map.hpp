#pragma once
// A heat map layer of a PlotSpec (plot.hpp): a grid of cells coloured by value with the viridis
// scale (palette.hpp), an optional outline of the region where value <= a threshold, and a colour
// bar with ticks right of the data area. Used by the forced-response map (rpm x WOB coloured by
// the maximum dynamic bending moment). Values are in display units, like everything in PlotSpec.
//
//   HeatMap h;
//   h.x_edges = {0, 10, 20};  h.y_edges = {0, 5, 10, 15};    // 2 columns, 3 rows
//   h.values = {1, 2,  3, 4,  5, 6};                          // row-major, row 0 = y_edges[0..1]
//   spec.heat_map = h;

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "bhadyn/render/palette.hpp"
#include "bhadyn/render/ticks.hpp"

namespace bhadyn::render {

struct PlotLayout;

struct HeatMap {
  std::vector<double> x_edges;  // columns + 1 cell edges along x, ascending
  std::vector<double> y_edges;  // rows + 1 cell edges along y, ascending
  std::vector<double> values;   // rows x columns, row-major; non-finite = no value (grey)
  std::optional<double> min{};  // colour range; default the finite data range
  std::optional<double> max{};
  std::string label;  // colour bar title, "Max dynamic bending moment"
  std::string unit;   // "ft.lbf"
  // Outline of the cells with value <= threshold (the safe region), drawn along every cell edge
  // between such a cell and one above the threshold or without a value.
  std::optional<double> threshold{};
  int rows() const;
  int columns() const;
  // The value of cell (row, column); NaN outside the grid.
  double value(int row, int column) const;
  // Position of v in the colour range, 0..1 (clamped); NaN for a non-finite v.
  double fraction(double v) const;
  // The colour range [lo, hi] actually used (min/max or the data range; lo < hi).
  std::pair<double, double> range() const;
};

// Cell edges around cell centres (the midpoints between neighbours, half a step beyond the ends),
// e.g. the edges of a map sampled at the sweep points.
std::vector<double> cell_edges(const std::vector<double>& centres);

// The edges of the threshold outline, as pixel segments (for drawing and for tests).
std::vector<std::pair<ImVec2, ImVec2>> threshold_outline(const HeatMap& h, const PlotLayout& L);

// Draws the cells (clipped to the data area of L) and the threshold outline.
void draw_heat_map(ImDrawList* draw, const PlotLayout& L, const HeatMap& h, float scale);

// Width of the colour bar with its tick labels and title column (pixels), and the bar itself in
// [min, max] (the bar spans the height of the data area; ticks from nice_ticks on the range).
float color_bar_width(const HeatMap& h, ImFont* font, float font_size, float scale);
void draw_color_bar(ImDrawList* draw, ImVec2 min, ImVec2 max, const HeatMap& h, ImFont* font,
                    float font_size, float scale);

}  // namespace bhadyn::render
