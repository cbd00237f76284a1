// bhadyn modal CASE: natural vibrations about the 3D static state.

#include <filesystem>
#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/pro/modal.hpp"
#include "bhadyn/report/pro_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

int run_modal(const CommonOptions& opts) {
  const model::Study study = load_case(opts);
  const study::Result result = study::run("modal", study);
  const auto& r = result.get<pro::ModalResult>();
  const units::UnitSystem system = display_units(opts, study);
  const bool quiet = opts.json_path == "-";
  // A failure is printed once, on stderr, below.
  if (!quiet && r.report.ok())
    std::cout << report::statics_summary(r.statics, system) << "\n"
              << report::modal_summary(r) << "\n";
  if (r.report.ok() && !quiet) {
    std::cout << "\n"
              << report::modal_mode_table(r).to_text(system) << "\n"
              << report::modal_critical_speed_table(r).to_text(system);
  }
  if (r.report.ok() && !opts.csv_dir.empty()) {
    const std::filesystem::path dir = opts.csv_dir;
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "modal_modes.csv", report::modal_mode_table(r).to_csv(system));
    io::write_file_atomic(dir / "modal_critical_speeds.csv",
                          report::modal_critical_speed_table(r).to_csv(system));
  }
  write_json_output(opts, report::modal_json(r).dump(2));
  if (!r.report.ok()) {
    std::cerr << "modal: " << status_name(r.report.status) << ": " << r.report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{
    Command{"modal", "Natural frequencies and mode shapes about the 3D static state (wall contact)",
            41, [](CLI::App& cmd) -> std::function<int()> {
              auto opts = std::make_shared<CommonOptions>();
              add_common_options(cmd, *opts);
              return [opts] { return run_modal(*opts); };
            }}};

}  // namespace

}  // namespace bhadyn::app
