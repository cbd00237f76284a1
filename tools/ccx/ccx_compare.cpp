// bhadyn_ccx_compare CASE [--chain3d] [--modes N] [--tolerance T] [--tolerance-axial T]
//                    [--tolerance-torsional T] [--static-tolerance T] [--contact-stiffness K]
//                    [--show-modes] [--workdir DIR]
// CalculiX cross-check (tools/ccx/README.md). Default: the straight-hole model (src/basic) of the
// case IN AIR against CalculiX's NLGEOM preload + PERTURBATION frequency step on the same mesh;
// --chain3d: the 3D statics + modal (src/pro) of a contact-free BHA in an inclined straight hole.
// Frequencies are compared kind by kind (lateral, axial, torsional; CalculiX modes classified by
// the kinetic energy of their shapes). N = CalculiX modes (bhadyn computes 2N + 8 to cover them).
// Exit 0 when every comparison is within its tolerance, 1 otherwise, 2 for bad input, 77 (CTest
// "skipped") when ccx is not installed.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "bhadyn/basic/modal.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "ccx_chain.hpp"
#include "ccx_run.hpp"

namespace fs = std::filesystem;
using namespace bhadyn;

namespace {

struct Args {
  std::string case_path;
  bool chain3d = false;
  tools::ChainCheckOptions chain;  // mode_count, tolerances, workdir also used by the basic check
};

tools::CcxModeKind kind_of(basic::ModeKind k) {
  switch (k) {
    case basic::ModeKind::kLateral:
      return tools::CcxModeKind::kLateral;
    case basic::ModeKind::kAxial:
      return tools::CcxModeKind::kAxial;
    case basic::ModeKind::kTorsional:
      return tools::CcxModeKind::kTorsional;
  }
  return tools::CcxModeKind::kLateral;
}

// The straight-hole model against CalculiX.
int straight_hole_check(model::Study study, const tools::ChainCheckOptions& o) {
  study.fluid.density = 0.0;  // in air (the PIPE section carries no mud)
  basic::ModalOptions mo = basic::ModalOptions::from_study(study);
  mo.mode_count = 2 * o.mode_count + 8;
  mo.model.added_mass = model::AddedMassModel::kNone;
  if (mo.model.bit_axial == model::AxialBitCondition::kSpring) {
    throw InputError("analysis.modal.bit_axial", "the cross-check supports free or fixed");
  }
  const basic::StraightHoleModel model = basic::build_straight_hole(study, mo.model);
  if (model.gravity_foundation) {
    throw InputError("analysis.modal.gravity_foundation",
                     "CalculiX has no q/r foundation: set it to false for the cross-check");
  }
  const basic::ModalResult r = basic::modal_analysis(model, model.stiffness(), mo);
  if (!r.report.ok()) {
    std::cout << "bhadyn modal failed: " << r.report.message << "\n";
    return 1;
  }
  tools::CcxDeck deck;
  deck.title = study.name;
  deck.lateral_pins = model.lateral_supports;
  deck.bit_axial_fixed = mo.model.bit_axial == model::AxialBitCondition::kFixed;
  deck.wob = model.wob;
  deck.gravity_axial = units::kGravity * std::cos(model.bit_inclination);
  deck.mode_count = o.mode_count;
  const tools::CcxRun run = tools::run_ccx(o.workdir, model.mesh, deck);
  if (!run.ok) {
    std::cout << run.message << "\n";
    return 1;
  }
  std::cout << "straight-hole model: case '" << study.name << "' (in air), "
            << model.mesh.element_count() << " elements, " << model.lateral_supports.size()
            << " lateral supports, WOB " << model.wob / 1e3 << " kN\n";
  if (o.show_modes) tools::print_ccx_modes(run, std::cout);
  const bool kinds_ok = tools::check_ccx_kinds(run, std::cout);
  std::vector<tools::ClassifiedFrequency> ours, theirs;
  for (const basic::Mode& m : r.modes)
    ours.push_back({kind_of(m.kind), m.frequency_hz});
  for (std::size_t i = 0; i < run.frequencies.size(); ++i) {
    theirs.push_back({run.kinds[i].kind, run.frequencies[i]});
  }
  const bool ok =
      tools::print_comparison(tools::compare_by_kind(ours, theirs, o.frequency), std::cout);
  std::cout << "time: bhadyn modal " << 1e3 * r.solve_seconds << " ms, ccx " << 1e3 * run.seconds
            << " ms\n";
  return kinds_ok && ok ? 0 : 1;
}

bool parse(int argc, char** argv, Args& a) {
  if (argc < 2) return false;
  a.case_path = argv[1];
  a.chain.workdir = fs::temp_directory_path() / "bhadyn_ccx";
  for (int i = 2; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--chain3d") {
      a.chain3d = true;
      continue;
    }
    if (k == "--show-modes") {
      a.chain.show_modes = true;
      continue;
    }
    if (i + 1 >= argc) return false;
    const std::string v = argv[++i];
    if (k == "--modes") {
      a.chain.mode_count = std::stoi(v);
    } else if (k == "--tolerance") {
      a.chain.frequency.lateral = a.chain.frequency.axial = a.chain.frequency.torsional =
          std::stod(v);
    } else if (k == "--tolerance-lateral") {
      a.chain.frequency.lateral = std::stod(v);
    } else if (k == "--tolerance-axial") {
      a.chain.frequency.axial = std::stod(v);
    } else if (k == "--tolerance-torsional") {
      a.chain.frequency.torsional = std::stod(v);
    } else if (k == "--static-tolerance") {
      a.chain.static_tolerance = std::stod(v);
    } else if (k == "--contact-stiffness") {
      a.chain.contact_stiffness = std::stod(v);
    } else if (k == "--workdir") {
      a.chain.workdir = v;
    } else {
      return false;
    }
  }
  return a.chain.mode_count > 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    if (!parse(argc, argv, args)) {
      std::cerr << "usage: bhadyn_ccx_compare CASE [--chain3d] [--modes N] [--tolerance T]\n"
                   "  [--tolerance-lateral|-axial|-torsional T] [--static-tolerance T]\n"
                   "  [--contact-stiffness K] [--show-modes] [--workdir DIR]\n";
      return 2;
    }
  } catch (const std::exception& e) {  // std::stoi / std::stod
    std::cerr << "bad number: " << e.what() << "\n";
    return 2;
  }
  if (std::system("command -v ccx >/dev/null 2>&1") != 0) {
    std::cout << "ccx not installed: skipped\n";
    return 77;
  }
  try {
    const model::Study study = io::load_study(args.case_path);
    return args.chain3d ? tools::chain_cross_check(study, args.chain, std::cout)
                        : straight_hole_check(study, args.chain);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
