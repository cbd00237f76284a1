// bhadyn sweep STUDY.json: every variant of a design study (docs/file-format.md, "Study files")
// through the analyses asked for, on every core; one results table (CSV, JSON, HDF5) with a row
// per variant and the ranking by a criterion.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/study_file.hpp"
#include "bhadyn/report/sweep_report.hpp"
#include "bhadyn/study/sweep.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct SweepCli {
  std::string study_path;
  std::string analyses = "critical-speeds";
  std::string output_dir;
  std::string json_path;
  std::string rank_by;
  std::string units;
  int threads = 0;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

// "[3/48] sleeve at 13 ft: ok, margin 23.1 %, 0.12 s" on stderr.
void print_progress(const model::DesignOutcome& o, int done, int total) {
  std::ostringstream os;
  os << "[" << done << "/" << total << "] " << o.variant << ": "
     << model::design_status_name(o.status);
  if (o.status != model::DesignStatus::kOk) {
    os << ": " << (o.field.empty() ? "" : o.field + ": ") << o.message;
  } else if (std::isfinite(o.critical_speed_margin)) {
    os << ", margin " << units::format_number(100.0 * o.critical_speed_margin, 3) << " %";
  }
  os << " (" << units::format_number(o.seconds, 2) << " s)\n";
  std::cerr << os.str();
}

int run_sweep_command(const SweepCli& cli) {
  const model::DesignStudy design = io::load_design_study(cli.study_path);
  study::SweepOptions options;
  options.analyses = split(cli.analyses);
  options.rank_by = cli.rank_by;
  options.threads = cli.threads;
  options.validate(design);
  study::Progress progress;
  const model::DesignSweep sweep = study::run_sweep(
      design, options, progress, [](const model::DesignOutcome& o, int, int done, int total) {
        print_progress(o, done, total);
      });
  units::UnitSystem system = design.base.units;
  if (cli.units == "si") system = units::UnitSystem::kSi;
  if (cli.units == "oilfield") system = units::UnitSystem::kOilfield;
  if (cli.json_path != "-") std::cout << report::sweep_text(sweep, system);
  const std::string json = report::sweep_json(sweep).dump(1);
  if (cli.json_path == "-") std::cout << json << "\n";
  if (!cli.json_path.empty() && cli.json_path != "-") io::write_file_atomic(cli.json_path, json);
  if (!cli.output_dir.empty()) {
    const std::filesystem::path dir(cli.output_dir);
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "sweep.csv", report::sweep_table(sweep).to_csv(system));
    io::write_file_atomic(dir / "ranking.csv", report::sweep_ranking_table(sweep).to_csv(system));
    io::write_file_atomic(dir / "sweep.json", json + "\n");
    report::write_sweep_hdf5(sweep, dir / "sweep.h5");
  }
  bool bad_input = false, failed = false;
  for (const model::DesignOutcome& o : sweep.outcomes) {
    bad_input = bad_input || o.status == model::DesignStatus::kBadInput;
    failed = failed || o.status == model::DesignStatus::kFailed;
  }
  if (bad_input || failed) {
    std::cerr << "error: " << sweep.failed() << " of " << sweep.outcomes.size()
              << " variants did not run through (see the table)\n";
  }
  return bad_input ? kExitBadInput : failed ? kExitNumerical : kExitOk;
}

const Registrar registrar{Command{
    "sweep",
    "Design study: every variant of a study file through the analyses, ranked (on every core)", 90,
    [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<SweepCli>();
      cmd.add_option("STUDY", cli->study_path, "Study file (JSON), see docs/file-format.md")
          ->required();
      cmd.add_option("--analyses", cli->analyses,
                     "Comma-separated: critical-speeds, forced, statics (default critical-speeds)");
      cmd.add_option("-o,--output", cli->output_dir,
                     "Write sweep.csv, ranking.csv, sweep.json and sweep.h5 into DIR");
      cmd.add_option("--json", cli->json_path, "Write the results as JSON to PATH ('-' = stdout)");
      cmd.add_option("--rank-by", cli->rank_by,
                     "critical-margin, peak-moment, moment:SECTION, side-force, bit-side-force, "
                     "bit-tilt (default: critical-margin, else peak-moment, else side-force)");
      cmd.add_option("--threads", cli->threads, "Threads (default: every core)")
          ->check(CLI::Range(1, 1024));
      cmd.add_option("--units", cli->units, "Units of printed tables: oilfield or si")
          ->check(CLI::IsMember({"oilfield", "si"}));
      return [cli] { return run_sweep_command(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
