#include "ccx_deck.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace bhadyn::tools {

void write_ccx_deck(const fem::Mesh& mesh, const CcxDeck& deck, std::ostream& out) {
  out << std::setprecision(12);
  out << "** bhadyn beam model of '" << deck.title << "' for CalculiX (tools/ccx/README.md)\n";
  out << "*NODE, NSET=NALL\n";
  const int nn = mesh.node_count();
  for (int n = 0; n < nn; ++n) {
    out << ccx_corner_node(n) << ", 0, 0, " << mesh.nodes[n].distance_from_bit << "\n";
  }
  for (int e = 0; e < mesh.element_count(); ++e) {
    const double mid =
        0.5 * (mesh.nodes[e].distance_from_bit + mesh.nodes[e + 1].distance_from_bit);
    out << ccx_mid_node(mesh, e) << ", 0, 0, " << mid << "\n";
  }
  // One element set, material and section per element (sections differ per component).
  for (int e = 0; e < mesh.element_count(); ++e) {
    const fem::Element& el = mesh.elements[e];
    out << "*ELEMENT, TYPE=B32R, ELSET=E" << e + 1 << "\n"
        << e + 1 << ", " << ccx_corner_node(el.node_a) << ", " << ccx_mid_node(mesh, e) << ", "
        << ccx_corner_node(el.node_b) << "\n";
  }
  out << "*ELSET, ELSET=EALL, GENERATE\n1, " << mesh.element_count() << ", 1\n";
  for (int e = 0; e < mesh.element_count(); ++e) {
    const model::SectionProperties& s = mesh.elements[e].section;
    const double nu = s.youngs_modulus / (2.0 * s.shear_modulus) - 1.0;
    const double density = s.mass_per_length / s.area;  // [kg/m3] reproduces the steel mass
    out << "*MATERIAL, NAME=M" << e + 1 << "\n*ELASTIC\n"
        << s.youngs_modulus << ", " << nu << "\n*DENSITY\n"
        << density << "\n";
    const double ro = 0.5 * s.outer_diameter;
    const double t = 0.5 * (s.outer_diameter - s.inner_diameter);
    out << "*BEAM SECTION, ELSET=E" << e + 1 << ", MATERIAL=M" << e + 1 << ", SECTION=PIPE\n"
        << ro << ", " << t << "\n1., 0., 0.\n";
  }
  out << "*BOUNDARY\n";
  const int top = nn - 1;
  for (int n : deck.lateral_pins) {
    if (n != top) out << ccx_corner_node(n) << ", 1, 2\n";
  }
  if (deck.bit_axial_fixed) out << ccx_corner_node(0) << ", 3, 3\n";
  out << ccx_corner_node(top) << ", 1, 3\n" << ccx_corner_node(top) << ", 6, 6\n";
  // Static step: WOB up at the bit (+z), gravity down the hole (-z) and to the low side (-x).
  const double g = std::hypot(deck.gravity_axial, deck.gravity_low_side);
  out << "*STEP, NLGEOM\n*STATIC\n";
  out << "*CLOAD\n" << ccx_corner_node(0) << ", 3, " << deck.wob << "\n";
  if (g > 0.0) {
    out << "*DLOAD\nEALL, GRAV, " << g << ", " << -deck.gravity_low_side / g << ", 0., "
        << -deck.gravity_axial / g << "\n";
  }
  out << "*NODE FILE, OUTPUT=2D\nU\n*EL FILE, SECTION FORCES\nS\n*END STEP\n";
  out << "*STEP, PERTURBATION\n*FREQUENCY\n"
      << deck.mode_count << "\n*NODE FILE, OUTPUT=2D\nU\n*END STEP\n";
}

std::vector<double> ccx_node_masses(const fem::Mesh& mesh) {
  std::vector<double> m(mesh.node_count() + mesh.element_count(), 0.0);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const fem::Element& el = mesh.elements[e];
    const double me = el.section.mass_per_length * el.length;
    m[ccx_corner_node(el.node_a) - 1] += me / 6.0;
    m[ccx_corner_node(el.node_b) - 1] += me / 6.0;
    m[ccx_mid_node(mesh, e) - 1] += 4.0 * me / 6.0;
  }
  return m;
}

