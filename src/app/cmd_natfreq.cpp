// bhadyn natfreq CASE: axial and torsional natural frequencies of the whole string (exact
// continuum solution, undamped) and the critical rotary speeds for the bit's excitations.

#include <filesystem>
#include <iostream>

#include "bhadyn/analytic/natfreq.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/report/analytic_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct NatfreqCli {
  CommonOptions common;
  int modes = 0;  // 0 = from the case
  bool tool_joints = false;
  bool shapes = false;
};

void write_csv(const std::string& dir, const std::string& name, const report::Table& t,
               units::UnitSystem system) {
  std::filesystem::create_directories(dir);
  io::write_file_atomic(std::filesystem::path(dir) / name, t.to_csv(system));
}

int run_natfreq(const NatfreqCli& cli) {
  const model::Study study = load_case(cli.common);
  const units::UnitSystem system = display_units(cli.common, study);
  analytic::NatfreqOptions options = analytic::NatfreqOptions::from(study);
  if (cli.modes > 0) options.mode_count = cli.modes;
  if (cli.tool_joints) options.include_tool_joints = true;
  const study::Result result = study::run("natfreq", study, options);
  const auto& r = result.get<analytic::NatfreqResult>();

  if (cli.common.json_path != "-") {
    std::cout << "NATFREQ: " << (study.name.empty() ? cli.common.case_path : study.name) << "\n"
              << "Model: exact wave-equation transfer matrices per section, " << r.damping
              << " (critical-speed peaks are unbounded); mud: " << r.mud_model << ".\n\n"
              << report::natfreq_sections_table(r).to_text(system) << "\n"
              << report::natfreq_modes_table(r.axial, "axial").to_text(system) << "\n"
              << report::natfreq_modes_table(r.torsional, "torsional").to_text(system) << "\n"
              << report::critical_speeds_table(r).to_text(system) << "\n";
    if (cli.shapes) {
      for (const analytic::RodMode& m : r.axial.modes) {
        std::cout << report::mode_shape_table(m, "axial").to_text(system) << "\n";
      }
      for (const analytic::RodMode& m : r.torsional.modes) {
        std::cout << report::mode_shape_table(m, "torsional").to_text(system) << "\n";
      }
    }
    std::cout << "Status: " << status_name(r.report.status) << " (" << r.report.message << ")\n";
  }
  write_json_output(cli.common, report::natfreq_json(r).dump(2));
  if (!cli.common.csv_dir.empty()) {
    write_csv(cli.common.csv_dir, "natfreq_sections.csv", report::natfreq_sections_table(r),
              system);
    write_csv(cli.common.csv_dir, "natfreq_axial.csv",
              report::natfreq_modes_table(r.axial, "axial"), system);
    write_csv(cli.common.csv_dir, "natfreq_torsional.csv",
              report::natfreq_modes_table(r.torsional, "torsional"), system);
    write_csv(cli.common.csv_dir, "natfreq_critical_speeds.csv", report::critical_speeds_table(r),
              system);
    for (const analytic::RodMode& m : r.axial.modes) {
      write_csv(cli.common.csv_dir, "natfreq_axial_shape_" + std::to_string(m.number) + ".csv",
                report::mode_shape_table(m, "axial"), system);
    }
    for (const analytic::RodMode& m : r.torsional.modes) {
      write_csv(cli.common.csv_dir, "natfreq_torsional_shape_" + std::to_string(m.number) + ".csv",
                report::mode_shape_table(m, "torsional"), system);
    }
  }
  if (!r.report.ok()) {
    std::cerr << "error: numerical failure: " << r.report.message << " (last residual "
              << r.report.last_residual << ")\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "natfreq",
    "Axial and torsional natural frequencies of the string (exact, undamped) and critical speeds",
    30, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<NatfreqCli>();
      add_common_options(cmd, cli->common);
      cmd.add_option("--modes", cli->modes, "Modes of each kind (default: analysis.natfreq)")
          ->check(CLI::Range(1, 1000));
      cmd.add_flag("--tool-joints", cli->tool_joints,
                   "Include tool joints as an equivalent section (mass and stiffness)");
      cmd.add_flag("--shapes", cli->shapes, "Print the mode shapes along the string");
      return [cli] { return run_natfreq(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
