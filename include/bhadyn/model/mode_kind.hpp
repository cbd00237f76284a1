#pragma once
// The kind of a natural mode, by the largest share of its kinetic energy (the classifier is
// fem::classify_mode): lateral (bending in either plane), axial or torsional. One type for the
// straight-hole model (basic), the 3D model (pro) and every writer above them.

namespace bhadyn::model {

enum class ModeKind { kLateral, kAxial, kTorsional };
const char* mode_kind_name(ModeKind k);  // "lateral", "axial", "torsional"

}  // namespace bhadyn::model
