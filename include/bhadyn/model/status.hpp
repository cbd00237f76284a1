#pragma once
// Numerical outcome of an analysis. Every Result carries one: a failed solve is data (status,
// message, last residual, hint), never numbers that look valid.

#include <string>
#include <vector>

namespace bhadyn {

enum class SolveStatus {
  kOk,            // converged; outputs are valid
  kNotConverged,  // iteration limit reached; outputs must not be used
  kSingular,      // singular or indefinite system where definiteness was required
  kUnstable,      // a negative eigenvalue (buckled) or otherwise physically unstable model
  kInvalidModel,  // the model cannot be analysed (no supports, zero stiffness, ...)
};

const char* status_name(SolveStatus s);

struct IterationRecord {
  int iteration = 0;
  double load_factor = 1.0;      // [-] fraction of the full load
  double residual_norm = 0.0;    // [N] (or the solver's own unit, stated by the analysis)
  double correction_norm = 0.0;  // [m] (same remark)
};

struct SolveReport {
  SolveStatus status = SolveStatus::kOk;
  std::string message;  // one line: what happened and, on failure, where and a hint
  std::vector<IterationRecord> history;
  double last_residual = 0.0;
  double elapsed_seconds = 0.0;
  bool ok() const { return status == SolveStatus::kOk; }
};

// What the engineer may do with a result that was computed (SolveStatus kOk): the analysis' own
// checks of its assumptions (linearity, coverage, excitation) graded in three levels, with the
// reason in one sentence. Shown in text, JSON ("verdict": {"level", "reason"}) and the GUI, so a
// result is never headed "ok" when the program's own checks invalidate it.
enum class Validity {
  kOk,            // every check passed
  kWarnings,      // usable, with the caveats in the reason (e.g. some sweep points upper bounds)
  kOutsideModel,  // computed, but outside the model's validity: the numbers are not the answer
};
const char* validity_name(Validity v);  // "ok", "ok with warnings", "outside the model's validity"
const char* validity_key(Validity v);   // JSON: "ok", "warnings", "outside_validity"

struct Verdict {
  Validity level = Validity::kOk;
  std::string reason;  // one sentence; empty when ok
};

}  // namespace bhadyn
