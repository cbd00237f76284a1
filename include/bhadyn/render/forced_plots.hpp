#pragma once
// Plots of the forced (harmonic) response (pro/forced_response.hpp, pro/forced_map.hpp): the
// resonance curve, the dynamic bending moment along the BHA at one string speed and the
// rpm x WOB map. Like pro_plots.hpp they map the Result structs the CLI writes (bhadyn forced,
// bhadyn forced-map) to PlotSpecs in display units and run nothing.

#include <vector>

#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/render/plot.hpp"

namespace bhadyn::render {

// Max dynamic bending moment over the BHA against string rpm (all harmonic cases summed), with
// the 1x lateral critical speeds of the modes about the static state inside the sweep as dotted
// vertical lines, the operating rpm as a dashed line and the moment threshold
// (options.moment_threshold, when set) as a horizontal line. Failed sweep points are gaps.
PlotSpec resonance_curve_plot(const model::Study& study, const pro::ForcedResult& r,
                              units::UnitSystem system);

// Amplitude of the dynamic bending moment along the string at sweep point `point` (needs the
// node profiles, ForcedOptions::keep_profiles), with the schematic strip and the moment
// threshold; and the dynamic bending stress amplitude with the endurance limit (when set).
std::vector<PlotSpec> dynamic_moment_plots(const model::Study& study, const pro::ForcedResult& r,
                                           int point, units::UnitSystem system);

// The map: string rpm (x) against WOB or motor rpm (y), each cell coloured by the max dynamic
// bending moment (colour bar), the outline of the safe region (moment <= threshold, when set),
// the 1x lateral critical speeds of each row as markers and the operating point.
PlotSpec forced_map_plot(const model::Study& study, const pro::ForcedMap& m,
                         units::UnitSystem system);

// Index of the sweep point nearest to `speed` [rad/s] (-1 when there is none).
int nearest_point(const pro::ForcedResult& r, double speed);

}  // namespace bhadyn::render
