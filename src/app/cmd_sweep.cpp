// bhadyn sweep STUDY.json: every variant of a design study (docs/file-format.md, "Study files")
// through the analyses asked for, on every core, and over the ranks of an MPI job when started by
// mpirun (study/distributed.hpp); one results table (CSV, JSON, HDF5) with a row per variant and
// the ranking by a criterion, written by rank 0 only. Ctrl-C stops the sweep at the next analysis
// of each running variant, writes the finished ones and exits 130.

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/study_file.hpp"
#include "bhadyn/report/sweep_report.hpp"
#include "bhadyn/study/distributed.hpp"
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

// The sweep's progress, cancelled by Ctrl-C (SIGINT) and by mpirun's SIGTERM; the handlers only
// store into lock-free atomics.
study::Progress* g_progress = nullptr;
std::atomic<bool> g_interrupted{false};

extern "C" void on_sweep_signal(int signal) {
  if (signal == SIGTERM) study::request_termination();
  if (signal == SIGINT) g_interrupted.store(true);
  if (g_progress != nullptr) g_progress->cancel();
}

// Ctrl-C asks for a clean stop; a second Ctrl-C ends the process (SA_RESETHAND).
void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// "[3/48] sleeve at 13 ft: ok, margin 23.1 %, 0.12 s, ETA 4 s" on stderr (with "(rank 1)" after
// the name in an MPI job).
void print_progress(const model::DesignOutcome& o, int done, int total, int ranks,
                    std::chrono::steady_clock::time_point start) {
  std::ostringstream os;
  os << "[" << done << "/" << total << "] " << o.variant;
  if (ranks > 1) os << " (rank " << o.mpi_rank << ")";
  os << ": " << model::design_status_name(o.status);
  if (o.status != model::DesignStatus::kOk) {
    os << ": " << (o.field.empty() ? "" : o.field + ": ") << o.message;
  } else if (std::isfinite(o.critical_speed_margin)) {
    os << ", margin " << units::format_number(100.0 * o.critical_speed_margin, 3) << " %";
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  os << " (" << units::format_number(o.seconds, 2) << " s), ETA "
     << units::format_number(elapsed / done * (total - done), 2) << " s\n";
  std::cerr << os.str();
}

// The outputs of rank 0: the text (or JSON on stdout), --json PATH and -o DIR.
void write_outputs(const SweepCli& cli, const model::DesignSweep& sweep, units::UnitSystem system) {
  // The tables first, HDF5 last: a job terminated under MPI has about a second (mpirun's SIGKILL
  // follows its SIGTERM) to keep what it has.
  const std::string json = report::sweep_json(sweep).dump(1);
  std::filesystem::path dir;
  if (!cli.output_dir.empty()) {
    dir = cli.output_dir;
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "sweep.json", json + "\n");
    io::write_file_atomic(dir / "sweep.csv", report::sweep_table(sweep).to_csv(system));
    io::write_file_atomic(dir / "ranking.csv", report::sweep_ranking_table(sweep).to_csv(system));
  }
  if (!cli.json_path.empty() && cli.json_path != "-") io::write_file_atomic(cli.json_path, json);
  if (cli.json_path != "-") std::cout << report::sweep_text(sweep, system);
  if (cli.json_path == "-") std::cout << json << "\n";
  std::cout.flush();
  if (!dir.empty()) report::write_sweep_hdf5(sweep, dir / "sweep.h5");
}

// An MPI job that lost ranks says so before anything else.
void report_lost_ranks(const model::DesignSweep& sweep) {
  if (sweep.lost_ranks.empty()) return;
  std::cerr << "error: MPI ranks";
  for (int r : sweep.lost_ranks)
    std::cerr << " " << r;
  std::cerr << " ended before delivering all their variants; those are 'lost' in the table\n";
}

// The exit code of a finished sweep: lost ranks 1, interrupted 130, bad input 2, failed 3.
int sweep_exit_code(const model::DesignSweep& sweep) {
  bool bad_input = false, failed = false;
  for (const model::DesignOutcome& o : sweep.outcomes) {
    bad_input = bad_input || o.status == model::DesignStatus::kBadInput;
    failed = failed || o.status == model::DesignStatus::kFailed;
  }
  if (!sweep.lost_ranks.empty()) return kExitOther;  // report_lost_ranks said why
  if (sweep.cancelled) {
    std::cerr << "interrupted: the finished variants are written, the others are 'cancelled'\n";
    return kExitInterrupted;
  }
  if (bad_input || failed) {
    std::cerr << "error: " << sweep.failed() << " of " << sweep.outcomes.size()
              << " variants did not run through (see the table)\n";
  }
  return bad_input ? kExitBadInput : failed ? kExitNumerical : kExitOk;
}

int run_sweep_command(const SweepCli& cli, const study::MpiJob& job) {
  const model::DesignStudy design = io::load_design_study(cli.study_path);
  study::SweepOptions options;
  options.analyses = split(cli.analyses);
  options.rank_by = cli.rank_by;
  options.threads = cli.threads;
  options.validate(design);
  study::Progress progress;
  g_progress = &progress;
  g_interrupted.store(false);
  install_signal_handlers();
  const auto start = std::chrono::steady_clock::now();
  const int ranks = job.ranks();
  const model::DesignSweep sweep = study::run_sweep_distributed(
      job, design, options, progress, [&](const model::DesignOutcome& o, int, int done, int total) {
        if (job.root()) print_progress(o, done, total, ranks, start);
      });
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  g_progress = nullptr;
  if (!job.root()) return sweep.cancelled ? kExitInterrupted : kExitOk;
  units::UnitSystem system = design.base.units;
  if (cli.units == "si") system = units::UnitSystem::kSi;
  if (cli.units == "oilfield") system = units::UnitSystem::kOilfield;
  report_lost_ranks(sweep);
  write_outputs(cli, sweep, system);
  return sweep_exit_code(sweep);
}

// Under MPI: only rank 0 prints errors (every rank reads the same files and fails alike); a job
// being terminated ends without MPI_Finalize, whose peers are gone.
int run_sweep_job(const SweepCli& cli) {
  study::MpiJob job;
  int rc = kExitOther;
  try {
    rc = run_sweep_command(cli, job);
  } catch (const InputError&) {
    if (job.root()) throw;
    return kExitBadInput;
  }
  if (study::termination_requested()) {
    job.abandon();
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(rc);
  }
  return rc;
}

const Registrar registrar{Command{
    "sweep",
    std::string("Design study: every variant of a study file through the analyses, ranked (on "
                "every core; ") +
        (study::mpi_built_in() ? "MPI built in: mpirun -np N bhadyn sweep ... spreads the "
                                 "variants over the ranks)"
                               : "built without MPI)"),
    90, [](CLI::App& cmd) -> std::function<int()> {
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
      return [cli] { return run_sweep_job(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
