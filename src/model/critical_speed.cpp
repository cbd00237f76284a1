#include "bhadyn/model/critical_speed.hpp"

namespace bhadyn::model {

const char* excitation_name(Excitation e) {
  switch (e) {
    case Excitation::kStringOnce:
      return "1x";
    case Excitation::kBitPass:
      return "bit";
    case Excitation::kMotorNutation:
      return "motor";
  }
  return "?";
}

}  // namespace bhadyn::model
