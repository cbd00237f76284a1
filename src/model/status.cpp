#include "bhadyn/model/status.hpp"

namespace bhadyn {

const char* status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::kOk:
      return "ok";
    case SolveStatus::kNotConverged:
      return "not_converged";
    case SolveStatus::kSingular:
      return "singular";
    case SolveStatus::kUnstable:
      return "unstable";
    case SolveStatus::kInvalidModel:
      return "invalid_model";
  }
  return "unknown";
}

const char* validity_name(Validity v) {
  switch (v) {
    case Validity::kOk:
      return "ok";
    case Validity::kWarnings:
      return "ok with warnings";
    case Validity::kOutsideModel:
      return "outside the model's validity";
  }
  return "unknown";
}

const char* validity_key(Validity v) {
  switch (v) {
    case Validity::kOk:
      return "ok";
    case Validity::kWarnings:
      return "warnings";
    case Validity::kOutsideModel:
      return "outside_validity";
  }
  return "unknown";
}

}  // namespace bhadyn
