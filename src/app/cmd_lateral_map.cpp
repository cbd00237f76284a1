// bhadyn lateral-map CASE: critical 1x rpm of the lowest lateral modes versus WOB (0 to the
// case's analysis.lateral_map.wob maximum, or to 95 % of the FE buckling WOB), with the buckling
// WOB where the first lateral frequency reaches zero.
// bhadyn lateral-map CASE --forced: the forced-response map instead, string rpm x WOB coloured by
// the maximum dynamic bending moment over the BHA: the same run and outputs as `bhadyn forced-map`
// (forced_cli.hpp), with its sweep options.

#include <filesystem>
#include <iostream>
#include <vector>

#include "bhadyn/basic/lateral_map.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/report/basic_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"
#include "forced_cli.hpp"

namespace bhadyn::app {

namespace {

struct LateralMapCli {
  CommonOptions common;
  int modes = 0;
  bool foundation = false;
  bool no_foundation = false;
  bool forced = false;
  int threads = 0;       // WOB points (or forced-map rows); 0 = every core
  ForcedCli forced_cli;  // --forced: its sweep options (common options are `common`)
};

int run_lateral_map(const LateralMapCli& cli) {
  if (cli.forced) {
    ForcedCli f = cli.forced_cli;
    f.threads = cli.threads;
    f.common = cli.common;
    return run_forced_map(f);
  }
  const model::Study study = load_case(cli.common);
  const units::UnitSystem system = display_units(cli.common, study);
  basic::LateralMapOptions options = basic::LateralMapOptions::from_study(study);
  if (cli.modes > 0) options.mode_count = cli.modes;
  options.threads = cli.threads;
  if (cli.foundation) options.modal.model.gravity_foundation = true;
  if (cli.no_foundation) options.modal.model.gravity_foundation = false;
  const study::Result result = study::run("lateral-map", study, options);
  const auto& r = result.get<basic::LateralMapResult>();

  if (cli.common.json_path != "-") std::cout << report::lateral_map_text(r, system);
  if (!cli.common.json_path.empty()) {
    write_json_output(cli.common, report::lateral_map_json(r).dump(2));
  }
  if (!cli.common.csv_dir.empty() && !r.points.empty()) {
    const std::filesystem::path dir(cli.common.csv_dir);
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "lateral_map.csv", report::lateral_map_table(r).to_csv(system));
  }
  if (!r.report.ok()) {
    std::cerr << "error: " << status_name(r.report.status) << ": " << r.report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "lateral-map", "Lateral critical speeds versus WOB, up to the FE buckling WOB", 21,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<LateralMapCli>();
      add_common_options(cmd, cli->common);
      cmd.add_option("--modes", cli->modes,
                     "Lateral modes per WOB (default: analysis.lateral_map.mode_count)")
          ->check(CLI::Range(1, 20));
      CLI::Option* on = cmd.add_flag(
          "--gravity-foundation", cli->foundation,
          "Pipe above the top stabilizer lies on the low side (q/r foundation; default: "
          "automatic, on above 5 deg inclination)");
      cmd.add_flag("--no-gravity-foundation", cli->no_foundation,
                   "No q/r foundation (automatic model top at the first wall contact)")
          ->excludes(on);
      cmd.add_flag("--forced", cli->forced,
                   "Forced-response map instead: string rpm x WOB coloured by the max "
                   "dynamic bending moment (as forced-map; takes its options below)");
      // The forced-map options; they mean nothing without --forced, and the modal
      // options nothing with it.
      add_threads_option(cmd, cli->threads);
      const std::size_t n = cmd.get_options().size();
      add_forced_sweep_options(cmd, cli->forced_cli);
      add_forced_map_options(cmd, cli->forced_cli);
      std::vector<CLI::Option*> all = cmd.get_options();
      CLI::Option* forced_flag = cmd.get_option("--forced");
      for (std::size_t i = n; i < all.size(); ++i) {
        all[i]->needs(forced_flag);
      }
      for (const char* modal : {"--modes", "--gravity-foundation", "--no-gravity-foundation"}) {
        cmd.get_option(modal)->excludes(forced_flag);
      }
      return [cli] { return run_lateral_map(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
