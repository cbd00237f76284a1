#include "ccx_chain.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/modal.hpp"

namespace bhadyn::tools {

namespace {

CcxModeKind kind_of(pro::ModeKind k) {
  switch (k) {
    case pro::ModeKind::kLateral:
      return CcxModeKind::kLateral;
    case pro::ModeKind::kAxial:
      return CcxModeKind::kAxial;
    case pro::ModeKind::kTorsional:
      return CcxModeKind::kTorsional;
  }
  return CcxModeKind::kLateral;
}

// The nodes CalculiX pins: the bit (pro pins it) and every active zero-clearance contact (a
// stabilizer at gauge); throws unless the hole is straight and the string touches nowhere else.
std::vector<int> pinned_nodes(const pro::StaticsResult& s) {
  const pro::StaticModel& m = s.model;
  const double inc = m.geometry().nodes.front().inclination;
  for (const pro::NodeFrame& f : m.geometry().nodes) {
    if (f.curvature > 1e-9 || std::abs(f.inclination - inc) > 1e-9) {
      throw InputError("survey", "the 3D-chain cross-check needs a straight hole along the model");
    }
  }
  std::vector<int> pins{0};
  for (int i = 1; i < m.mesh().node_count() - 1; ++i) {
    const pro::ContactPoint& cp = m.contact_points()[i];
    if (cp.active && cp.clearance == 0.0) pins.push_back(i);
  }
  for (const pro::StaticsContact& c : s.contacts) {
    if (std::find(pins.begin(), pins.end(), c.node) == pins.end()) {
      throw InputError("bha", "the string touches the wall at " +
                                  std::to_string(c.distance_from_bit) + " m from the bit (" +
                                  c.where + "): the cross-check needs a contact-free BHA");
    }
  }
  return pins;
}

struct StaticPoint {
  std::string what;  // "deflection" / "moment"
  int node = 0;
  double ours = 0.0;    // [m] or [N.m]
  double theirs = 0.0;  // [m] or [N.m]
};

// Per span between consecutive pins: the node of largest |deflection| and of largest moment; at
// every interior pin the moment.
std::vector<StaticPoint> static_points(const pro::StaticsResult& s, const CcxResults& c,
                                       const std::vector<int>& pins) {
  std::vector<StaticPoint> out;
  std::vector<int> bounds = pins;
  bounds.push_back(s.model.mesh().node_count() - 1);
  auto moment = [&](int n) {
    const auto& f = c.static_section_forces[ccx_corner_node(n) - 1];
    return std::hypot(f[4], f[5]);
  };
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    int at_deflection = bounds[k] + 1;
    int at_moment = bounds[k] + 1;
    for (int n = bounds[k] + 1; n < bounds[k + 1]; ++n) {
      if (std::abs(s.nodes[n].deflection_hs) > std::abs(s.nodes[at_deflection].deflection_hs)) {
        at_deflection = n;
      }
      if (s.nodes[n].bending_moment > s.nodes[at_moment].bending_moment) at_moment = n;
    }
    if (at_deflection >= bounds[k + 1]) continue;  // no node inside the span
    out.push_back({"deflection hs", at_deflection, s.nodes[at_deflection].deflection_hs,
                   c.static_displacement[ccx_corner_node(at_deflection) - 1](0)});
    out.push_back({"span moment", at_moment, s.nodes[at_moment].bending_moment, moment(at_moment)});
    if (k + 2 < bounds.size()) {
      const int p = bounds[k + 1];
      out.push_back({"pin moment", p, s.nodes[p].bending_moment, moment(p)});
    }
  }
  return out;
}

// Prints the static comparison; true when every point is within tolerance of the largest value
// of its quantity.
bool compare_statics(const pro::StaticsResult& s, const CcxResults& c, const std::vector<int>& pins,
                     double tolerance, std::ostream& out) {
  const std::vector<StaticPoint> points = static_points(s, c, pins);
  double max_deflection = 0.0, max_moment = 0.0;  // [m], [N.m] CalculiX's largest values
  for (const StaticPoint& p : points) {
    double& m = p.what == "deflection hs" ? max_deflection : max_moment;
    m = std::max(m, std::abs(p.theirs));
  }
  double worst_deflection = 0.0, worst_moment = 0.0;
  out << "static point         s [m]     bhadyn        ccx     error (of the largest)\n";
  out << std::fixed;
  for (const StaticPoint& p : points) {
    const bool is_deflection = p.what == "deflection hs";
    const double scale = is_deflection ? max_deflection : max_moment;
    const double e = (p.ours - p.theirs) / scale;
    double& worst = is_deflection ? worst_deflection : worst_moment;
    worst = std::max(worst, std::abs(e));
    out << std::setw(14) << p.what << std::setprecision(3) << std::setw(11)
        << s.nodes[p.node].distance_from_bit
        << (is_deflection ? std::setprecision(6) : std::setprecision(1)) << std::setw(11)
        << (is_deflection ? 1e3 * p.ours : p.ours) << std::setw(11)
        << (is_deflection ? 1e3 * p.theirs : p.theirs) << (is_deflection ? " mm " : " N.m")
        << std::setprecision(4) << std::setw(9) << 100.0 * e << " %\n";
  }
  const bool ok = worst_deflection <= tolerance && worst_moment <= tolerance;
  out << "statics: deflection worst " << std::setprecision(4) << 100.0 * worst_deflection
      << " %, bending moment worst " << 100.0 * worst_moment << " % (tolerance "
      << 100.0 * tolerance << " %) " << (ok ? "PASS" : "FAIL") << "\n"
      << std::defaultfloat;
  return ok && !points.empty();
}

std::vector<ClassifiedFrequency> classified(const pro::ModalResult& r) {
  std::vector<ClassifiedFrequency> out;
  for (const pro::Mode& m : r.modes)
    out.push_back({kind_of(m.kind), m.frequency_hz});
  return out;
}

std::vector<ClassifiedFrequency> classified(const CcxRun& run) {
  std::vector<ClassifiedFrequency> out;
  for (std::size_t i = 0; i < run.frequencies.size(); ++i) {
    out.push_back({run.kinds[i].kind, run.frequencies[i]});
  }
  return out;
}

// bhadyn statics + modal with the given penalty (0: the case's setting).
pro::ModalResult bhadyn_chain(const model::Study& study, double contact_stiffness, int modes) {
  pro::ModalOptions mo = pro::ModalOptions::from_study(study);
  mo.mode_count = modes;
  mo.statics.added_mass = model::AddedMassModel::kNone;
  if (contact_stiffness > 0.0) mo.statics.contact_stiffness = contact_stiffness;
  return pro::analyse_modal(study, mo);
}

}  // namespace

