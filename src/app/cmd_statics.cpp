// bhadyn statics CASE: 3D statics of the BHA in the curved hole with wall contact.

#include <filesystem>
#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/pro/statics.hpp"
#include "bhadyn/report/pro_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

int run_statics(const CommonOptions& opts, bool to_surface) {
  const model::Study study = load_case(opts);
  pro::StaticsOptions o = pro::StaticsOptions::from_study(study);
  if (to_surface) o.model_length = -1.0;
  const study::Result result = study::run("statics", study, o);
  const auto& r = result.get<pro::StaticsResult>();
  const units::UnitSystem system = display_units(opts, study);
  const bool quiet = opts.json_path == "-";
  // A failure is printed once, on stderr, below.
  if (r.report.ok() && !quiet) {
    std::cout << report::statics_summary(r, system) << "\n\n"
              << report::statics_bit_table(r).to_text(system) << "\n"
              << report::statics_contact_table(r).to_text(system) << "\n"
              << report::statics_node_table(r).to_text(system);
  }
  if (r.report.ok() && !opts.csv_dir.empty()) {
    const std::filesystem::path dir = opts.csv_dir;
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "statics_nodes.csv", report::statics_node_table(r).to_csv(system));
    io::write_file_atomic(dir / "statics_contacts.csv",
                          report::statics_contact_table(r).to_csv(system));
    io::write_file_atomic(dir / "statics_bit.csv", report::statics_bit_table(r).to_csv(system));
  }
  write_json_output(opts, report::statics_json(r).dump(2));
  if (!r.report.ok()) {
    std::cerr << "statics: " << status_name(r.report.status) << ": " << r.report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "statics",
    "3D statics with wall contact: deflection, side forces, bit side force and tilt, moments", 40,
    [](CLI::App& cmd) -> std::function<int()> {
      auto opts = std::make_shared<CommonOptions>();
      auto to_surface = std::make_shared<bool>(false);
      add_common_options(cmd, *opts);
      cmd.add_flag("--to-surface", *to_surface, "Model the whole string up to surface");
      return [opts, to_surface] { return run_statics(*opts, *to_surface); };
    }}};

}  // namespace

}  // namespace bhadyn::app
