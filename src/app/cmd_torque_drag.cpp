// bhadyn torque-drag CASE: hook load and surface torque rotating on and off bottom, pick-up and
// slack-off, from four 3D stiff-string statics of the whole string with wall friction.

#include <filesystem>
#include <iostream>
#include <memory>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/pro/torque_drag.hpp"
#include "bhadyn/report/torque_drag_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"
#include "forced_cli.hpp"

namespace bhadyn::app {

namespace {

struct TorqueDragCli {
  CommonOptions common;
  bool bha_only = false;
  int threads = 0;
};

int run_torque_drag(const TorqueDragCli& cli) {
  const model::Study study = load_case(cli.common);
  pro::TorqueDragOptions o = pro::TorqueDragOptions::from_study(study);
  if (cli.bha_only) o.statics.model_length = study.analysis.statics.model_length;
  o.threads = cli.threads;
  const bool quiet = cli.common.json_path == "-";
  if (!quiet) {
    std::cerr << "torque-drag: 4 statics ("
              << (o.statics.model_length < 0.0 ? "to surface" : "to the model top") << ") on "
              << model::thread_count(o.threads) << " thread(s)...\n";
  }
  const study::Result result = run_with_progress("torque-drag", study, o, quiet);
  if (result.cancelled) return interrupted("torque-drag");
  const auto& r = result.get<pro::TorqueDragResult>();
  const units::UnitSystem system = display_units(cli.common, study);
  if (!quiet) {
    std::cout << report::torque_drag_summary(r, system) << "\n\n"
              << report::torque_drag_table(r).to_text(system);
  }
  if (!cli.common.csv_dir.empty()) {
    const std::filesystem::path dir = cli.common.csv_dir;
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "torque_drag.csv", report::torque_drag_table(r).to_csv(system));
  }
  write_json_output(cli.common, report::torque_drag_json(r).dump(2));
  if (!r.report.ok()) {
    std::cerr << "torque-drag: " << status_name(r.report.status) << ": " << r.report.message
              << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "torque-drag",
    "Torque and drag: hook load and surface torque rotating on/off bottom, pick-up, slack-off", 41,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<TorqueDragCli>();
      add_common_options(cmd, cli->common);
      cmd.add_flag("--model-top", cli->bha_only,
                   "Loads at the top of the statics model (analysis.statics.model_length) "
                   "instead of surface");
      add_threads_option(cmd, cli->threads);
      return [cli] { return run_torque_drag(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