int chain_cross_check(model::Study study, const ChainCheckOptions& options, std::ostream& out) {
  study.fluid.density = 0.0;  // in air: the CalculiX PIPE section carries no mud
  const int bhadyn_modes = 2 * options.mode_count + 8;
  const auto t0 = std::chrono::steady_clock::now();
  const pro::ModalResult r = bhadyn_chain(study, options.contact_stiffness, bhadyn_modes);
  const double t_bhadyn =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.report.ok()) {
    out << "bhadyn statics / modal failed: " << r.report.message << "\n";
    return 1;
  }
  const pro::StaticsResult& s = r.statics;
  const std::vector<int> pins = pinned_nodes(s);
  const fem::Mesh& mesh = s.model.mesh();
  const double inc = s.model.geometry().nodes.front().inclination;

  CcxDeck deck;
  deck.title = study.name;
  deck.lateral_pins = pins;
  deck.wob = s.model.options().wob;
  deck.gravity_axial = units::kGravity * std::cos(inc);
  deck.gravity_low_side = units::kGravity * std::sin(inc);
  deck.mode_count = options.mode_count;
  const CcxRun run = run_ccx(options.workdir, mesh, deck);
  if (!run.ok) {
    out << run.message << "\n";
    return 1;
  }
  std::ostringstream penalty;
  penalty << options.contact_stiffness << " N/m";
  out << "3D chain: case '" << study.name << "' (in air), inclination " << inc / units::kDegree
      << " deg, " << mesh.element_count() << " elements, " << pins.size()
      << " lateral pins (bit + stabilizers at gauge) + top, WOB " << deck.wob / 1e3
      << " kN, contact stiffness "
      << (options.contact_stiffness > 0.0 ? penalty.str() : std::string("the case's")) << "\n";
  if (options.show_modes) print_ccx_modes(run, out);
  const bool kinds_ok = check_ccx_kinds(run, out);
  const bool statics_ok = compare_statics(s, run.results, pins, options.static_tolerance, out);
  const std::vector<KindComparison> c =
      compare_by_kind(classified(r), classified(run), options.frequency);
  const bool modal_ok = print_comparison(c, out);
  if (options.contact_stiffness > 0.0) {
    // For the record: the same comparison with the case's own (default) penalty.
    const pro::ModalResult d = bhadyn_chain(study, 0.0, bhadyn_modes);
    if (d.report.ok()) {
      out << "for information, with the case's contact stiffness (not checked):\n";
      print_comparison(compare_by_kind(classified(d), classified(run), options.frequency), out,
                       "  case penalty: ");
    }
  }
  out << "time: bhadyn statics + modal " << std::setprecision(3) << 1e3 * t_bhadyn << " ms, ccx "
      << 1e3 * run.seconds << " ms\n";
  return kinds_ok && statics_ok && modal_ok ? 0 : 1;
}

}  // namespace bhadyn::tools
