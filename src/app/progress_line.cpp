// run_with_progress: an analysis of the registry on a worker thread, with a progress line on
// stderr and Ctrl-C as its Cancel (docs/file-format.md, "Exit codes").

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <future>
#include <string>

#include "commands.hpp"

namespace bhadyn::app {

namespace {

study::Progress* g_running = nullptr;  // the analysis the Ctrl-C handler cancels
static_assert(std::atomic<bool>::is_always_lock_free, "Progress::cancel() in a signal handler");

extern "C" void on_analysis_sigint(int) {
  if (g_running != nullptr) g_running->cancel();  // one lock-free atomic store
}

// The line: "forced: rpm 12 of 41, 35 %, 4 s".
std::string progress_text(const std::string& name, const study::Progress& p, double seconds) {
  char line[200];
  std::snprintf(line, sizeof line, "%s: %s, %.0f %%, %.0f s%s", name.c_str(), p.stage().c_str(),
                100.0 * p.fraction(), seconds,
                p.cancelled() ? " (Ctrl-C: stopping at the next step; Ctrl-C again quits)" : "");
  return line;
}

}  // namespace

study::Result run_with_progress(const std::string& name, const model::Study& study,
                                const study::Options& options, bool quiet) {
  study::Progress progress;
  g_running = &progress;
  struct sigaction sa {};
  struct sigaction previous {};
  sa.sa_handler = on_analysis_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the process
  sigaction(SIGINT, &sa, &previous);

  std::future<study::Result> run =
      std::async(std::launch::async, [&] { return study::run(name, study, options, progress); });
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_line = start;
  bool printed = false;
  // A terminal sees the line redrawn twice a second once a run takes more than a second; a log
  // gets one line every 10 s.
  while (run.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
    if (quiet) continue;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double since = std::chrono::duration<double>(now - last_line).count();
    if (elapsed < 1.0 || since < (terminal ? 0.5 : 10.0)) continue;
    const std::string line = progress_text(name, progress, elapsed);
    if (terminal) {
      std::fprintf(stderr, "\r%-110s", line.c_str());
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
    last_line = now;
    printed = true;
  }
  if (printed && terminal) std::fprintf(stderr, "\r%-110s\r", "");
  sigaction(SIGINT, &previous, nullptr);
  g_running = nullptr;
  return run.get();  // rethrows the analysis' InputError on this thread
}

int interrupted(const std::string& command) {
  std::fprintf(stderr, "%s: interrupted (Ctrl-C) before the result was complete: nothing written\n",
               command.c_str());
  return kExitInterrupted;
}

}  // namespace bhadyn::app
