#include "bhadyn/model/mode_kind.hpp"

namespace bhadyn::model {

const char* mode_kind_name(ModeKind k) {
  switch (k) {
    case ModeKind::kLateral:
      return "lateral";
    case ModeKind::kAxial:
      return "axial";
    case ModeKind::kTorsional:
      return "torsional";
  }
  return "lateral";
}

}  // namespace bhadyn::model
