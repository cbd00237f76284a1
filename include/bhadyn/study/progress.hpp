#pragma once
// Progress and cancel of one running analysis, shared between the caller (the GUI thread, the
// CLI) and the worker that runs it. The study layer (analysis.hpp) sets the fraction and the stage
// and checks for cancel between the steps of a long analysis (a row of a map); a caller on another
// thread reads the fraction and presses cancel.

#include <atomic>
#include <exception>
#include <mutex>
#include <string>

namespace bhadyn::study {

// Thrown by Progress::throw_if_cancelled to leave an analysis between two of its steps.
struct Cancelled : std::exception {
  const char* what() const noexcept override { return "cancelled"; }
};

class Progress {
 public:
  // fraction in [0, 1] of the current range (clamped).
  void set(double fraction, std::string stage);
  // Maps the fractions set from now on to [from, to] of the whole (a gallery running one
  // analysis per plot gives each its share of the bar).
  void set_range(double from, double to);
  double fraction() const { return fraction_.load(); }
  std::string stage() const;
  bool cancelled() const { return cancel_.load(); }
  void cancel() { cancel_.store(true); }
  // Between the steps of a long analysis: leaves it as soon as cancel() was called. An analysis
  // that never calls it runs to its end.
  void throw_if_cancelled() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  std::atomic<double> fraction_{0.0};
  std::atomic<double> from_{0.0};
  std::atomic<double> to_{1.0};
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  std::string stage_;
};

}  // namespace bhadyn::study
