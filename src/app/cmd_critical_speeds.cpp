// bhadyn critical-speeds CASE: straight-hole modal analysis of the BHA (lowest modes, classified
// lateral / axial / torsional) and the critical rotary speeds for 1x, bit and motor excitations,
// with avoid bands and the operating speed flagged.

#include <filesystem>
#include <iostream>

#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/report/basic_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct CriticalSpeedsCli {
  CommonOptions common;
  int modes = 0;             // 0 = from the case file
  double avoid_band = -1.0;  // < 0 = from the case file
  bool foundation = false;
  bool no_foundation = false;
  int max_modes = 0;  // 0 = basic::kMaxAutoModes
};

int run_critical_speeds(const CriticalSpeedsCli& cli) {
  const model::Study study = load_case(cli.common);
  const units::UnitSystem system = display_units(cli.common, study);
  basic::CriticalSpeedOptions options = basic::CriticalSpeedOptions::from_study(study);
  if (cli.modes > 0) options.modal.mode_count = cli.modes;
  if (cli.avoid_band >= 0.0) options.avoid_band = cli.avoid_band;
  if (cli.foundation) options.modal.model.gravity_foundation = true;
  if (cli.no_foundation) options.modal.model.gravity_foundation = false;
  if (cli.max_modes > 0) options.max_modes = cli.max_modes;
  const study::Result result = study::run("critical-speeds", study, options);
  const auto& r = result.get<basic::CriticalSpeedResult>();

  if (cli.common.json_path != "-") std::cout << report::critical_speeds_text(r, system);
  if (!cli.common.json_path.empty()) {
    write_json_output(cli.common, report::critical_speeds_json(r).dump(2));
  }
  if (!cli.common.csv_dir.empty() && r.report.ok()) {
    const std::filesystem::path dir(cli.common.csv_dir);
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "modes.csv", report::mode_table(r.modal).to_csv(system));
    io::write_file_atomic(dir / "critical_speeds.csv",
                          report::critical_speed_table(r).to_csv(system));
  }
  if (!r.report.ok()) {
    std::cerr << "error: " << report::critical_speeds_status_text(r, system) << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "critical-speeds",
    "Straight-hole natural frequencies and critical rotary speeds with avoid bands", 20,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<CriticalSpeedsCli>();
      add_common_options(cmd, cli->common);
      cmd.add_option("--modes", cli->modes,
                     "Minimum number of modes (default: analysis.modal.mode_count); more are "
                     "computed until the critical speeds are complete up to the required rpm")
          ->check(CLI::Range(1, basic::kMaxModeCount));
      cmd.add_option("--max-modes", cli->max_modes, "Cap of the automatic mode count (default 300)")
          ->check(CLI::Range(1, basic::kMaxModeCount));
      cmd.add_option("--avoid-band", cli->avoid_band,
                     "Avoid band as a fraction, 0.15 = +-15 % (default: analysis.modal.avoid_band)")
          ->check(CLI::Range(0.0, 0.99));
      CLI::Option* on = cmd.add_flag(
          "--gravity-foundation", cli->foundation,
          "Pipe above the top stabilizer lies on the low side (q/r foundation; default: "
          "automatic, on above 5 deg inclination)");
      cmd.add_flag("--no-gravity-foundation", cli->no_foundation,
                   "No q/r foundation (the model ends at the first wall contact above the top "
                   "stabilizer unless analysis.modal.model_length is set)")
          ->excludes(on);
      return [cli] { return run_critical_speeds(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
