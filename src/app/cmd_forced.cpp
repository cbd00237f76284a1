// bhadyn forced CASE: harmonic response about the 3D static state over a string-rpm sweep
// (imbalance, bent housing, motor rotor, axial bit excitation); resonance curve, profiles along
// the BHA, connection fatigue check.
// bhadyn forced-map CASE: the same over string rpm x WOB (or x motor rpm with --motor-rpm).

#include <filesystem>
#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/forced_map.hpp"
#include "bhadyn/pro/forced_response.hpp"
#include "bhadyn/report/forced_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"
#include "forced_cli.hpp"

namespace bhadyn::app {

namespace {

using units::Dimension;

// A non-negative quantity option, bare numbers in `bare_unit` (stated in --help).
double non_negative(const std::string& text, Dimension d, const char* bare_unit,
                    const std::string& option) {
  const double v = io::parse_option_quantity(text, d, bare_unit, option);
  if (v < 0.0) throw InputError("option " + option, "must not be negative, got \"" + text + "\"");
  return v;
}

void apply(const ForcedCli& cli, pro::ForcedOptions& o) {
  if (!cli.rpm.empty()) {
    o.rpm = io::parse_option_range(cli.rpm, Dimension::kAngularVelocity, "rpm", "--rpm");
  }
  if (!cli.bit_force.empty()) {
    o.bit_force_amplitude = non_negative(cli.bit_force, Dimension::kForce, "N", "--bit-force");
  }
  if (!cli.endurance.empty()) {
    o.endurance_limit =
        non_negative(cli.endurance, Dimension::kPressure, "MPa", "--endurance-limit");
  }
  if (!cli.threshold.empty()) {
    o.moment_threshold = non_negative(cli.threshold, Dimension::kMoment, "N.m", "--threshold");
  }
  if (cli.mud_damping > -2.0) o.mud_damping = cli.mud_damping;
  if (cli.loss_factor >= 0.0) o.loss_factor = cli.loss_factor;
}

void write_csv(const CommonOptions& opts, const std::string& name, const report::Table& t,
               units::UnitSystem system) {
  if (opts.csv_dir.empty()) return;
  std::filesystem::create_directories(opts.csv_dir);
  io::write_file_atomic((std::filesystem::path(opts.csv_dir) / name).string(), t.to_csv(system));
}

int run_forced(const ForcedCli& cli) {
  const model::Study study = load_case(cli.common);
  pro::ForcedOptions o = pro::ForcedOptions::from_study(study);
  apply(cli, o);
  o.keep_profiles = cli.profiles;
  const study::Result result = run_with_progress("forced", study, o, cli.common.json_path == "-");
  if (result.cancelled) return interrupted("forced");
  const auto& r = result.get<pro::ForcedResult>();
  const units::UnitSystem system = display_units(cli.common, study);
  if (cli.common.json_path != "-") std::cout << report::forced_text(r, system);
  write_json_output(cli.common, report::forced_json(r, cli.profiles).dump(1));
  write_csv(cli.common, "forced_sweep.csv", report::forced_sweep_table(r), system);
  write_csv(cli.common, "forced_connections.csv", report::forced_connection_table(r), system);
  const int peak = r.peak_index();
  if (peak >= 0 && !r.points[peak].nodes.empty()) {
    write_csv(cli.common, "forced_peak_profile.csv", report::forced_profile_table(r, peak), system);
  }
  if (!r.report.ok()) {
    std::cerr << "error: " << r.report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar forced_registrar{Command{
    "forced",
    "Forced response vs rpm: imbalance, bend, motor and bit excitation; dynamic bending "
    "moments along the BHA",
    60, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<ForcedCli>();
      add_common_options(cmd, cli->common);
      add_forced_sweep_options(cmd, *cli);
      auto no_profiles = std::make_shared<bool>(false);
      cmd.add_flag("--no-profiles", *no_profiles, "Leave the per-node profiles out of the JSON");
      return [cli, no_profiles] {
        cli->profiles = !*no_profiles;
        return run_forced(*cli);
      };
    }}};

const Registrar forced_map_registrar{Command{
    "forced-map", "Map of the max dynamic bending moment over string rpm x WOB (or x motor rpm)",
    61, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<ForcedCli>();
      add_common_options(cmd, cli->common);
      add_forced_sweep_options(cmd, *cli);
      add_forced_map_options(cmd, *cli);
      add_threads_option(cmd, cli->threads);
      return [cli] { return run_forced_map(*cli); };
    }}};

}  // namespace

void add_forced_sweep_options(CLI::App& cmd, ForcedCli& cli) {
  cmd.add_option("--rpm", cli.rpm,
                 "String speed sweep FROM:TO:STEP, e.g. 20:180:5 or \"2:3:0.1 Hz\"; bare "
                 "numbers in rpm (default: analysis.forced.rpm)");
  cmd.add_option("--bit-force", cli.bit_force,
                 "Axial bit force amplitude, e.g. \"5 klbf\" or \"20 kN\"; a bare number is in N");
  cmd.add_option("--endurance-limit", cli.endurance,
                 "Alternating bending stress limit at connections, e.g. \"30 ksi\"; a bare "
                 "number is in MPa");
  cmd.add_option("--threshold", cli.threshold,
                 "Dynamic bending moment threshold, e.g. \"20 kN.m\" or \"15000 ft.lbf\"; a bare "
                 "number is in N.m");
  cmd.add_option("--mud-damping", cli.mud_damping,
                 "Lateral mud damping per length [N.s/m2] (< 0: from the mud)");
  cmd.add_option("--loss-factor", cli.loss_factor, "Structural loss factor eta [-]");
}

void add_threads_option(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads,
                 "Threads (default: every core); the results are the same for any count")
      ->check(CLI::Range(1, 1024));
}

void add_forced_map_options(CLI::App& cmd, ForcedCli& cli) {
  cmd.add_option("--wob", cli.wob,
                 "WOB rows FROM:TO:STEP, e.g. \"10:40:5 klbf\"; bare numbers in kN (default: the "
                 "case)");
  cmd.add_option("--motor-rpm", cli.motor_rpm,
                 "Motor-speed rows FROM:TO:STEP instead of WOB; bare numbers in rpm");
}

int run_forced_map(const ForcedCli& cli) {
  const model::Study study = load_case(cli.common);
  pro::ForcedMapOptions o = pro::ForcedMapOptions::from_study(study);
  apply(cli, o.forced);
  if (!cli.threshold.empty()) o.moment_threshold = o.forced.moment_threshold;
  o.threads = cli.threads;
  if (!cli.wob.empty()) o.wob = io::parse_option_range(cli.wob, Dimension::kForce, "kN", "--wob");
  if (!cli.motor_rpm.empty()) {
    o.axis = pro::ForcedMapAxis::kMotorSpeed;
    o.motor_speed =
        io::parse_option_range(cli.motor_rpm, Dimension::kAngularVelocity, "rpm", "--motor-rpm");
  }
  const study::Result result =
      run_with_progress("forced-map", study, o, cli.common.json_path == "-");
  if (result.cancelled) return interrupted("forced-map");
  const auto& m = result.get<pro::ForcedMap>();
  const units::UnitSystem system = display_units(cli.common, study);
  if (cli.common.json_path != "-") std::cout << report::forced_map_text(m, system);
  write_json_output(cli.common, report::forced_map_json(m).dump(1));
  write_csv(cli.common, "forced_map.csv", report::forced_map_table(m), system);
  if (!m.report.ok()) {
    std::cerr << "error: " << m.report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

}  // namespace bhadyn::app
