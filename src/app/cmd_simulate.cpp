// bhadyn simulate CASE: the time-domain simulation (td/simulation.hpp) from the 3D static state,
// with the top drive ramped to the operating speed; sensors recorded at the output interval into
// CSV and HDF5 files (--out DIR) and summarised in the JSON (--json). Ctrl-C stops at the last
// accepted step and still writes valid outputs, marked "interrupted".

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bhadyn/io/quantity.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/sensor.hpp"
#include "bhadyn/report/simulation_output.hpp"
#include "bhadyn/study/simulate.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

using units::Dimension;

struct SimulateCli {
  CommonOptions common;
  std::string duration;
  std::string rpm;
  std::string wob;
  std::string dt;
  std::string output_interval;
  std::string ramp;
  std::string model_length;
  std::string out_dir;
};

std::atomic<bool> g_interrupted{false};

extern "C" void on_sigint(int) {
  g_interrupted.store(true);
}

// Ctrl-C asks for a clean stop; a second Ctrl-C ends the process (SA_RESETHAND).
void install_sigint_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
}

double quantity(const std::string& text, Dimension d, const model::Study& study,
                const std::string& option) {
  // A bare number is in the case's unit of the dimension (klbf / kN, s, rpm, ft / m).
  return io::parse_option_quantity(text, d, units::default_unit(d, study.units).name, option);
}

td::SimulationOptions simulation_options(const SimulateCli& cli, const model::Study& study) {
  td::SimulationOptions o = td::SimulationOptions::from_study(study);
  if (!cli.duration.empty()) {
    o.duration = quantity(cli.duration, Dimension::kTime, study, "--duration");
    if (!(o.duration > 0.0)) throw InputError("option --duration", "the duration must be positive");
  }
  if (!cli.rpm.empty()) {
    o.operating_speed = quantity(cli.rpm, Dimension::kAngularVelocity, study, "--rpm");
    if (o.operating_speed < 0.0)
      throw InputError("option --rpm", "the rotary speed must not be negative");
  }
  if (!cli.wob.empty()) {
    o.wob = quantity(cli.wob, Dimension::kForce, study, "--wob");
    if (o.wob < 0.0) throw InputError("option --wob", "the weight on bit must not be negative");
  }
  if (!cli.dt.empty()) {
    o.max_step = quantity(cli.dt, Dimension::kTime, study, "--dt");
    if (!(o.max_step > 0.0)) throw InputError("option --dt", "the time step must be positive");
  }
  if (!cli.ramp.empty()) {
    o.ramp_time = quantity(cli.ramp, Dimension::kTime, study, "--ramp");
    if (o.ramp_time < 0.0) throw InputError("option --ramp", "the ramp time must not be negative");
  }
  if (!cli.output_interval.empty()) {
    o.output_interval = quantity(cli.output_interval, Dimension::kTime, study, "--output-interval");
    if (o.output_interval < 0.0) {
      throw InputError("option --output-interval", "the output interval must not be negative");
    }
  }
  return o;
}

// The progress line on stderr: rewritten in place on a terminal, one line per update otherwise.
void print_progress(const td::SimulationProgress& p) {
  char line[160];
  std::snprintf(line, sizeof line,
                "simulate: t = %.3g of %.3g s, real-time factor %.3g, ETA %.0f s, step %.3g s",
                p.time, p.duration, p.real_time_factor, p.eta_seconds, p.step);
  if (::isatty(STDERR_FILENO) != 0) {
    std::fprintf(stderr, "\r%-100s", line);
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

int run_simulate(const SimulateCli& cli) {
  model::Study study = load_case(cli.common);
  if (!cli.model_length.empty()) {
    const double length = quantity(cli.model_length, Dimension::kLength, study, "--model-length");
    if (!(length > 0.0))
      throw InputError("option --model-length", "the model length must be positive");
    study.analysis.statics.model_length = length;
  }
  const td::SimulationOptions options = simulation_options(cli, study);
  const std::vector<model::Sensor> sensors = model::all_sensors(study);

  std::unique_ptr<td::SensorRecorder> recorder;
  std::unique_ptr<report::SimulationWriter> writer;
  td::SimulationCallbacks callbacks;
  callbacks.progress = print_progress;
  callbacks.progress_interval = ::isatty(STDERR_FILENO) != 0 ? 0.5 : 2.0;  // [s] wall clock
  callbacks.cancel = &g_interrupted;
  callbacks.on_sample = [&](const td::SimulationSample& s) {
    if (!recorder) {  // the model exists from the first sample (t = 0) on
      recorder = std::make_unique<td::SensorRecorder>(s.model->static_model(), sensors);
      if (!cli.out_dir.empty()) {
        writer = std::make_unique<report::SimulationWriter>(cli.out_dir, study.name, *recorder,
                                                            s.model->static_model().mesh());
      }
    }
    recorder->record(s.time, *s.displacement, *s.velocity, *s.acceleration, s.top_drive_speed);
    if (writer) writer->write(s.time, *s.displacement, *s.velocity, *s.spin, *recorder);
  };

  g_interrupted.store(false);
  install_sigint_handler();
  study::Progress progress;
  const td::SimulationResult result = study::simulate(study, options, callbacks, progress);
  std::signal(SIGINT, SIG_DFL);
  if (::isatty(STDERR_FILENO) != 0) std::fprintf(stderr, "\n");

  const std::string status = report::simulation_status(result);
  const bool failed = status == "failed";
  if (!failed && writer) writer->finish(status, result.report.message);
  const report::SimulationWriter* written = failed ? nullptr : writer.get();
  write_json_output(
      cli.common, report::simulation_json(study, options, result, recorder.get(), written).dump(2));
  if (failed) {
    // The integrator's report: time, residual, node. No numbers, no output files.
    std::cerr << "simulate: " << status_name(result.report.status) << ": " << result.report.message
              << "\n";
    return kExitNumerical;
  }
  if (cli.common.json_path != "-" && recorder) {
    std::cout << report::simulation_text(result, *recorder);
  }
  if (result.cancelled) {
    std::cerr << "simulate: interrupted at t = " << result.statistics.simulated_time
              << " s; the outputs hold the run up to there\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "simulate",
    "Time-domain simulation from the 3D static state: sensors, CSV and HDF5 outputs, statistics",
    45, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<SimulateCli>();
      add_common_options(cmd, cli->common, false);
      // Bare numbers in the options below are in the case's units (klbf / kN, s, rpm, ft / m).
      cmd.add_option("--duration", cli->duration, "Simulated time, e.g. \"20 s\" (case default)");
      cmd.add_option("--rpm", cli->rpm, "Top-drive speed after the ramp, e.g. \"120 rpm\"");
      cmd.add_option("--wob", cli->wob, "Weight on bit, e.g. \"20 klbf\" or \"90 kN\"");
      cmd.add_option("--dt", cli->dt, "Largest time step, e.g. \"1 ms\"");
      cmd.add_option("--output-interval", cli->output_interval,
                     "Sampling of sensors and state, e.g. \"10 ms\" (0 = every step)");
      cmd.add_option("--ramp", cli->ramp, "Time of the linear speed ramp from 0, e.g. \"2 s\"");
      cmd.add_option("--model-length", cli->model_length,
                     "Simulate the bottom LENGTH of the string, e.g. \"30 m\" (default: the "
                     "statics' model_length)");
      cmd.add_option("--out", cli->out_dir,
                     "Write sensor_NAME.csv and simulation.h5 into DIR (docs/file-format.md)");
      return [cli] { return run_simulate(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
