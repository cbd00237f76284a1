#include "bhadyn/pro/forced_excitation.hpp"

#include <cmath>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/pro/corotated_beam.hpp"

namespace bhadyn::pro {

namespace {

constexpr Complex kI(0.0, 1.0);

std::string at_text(const std::string& what, const std::string& component, double s,
                    units::UnitSystem u) {
  return what + " '" + component + "' at " +
         units::format_quantity(s, units::Dimension::kLength, u, units::Flavour::kDepth, 4) +
         " from bit";
}

// Forward (+1) or backward (-1) whirl load of amplitude a at angle phi on a node.
void add_whirl(Eigen::VectorXcd& f, int node, double a, double phi, int direction) {
  const Complex fh = a * std::exp(kI * phi);
  f(6 * node) += fh;
  f(6 * node + 1) += -static_cast<double>(direction) * kI * fh;
}

HarmonicLoad& case_at(std::vector<HarmonicLoad>& cases, double omega, int ndof) {
  for (HarmonicLoad& c : cases) {
    if (std::abs(c.frequency - omega) <= 1e-9 * std::max(1.0, omega)) return c;
  }
  HarmonicLoad c;
  c.frequency = omega;
  c.force = Eigen::VectorXcd::Zero(ndof);
  cases.push_back(std::move(c));
  return cases.back();
}

void add_kind(HarmonicLoad& c, ExcitationKind k, const std::string& text) {
  for (ExcitationKind existing : c.kinds) {
    if (existing == k) return;
  }
  c.kinds.push_back(k);
  c.label += (c.label.empty() ? "" : ", ") + text;
}

}  // namespace

const char* excitation_kind_name(ExcitationKind k) {
  switch (k) {
    case ExcitationKind::kImbalance:
      return "imbalance";
    case ExcitationKind::kBend:
      return "bend";
    case ExcitationKind::kMotor:
      return "motor";
    case ExcitationKind::kBitAxial:
      return "bit axial";
    case ExcitationKind::kPointLoad:
      return "point load";
  }
  return "?";
}

namespace {

// The component as the case gives it (the model's copy may have its bend opened).
const model::Component& as_given(const model::Study& study, const fem::MeshComponent& mc) {
  const std::size_t i = static_cast<std::size_t>(mc.index);
  if (mc.in_bha && i < study.bha.components.size()) return study.bha.components[i];
  return mc.component;
}

// Index in mesh.components of the lowest mud motor (-1 = none).
int lowest_motor(const fem::Mesh& mesh) {
  for (std::size_t k = 0; k < mesh.components.size(); ++k) {
    if (mesh.components[k].component.motor) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

ExcitationSources find_excitation_sources(const StaticModel& model, const model::Study& study,
                                          const ForcedOptions& options) {
  const fem::Mesh& mesh = model.mesh();
  ExcitationSources src;
  const double top = mesh.length();
  const int drive = lowest_motor(mesh);
  if (drive >= 0) {
    const fem::MeshComponent& mc = mesh.components[drive];
    src.has_drive = true;
    src.drive_rev_per_volume = mc.component.motor->rev_per_volume;
    src.drive_label = mc.name;
  }
  for (std::size_t k = 0; k < mesh.components.size(); ++k) {
    const fem::MeshComponent& mc = mesh.components[k];
    const model::Component& c = mc.component;
    const bool below_motor = drive >= 0 && static_cast<int>(k) < drive;
    if (options.imbalance) {
      for (const model::MassImbalance& im : c.imbalances) {
        const double s = mc.bottom + im.position;
        const int node = mesh.find_node(s, 1e-6);
        if (s > top + 1e-9 || node < 0) {
          src.skipped.push_back(at_text("imbalance of", mc.name, s, study.units) +
                                " is outside the model");
          continue;
        }
        src.imbalances.push_back({node, im.mass_eccentricity, im.angle, below_motor,
                                  at_text("imbalance of", mc.name, s, study.units)});
      }
    }
    if (options.motor && c.motor) {
      const double s = mc.bottom + c.motor->rotor_position;
      const int node = mesh.find_node(s, 1e-6);
      if (s > top + 1e-9 || node < 0) {
        src.skipped.push_back(at_text("rotor of", mc.name, s, study.units) +
                              " is outside the model");
      } else if (c.motor->rotor_mass * c.motor->rotor_eccentricity > 0.0) {
        src.motors.push_back({node, c.motor->rotor_lobes, c.motor->rev_per_volume,
                              c.motor->rotor_mass, c.motor->rotor_eccentricity,
                              at_text("rotor of", mc.name, s, study.units)});
      }
    }
  }
  if (options.bend) {
    // Same bend lookup as the static model: the component the mesh names for the bend node; the
    // angle and toolface as the case gives them (the forced state itself is bend-free).
    for (int i = 0; i < mesh.node_count(); ++i) {
      const fem::Node& n = mesh.nodes[i];
      if (!n.has(fem::kNodeBend) || i >= mesh.element_count()) continue;
      if (n.bend_component < 0) continue;
      const model::Component& c = as_given(study, mesh.components[n.bend_component]);
      if (!c.bend || !(c.bend->angle > 0.0)) continue;
      const fem::MeshComponent* mc = &mesh.components[n.bend_component];
      src.bends.push_back({i, i, c.bend->angle, c.bend->toolface,
                           at_text("bend of", mc->name, n.distance_from_bit, study.units)});
    }
  }
  for (std::size_t k = 0; k < options.point_loads.size(); ++k) {
    const HarmonicPointLoad& p = options.point_loads[k];
    const int node = mesh.find_node(p.distance_from_bit, 1e-6);
    if (node < 0) {
      std::ostringstream os;
      os << "no mesh node at " << p.distance_from_bit
         << " m from the bit (loads go on component boundaries, blades, sensors, ...)";
      throw InputError("analysis.forced.point_loads[" + std::to_string(k) + "].distance_from_bit",
                       os.str());
    }
    src.point_load_nodes.push_back(node);
  }
  if (options.bit_multiple >= 0 &&
      (options.bit_force_amplitude > 0.0 || options.bit_displacement_amplitude > 0.0)) {
    int k = options.bit_multiple;
    std::string label = std::to_string(k) + "x bit";
    if (k == 0) {
      for (const fem::MeshComponent& mc : mesh.components) {
        if (mc.type == model::ComponentType::kBit && mc.component.bit) {
          const model::BitExcitation bit = model::bit_excitation(*mc.component.bit);
          k = bit.multiple;
          label = bit.label;
          break;
        }
      }
      if (k == 0) {
        k = 1;
        label = "1x bit";
        src.skipped.push_back("no bit data: axial bit excitation at 1x bit speed");
      }
    }
    src.bit_multiple = k;
    src.bit_label = label + " axial";
  }
  return src;
}

double motor_speed(double rev_per_volume, const ForcedOptions& options) {
  if (options.motor_speed >= 0.0) return options.motor_speed;
  return 2.0 * units::kPi * rev_per_volume * options.flow_rate;
}

double motor_speed(const ExcitationSources::Motor& m, const ForcedOptions& options) {
  return motor_speed(m.rev_per_volume, options);
}

double drive_speed(const ExcitationSources& sources, const ForcedOptions& options) {
  return sources.has_drive ? motor_speed(sources.drive_rev_per_volume, options) : 0.0;
}

std::vector<HarmonicLoad> harmonic_loads(const StaticModel& model, const ExcitationSources& src,
                                         const ForcedOptions& options, double omega_s) {
  const int ndof = model.dof_count();
  std::vector<HarmonicLoad> cases;
  const double tiny = 1e-9;
  const double omega_bit = omega_s + drive_speed(src, options);
  for (const ExcitationSources::Imbalance& im : src.imbalances) {
    // The part that carries the imbalance turns at the string speed, or with the bit below a
    // motor: the force rotates forward at that speed.
    const double w = im.below_motor ? omega_bit : omega_s;
    if (w <= tiny) continue;
    HarmonicLoad& c = case_at(cases, w, ndof);
    add_whirl(c.force, im.node, im.mass_eccentricity * w * w, im.angle, +1);
    add_kind(c, ExcitationKind::kImbalance,
             im.below_motor ? "1x bit: imbalance below the motor" : "1x string: imbalance");
  }
  if (omega_s > tiny) {
    for (const ExcitationSources::Bend& b : src.bends) {
      HarmonicLoad& c = case_at(cases, omega_s, ndof);
      const fem::Element& el = model.mesh().elements[b.element];
      const ElementFrame& ef = model.geometry().elements[b.element];
      // Kink of the static model k = a (sin tf, -cos tf, 0) turning with the string:
      // tf -> tf + Omega t, complex amplitude a (-i e^{i tf}, -e^{i tf}, 0).
      const Complex e = std::exp(kI * b.toolface);
      Eigen::Matrix<Complex, 3, 1> k(-kI * b.angle * e, -b.angle * e, 0.0);
      const Eigen::Matrix3d ra = ef.transform.block<3, 3>(3, 3);
      Vector12cd dn = Vector12cd::Zero();
      dn.segment<3>(3) = -(ra.cast<Complex>() * k);
      const BeamElementData data = make_beam_element(el.beam, el.length);
      const Vector12cd load =
          ef.transform.transpose().cast<Complex>() * (data.bending.cast<Complex>() * dn);
      c.force.segment<12>(6 * el.node_a) += load;
      c.natural_shape.emplace_back(b.element, dn);
      add_kind(c, ExcitationKind::kBend, "1x string: bend");
    }
  }
  for (std::size_t k = 0; k < options.point_loads.size(); ++k) {
    const HarmonicPointLoad& p = options.point_loads[k];
    const double omega = p.multiple * omega_s;
    if (omega <= tiny) continue;
    HarmonicLoad& c = case_at(cases, omega, ndof);
    const int node = src.point_load_nodes[k];
    const Complex ph = std::exp(-kI * p.phase);
    c.force(6 * node) += p.force_hs * ph;
    c.force(6 * node + 1) += p.force_rs * ph;
    c.force(6 * node + 2) += p.force_axial * ph;
    std::ostringstream os;
    os << p.multiple << "x string: point load";
    add_kind(c, ExcitationKind::kPointLoad, os.str());
  }
  for (const ExcitationSources::Motor& m : src.motors) {
    const double wm = motor_speed(m, options);
    const double wf = omega_s - m.rotor_lobes * wm;  // fixed-frame orbit rate of the rotor centre
    if (std::abs(wf) <= tiny) continue;
    HarmonicLoad& c = case_at(cases, std::abs(wf), ndof);
    add_whirl(c.force, m.node, m.rotor_mass * m.rotor_eccentricity * wf * wf, 0.0,
              wf > 0.0 ? +1 : -1);
    add_kind(c, ExcitationKind::kMotor,
             wf > 0.0 ? "motor rotor nutation (forward)" : "motor rotor nutation (backward)");
  }
  if (src.bit_multiple > 0) {
    const double omega = src.bit_multiple * omega_bit;
    if (omega > tiny) {
      HarmonicLoad& c = case_at(cases, omega, ndof);
      const int dof = fem::global_dof(0, fem::Dof::kU3);
      if (options.bit_displacement_amplitude > 0.0) {
        c.prescribed_dof = dof;
        c.prescribed_value = options.bit_displacement_amplitude;
      } else {
        c.force(dof) += options.bit_force_amplitude;
      }
      add_kind(c, ExcitationKind::kBitAxial, src.bit_label);
    }
  }
  return cases;
}

}  // namespace bhadyn::pro
