#pragma once
// The 3D-chain cross-check (tools/ccx/README.md): bhadyn's 3D statics (pro::analyse_statics) of a
// contact-free BHA in an inclined straight hole, stabilizers at gauge (zero-clearance penalty
// contacts) and the bit pinned, then the modal analysis about that static state
// (pro::modal_about_state), against CalculiX's NLGEOM static step and PERTURBATION frequency step
// on the same mesh with the stabilizer nodes pinned laterally.

#include <filesystem>
#include <ostream>

#include "bhadyn/model/study.hpp"
#include "ccx_run.hpp"

namespace bhadyn::tools {

struct ChainCheckOptions {
  int mode_count = 12;              // CalculiX modes
  KindTolerances frequency;         // [-] relative, per kind
  double static_tolerance = 0.005;  // [-] deflection and bending moment, relative to the
                                    // largest |value| along the model
  double contact_stiffness = 0.0;   // [N/m] 0: the case's analysis.statics setting
  bool show_modes = false;
  std::filesystem::path workdir;
};

// Exit code: 0 all within tolerance, 1 not (or a solver failed), InputError for a case that is not
// a contact-free straight inclined hole.
int chain_cross_check(model::Study study, const ChainCheckOptions& options, std::ostream& out);

}  // namespace bhadyn::tools
