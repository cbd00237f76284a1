#pragma once
// Options and the map run shared by `bhadyn forced`, `bhadyn forced-map` and
// `bhadyn lateral-map --forced` (cmd_forced.cpp): one place that turns the case file and the CLI
// overrides into ForcedMapOptions and writes the map (text, --json, --csv forced_map.csv), so the
// two map commands cannot drift apart.

#include <string>

#include "bhadyn/pro/forced_options.hpp"
#include "commands.hpp"

namespace bhadyn::app {

struct ForcedCli {
  CommonOptions common;
  std::string rpm;
  std::string wob;
  std::string motor_rpm;
  std::string bit_force;      // "" = the case; bare number [N]
  std::string endurance;      // "" = the case; bare number [MPa]
  std::string threshold;      // "" = the case; bare number [N.m]
  double mud_damping = -2.0;  // [N.s/m2]
  double loss_factor = -1.0;
  bool profiles = true;
  int threads = 0;  // forced-map rows; 0 = every core
};

// --threads N of the maps (forced-map, lateral-map): threads over the rows / WOB points.
void add_threads_option(CLI::App& cmd, int& threads);

// --rpm, --bit-force, --endurance-limit, --threshold, --mud-damping, --loss-factor (not the
// common options).
void add_forced_sweep_options(CLI::App& cmd, ForcedCli& cli);
// --wob and --motor-rpm of the maps.
void add_forced_map_options(CLI::App& cmd, ForcedCli& cli);

// The forced map of the case (ForcedMapOptions::from_study + the overrides), printed and written
// as `bhadyn forced-map` does; returns the exit code.
int run_forced_map(const ForcedCli& cli);

}  // namespace bhadyn::app
