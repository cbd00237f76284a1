// bhadyn buckling CASE: sinusoidal / helical buckling screen of every section at the operating WOB
// (Dawson-Paslay, helical factors, vertical heavy-column load) and the WOB at which each buckles.

#include <filesystem>
#include <iostream>
#include <map>

#include "bhadyn/analytic/buckling.hpp"
#include "bhadyn/basic/buckling.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/report/analytic_report.hpp"
#include "bhadyn/report/basic_report.hpp"
#include "bhadyn/study/analysis.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct BucklingCli {
  CommonOptions common;
  std::string wob;  // "" = operating.wob
  std::string helical = "chen_lin_cheatham";
  std::string vertical = "pinned_tension";
  bool tool_joint_clearance = false;
  bool fe = false;  // also the linearised FE buckling of the straight-hole model
};

int run_buckling(const BucklingCli& cli) {
  const model::Study study = load_case(cli.common);
  const units::UnitSystem system = display_units(cli.common, study);
  analytic::BucklingOptions options = analytic::BucklingOptions::from(study);
  if (!cli.wob.empty()) {
    // A bare number is in the case's force unit (klbf oilfield, kN si), as in the case file.
    options.wob = io::parse_option_quantity(
        cli.wob, units::Dimension::kForce,
        units::default_unit(units::Dimension::kForce, study.units).name, "--wob");
    if (options.wob < 0.0) throw InputError("option --wob", "must not be negative");
  }
  for (int c = 0; c < 4; ++c) {
    const auto h = static_cast<analytic::HelicalCriterion>(c);
    if (cli.helical == analytic::helical_criterion_name(h)) options.helical = h;
  }
  for (int c = 0; c < 5; ++c) {
    const auto v = static_cast<analytic::VerticalCondition>(c);
    if (cli.vertical == analytic::vertical_condition_name(v)) options.vertical = v;
  }
  if (cli.tool_joint_clearance) options.use_tool_joint_clearance = true;
  const study::Result result = study::run("buckling", study, options);
  const auto& r = result.get<analytic::BucklingResult>();
  const report::Table table = report::buckling_table(r);
  if (cli.common.json_path != "-") {
    std::cout << "Buckling screen: " << (study.name.empty() ? cli.common.case_path : study.name)
              << "\nAxial force: soft string, WOB minus buoyed weight along the trajectory, no "
                 "friction. Helical: "
              << analytic::helical_criterion_name(r.helical)
              << "; vertical hole: K = " << r.vertical_coefficient << " ("
              << analytic::vertical_condition_name(r.vertical) << ").\n\n"
              << table.to_text(system) << "\n"
              << r.report.message << "\n";
  }
  nlohmann::json json = report::buckling_json(r);
  bool ok = r.report.ok();
  if (cli.fe) {
    // The FE counterpart: (K_e + K_g(weight) + lambda K_g(WOB)) phi = 0 on the straight-hole
    // model (src/basic), with the supports and foundation settings of the case.
    const study::Result fe_result = study::run("fe-buckling", study);
    const auto& fe = fe_result.get<basic::BucklingResult>();
    if (cli.common.json_path != "-") std::cout << "\n" << report::buckling_text(fe, system);
    json["fe"] = report::buckling_json(fe);
    ok = ok && fe.report.ok();
  }
  write_json_output(cli.common, json.dump(2));
  if (!cli.common.csv_dir.empty()) {
    std::filesystem::create_directories(cli.common.csv_dir);
    io::write_file_atomic(std::filesystem::path(cli.common.csv_dir) / "buckling.csv",
                          table.to_csv(system));
  }
  return ok ? kExitOk : kExitNumerical;
}

const Registrar registrar{Command{
    "buckling", "Sinusoidal and helical buckling screen of every section at the operating WOB", 31,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<BucklingCli>();
      add_common_options(cmd, cli->common);
      cmd.add_option("--wob", cli->wob,
                     "Weight on bit, e.g. \"30 klbf\" or \"130 kN\"; a bare number is in the "
                     "case's unit (klbf oilfield, kN si) (default: operating.wob)");
      cmd.add_option("--helical", cli->helical, "Helical criterion")
          ->check(CLI::IsMember(
              {"chen_lin_cheatham", "wu_juvkam_wold", "mitchell_loading", "mitchell_unloading"}));
      cmd.add_option("--vertical", cli->vertical,
                     "Boundary conditions of the vertical-hole heavy-column load")
          ->check(CLI::IsMember({"clamped_free", "pinned_pinned", "pinned_guided", "fixed_pinned",
                                 "pinned_tension"}));
      cmd.add_flag("--tool-joint-clearance", cli->tool_joint_clearance,
                   "Radial clearance from the tool-joint OD where known");
      cmd.add_flag("--fe", cli->fe,
                   "Also solve the linearised FE buckling problem of the straight-hole model "
                   "(critical WOB and buckled shape)");
      return [cli] { return run_buckling(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