std::vector<double> read_ccx_frequencies(const std::string& dat_text) {
  std::vector<double> out;
  const std::size_t at = dat_text.find("E I G E N V A L U E   O U T P U T");
  if (at == std::string::npos) return out;
  std::istringstream is(dat_text.substr(at));
  std::string line;
  bool in_table = false;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    int mode = 0;
    double eigenvalue = 0.0, rad = 0.0, cycles = 0.0;
    if (ls >> mode >> eigenvalue >> rad >> cycles) {
      in_table = true;
      out.push_back(cycles);
    } else if (in_table) {
      break;
    }
  }
  return out;
}

namespace {

// A fixed-width .frd record " -1" + node (I10) + values (E12.5 each).
bool parse_frd_record(const std::string& line, int& node, double* values, int count) {
  if (line.size() < 13 + 12 * static_cast<std::size_t>(count) || line.compare(0, 3, " -1") != 0) {
    return false;
  }
  node = std::atoi(line.substr(3, 10).c_str());
  for (int i = 0; i < count; ++i)
    values[i] = std::strtod(line.substr(13 + 12 * i, 12).c_str(), nullptr);
  return true;
}

}  // namespace

CcxResults read_ccx_frd(const std::string& frd_text, int node_count) {
  CcxResults r;
  std::istringstream is(frd_text);
  std::string line;
  bool modal = false;
  enum class Block { kNone, kDisp, kStress } block = Block::kNone;
  std::vector<Eigen::Vector3d> disp;
  std::vector<std::array<double, 6>> stress;
  while (std::getline(is, line)) {
    if (line.rfind("  100CL", 0) == 0) {
      modal = line.find("MODAL") != std::string::npos;
    } else if (line.rfind(" -4  DISP", 0) == 0) {
      block = Block::kDisp;
      disp.assign(node_count, Eigen::Vector3d::Zero());
    } else if (line.rfind(" -4  STRESS", 0) == 0) {
      block = Block::kStress;
      stress.assign(node_count, std::array<double, 6>{});
    } else if (line.rfind(" -3", 0) == 0) {
      if (block == Block::kDisp) {
        if (modal) {
          r.modes.push_back(disp);
        } else {
          r.static_displacement = disp;
        }
      } else if (block == Block::kStress && !modal) {
        r.static_section_forces = stress;
      }
      block = Block::kNone;
    } else if (block != Block::kNone) {
      int node = 0;
      double v[6] = {};
      const int count = block == Block::kDisp ? 3 : 6;
      if (!parse_frd_record(line, node, v, count) || node < 1 || node > node_count) continue;
      if (block == Block::kDisp) {
        disp[node - 1] = Eigen::Vector3d(v[0], v[1], v[2]);
      } else {
        std::copy(v, v + 6, stress[node - 1].begin());
      }
    }
  }
  return r;
}

const char* ccx_mode_kind_name(CcxModeKind k) {
  switch (k) {
    case CcxModeKind::kLateral:
      return "lateral";
    case CcxModeKind::kAxial:
      return "axial";
    case CcxModeKind::kTorsional:
      return "torsional";
  }
  return "?";
}

CcxModeShares classify_ccx_mode(const std::vector<Eigen::Vector3d>& mode,
                                const std::vector<double>& node_masses) {
  CcxModeShares s;
  for (std::size_t i = 0; i < mode.size() && i < node_masses.size(); ++i) {
    s.lateral += node_masses[i] * mode[i].head<2>().squaredNorm();
    s.axial += node_masses[i] * mode[i](2) * mode[i](2);
  }
  s.rest = std::max(0.0, 1.0 - s.lateral - s.axial);  // unit modal mass: the shares add to 1
  if (s.rest > s.lateral && s.rest > s.axial) {
    s.kind = CcxModeKind::kTorsional;
  } else {
    s.kind = s.axial > s.lateral ? CcxModeKind::kAxial : CcxModeKind::kLateral;
  }
  return s;
}

}  // namespace bhadyn::tools
