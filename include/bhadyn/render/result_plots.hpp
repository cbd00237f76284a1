#pragma once
// Plot builders for analysis results. They take plain vectors in SI (not the analyses' Result
// structs, which are written in parallel), so that connecting an analysis is a few lines mapping
// its result fields to these inputs. Drilling conventions: distance from bit on the x axis of
// every BHA plot (with the schematic strip under it), rpm for critical speeds, units on every axis.

#include <optional>
#include <string>
#include <vector>

#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/model/operating.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/render/plot.hpp"
#include "bhadyn/render/schematic.hpp"

namespace bhadyn::render {

// One mode shape along the BHA.
struct ModeCurve {
  std::string label;                      // "Mode 1 lateral"
  double natural_frequency = 0.0;         // [rad/s]
  std::vector<double> distance_from_bit;  // [m]
  std::vector<double> amplitude;          // [-] normalised deflection
};
// Mode shapes against distance from bit, the legend giving each frequency in Hz and rpm (1x).
PlotSpec mode_shape_plot(const std::vector<ModeCurve>& modes,
                         const std::optional<BhaSchematic>& schematic, units::UnitSystem system);

// Critical-speed chart: x = rotary speed [rpm] over `speed_range` [rad/s], a stem per critical
// speed (model::CriticalSpeed: rpm = 60 f / k) at the height of its natural frequency [Hz], one
// series per multiple k, a shaded avoid band of +-band_fraction around each, and the operating
// speed.
PlotSpec critical_speed_plot(const std::vector<model::CriticalSpeed>& speeds,
                             const model::Range& speed_range, double operating_speed,
                             double band_fraction);

// Critical speed of one mode against WOB (lateral vibration map).
struct LateralMapCurve {
  std::string label;
  std::vector<double> wob;             // [N]
  std::vector<double> critical_speed;  // [rad/s]
};
PlotSpec lateral_map_plot(const std::vector<LateralMapCurve>& curves, double operating_wob,
                          double operating_speed, double band_fraction, units::UnitSystem system);

// Bending moment along the BHA (static or dynamic amplitude).
struct MomentCurve {
  std::string label;
  std::vector<double> distance_from_bit;  // [m]
  std::vector<double> moment;             // [N.m]
};
// `limit` [N.m] draws a horizontal limit line (0 = none).
PlotSpec bending_moment_plot(const std::vector<MomentCurve>& curves,
                             const std::optional<BhaSchematic>& schematic, double limit,
                             units::UnitSystem system);

// Whole-string axial and torsional natural frequencies (NATFREQ).
struct StringMode {
  std::string kind;                // "axial", "torsional"
  int number = 1;                  // 1-based within its kind
  double natural_frequency = 0.0;  // [rad/s]
};
// Stems per kind against mode number, with the band of bit excitation frequencies
// k x [speed_range] (k = excitation_multiple) shaded.
PlotSpec natfreq_plot(const std::vector<StringMode>& modes, const model::Range& speed_range,
                      int excitation_multiple);

// Linearised buckling loads.
struct BucklingLoad {
  std::string label;          // "Mode 1 (sinusoidal)"
  double critical_wob = 0.0;  // [N]
};
PlotSpec buckling_plot(const std::vector<BucklingLoad>& loads, double operating_wob,
                       units::UnitSystem system);

// The BHA itself: body and blade OD against distance from bit, the hole diameter, and the
// schematic strip under it.
PlotSpec bha_profile_plot(const model::Study& study, units::UnitSystem system);

}  // namespace bhadyn::render
