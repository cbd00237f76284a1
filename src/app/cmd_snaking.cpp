// bhadyn snaking CASE: Heisig-Neubert threshold rotary speed for lateral snaking of each section
// over a range of WOB (analysis.snaking).

#include <filesystem>
#include <iostream>

#include "bhadyn/analytic/snaking.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/report/analytic_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct SnakingCli {
  CommonOptions common;
  std::string mass;  // "" = analysis.snaking.mass
  bool tool_joint_clearance = false;
};

int run_snaking(const SnakingCli& cli) {
  const model::Study study = load_case(cli.common);
  const units::UnitSystem system = display_units(cli.common, study);
  analytic::SnakingOptions options = analytic::SnakingOptions::from(study);
  for (const model::SnakingMass m :
       {model::SnakingMass::kPipe, model::SnakingMass::kPipeAndInternalMud,
        model::SnakingMass::kWithAddedMass}) {
    if (cli.mass == analytic::snaking_mass_name(m)) options.mass = m;
  }
  if (cli.tool_joint_clearance) options.use_tool_joint_clearance = true;
  const study::Result result = study::run("snaking", study, options);
  const auto& r = result.get<analytic::SnakingResult>();
  const report::Table table = report::snaking_table(r);
  if (cli.common.json_path != "-") {
    std::cout << "Snaking threshold (Heisig-Neubert): "
              << (study.name.empty() ? cli.common.case_path : study.name)
              << "\nf_min = 1/(2 pi) sqrt(q/(r mu) - F^2/(4 EI mu)); 0 at the Paslay-Bogy load. "
                 "Mass per length: "
              << analytic::snaking_mass_name(r.mass) << ".\n\n"
              << table.to_text(system) << "\n"
              << r.report.message << "\n";
  }
  write_json_output(cli.common, report::snaking_json(r).dump(2));
  if (!cli.common.csv_dir.empty()) {
    std::filesystem::create_directories(cli.common.csv_dir);
    io::write_file_atomic(std::filesystem::path(cli.common.csv_dir) / "snaking.csv",
                          table.to_csv(system));
  }
  return r.report.ok() ? kExitOk : kExitNumerical;
}

const Registrar registrar{Command{
    "snaking", "Heisig-Neubert threshold rotary speed for lateral snaking, per section and WOB", 32,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<SnakingCli>();
      add_common_options(cmd, cli->common);
      cmd.add_option("--mass", cli->mass, "Vibrating mass per length")
          ->check(CLI::IsMember({"pipe", "pipe_and_internal_mud", "with_added_mass"}));
      cmd.add_flag("--tool-joint-clearance", cli->tool_joint_clearance,
                   "Radial clearance from the tool-joint OD where known");
      return [cli] { return run_snaking(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
