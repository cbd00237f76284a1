#include "bhadyn/analytic/natfreq.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/section.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::analytic {

namespace {

const std::string kField = "analysis.natfreq.";

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw InputError(kField + field, message);
}

bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

// Series stiffness and averaged mass of one joint of pipe (body + tool joint).
double series(double l_body, double s_body, double l_tj, double s_tj) {
  return (l_body + l_tj) / (l_body / s_body + l_tj / s_tj);
}
double average(double l_body, double v_body, double l_tj, double v_tj) {
  return (l_body * v_body + l_tj * v_tj) / (l_body + l_tj);
}

// One rod segment per section, with the section's stiffness and inertia of one motion (axial:
// EA and mass per length; torsional: GJ and polar inertia per length).
RodModel rod_segments(const std::vector<NatfreqSection>& sections,
                      double NatfreqSection::*stiffness, double NatfreqSection::*inertia) {
  RodModel rod;
  for (const NatfreqSection& s : sections) {
    rod.segments.push_back({s.name, s.component_index, s.top - s.bottom, s.*stiffness, s.*inertia});
  }
  return rod;
}

double rod_top(const std::vector<NatfreqSection>& sections) {
  return sections.empty() ? 0.0 : sections.back().top;
}

// The bit end: fixed, free, or free with a point spring at the bit (a spring of zero stiffness
// is a free end; the axial spring is checked to be > 0 when it is asked for).
void set_bit_end(RodModel& rod, model::NatfreqBitCondition bit, double spring_stiffness) {
  rod.bit = bit == model::NatfreqBitCondition::kFixed ? RodEnd::kFixed : RodEnd::kFree;
  if (bit == model::NatfreqBitCondition::kSpring && spring_stiffness > 0.0) {
    rod.points.push_back({0.0, 0.0, spring_stiffness});
  }
}

}  // namespace

NatfreqOptions NatfreqOptions::from(const model::Study& study) {
  const model::NatfreqSettings& s = study.analysis.natfreq;
  NatfreqOptions o;
  o.mode_count = s.mode_count;
  o.surface = s.surface;
  o.hook_stiffness = s.hook_stiffness;
  o.hook_mass = s.hook_mass;
  o.top_drive_stiffness = s.top_drive_stiffness;
  o.top_drive_inertia = s.top_drive_inertia;
  o.bit = s.bit;
  o.bit_axial_stiffness = s.bit_axial_stiffness;
  o.bit_torsional_stiffness = s.bit_torsional_stiffness;
  o.lumped_masses = s.lumped_masses;
  o.include_tool_joints = s.include_tool_joints;
  return o;
}

void NatfreqOptions::validate() const {
  require(mode_count >= 1 && mode_count <= 1000, "mode_count",
          "number of modes must be between 1 and 1000 (got " + std::to_string(mode_count) + ")");
  require(non_negative(hook_stiffness), "hook_stiffness", "must not be negative");
  require(non_negative(hook_mass), "hook_mass", "must not be negative");
  require(non_negative(top_drive_stiffness), "top_drive_stiffness", "must not be negative");
  require(non_negative(top_drive_inertia), "top_drive_inertia", "must not be negative");
  require(non_negative(bit_axial_stiffness), "bit_axial_stiffness", "must not be negative");
  require(non_negative(bit_torsional_stiffness), "bit_torsional_stiffness", "must not be negative");
  if (surface == model::SurfaceCondition::kHook) {
    require(hook_stiffness > 0.0, "hook_stiffness",
            "surface is 'hook': give the hook (derrick and lines) stiffness, > 0");
  }
  if (bit == model::NatfreqBitCondition::kSpring) {
    require(bit_axial_stiffness > 0.0, "bit_axial_stiffness",
            "bit is 'spring': give the axial bit (rock or shock-sub) stiffness, > 0");
  }
  for (std::size_t i = 0; i < lumped_masses.size(); ++i) {
    const std::string path = "lumped_masses[" + std::to_string(i) + "].";
    require(non_negative(lumped_masses[i].distance_from_bit), path + "distance_from_bit",
            "must not be negative");
    require(non_negative(lumped_masses[i].mass), path + "mass", "must not be negative");
    require(non_negative(lumped_masses[i].inertia), path + "inertia", "must not be negative");
  }
  RodSolverOptions s = solver;
  s.mode_count = mode_count;
  s.validate();
}

std::vector<NatfreqSection> natfreq_sections(const model::Study& study,
                                             const NatfreqOptions& options) {
  const model::StringLayout layout =
      model::layout_string(study.bha, study.drill_string, model::bit_depth(study));
  std::vector<NatfreqSection> out;
  for (const model::PlacedComponent& p : layout.placed) {
    const model::Component& c = *p.component;
    const model::SectionProperties body = model::section_properties(c, study.fluid.density);
    NatfreqSection s;
    s.name = c.name;
    s.component_index = p.index;
    s.bottom = p.bottom;
    s.top = p.top;
    const double mud = options.internal_mud_axial ? body.internal_fluid_mass : 0.0;
    s.axial_stiffness = body.ea;
    s.axial_mass = body.mass_per_length + mud;
    s.torsional_stiffness = body.gj;
    s.polar_inertia = body.polar_inertia_per_length;
    if (options.include_tool_joints && c.tool_joint && c.tool_joint->length > 0.0) {
      model::Component joint;
      joint.od = c.tool_joint->od;
      joint.id = c.tool_joint->id;
      joint.material = c.material;
      const model::SectionProperties tj = model::section_properties(joint, study.fluid.density);
      const double lt = c.tool_joint->length;
      const double lb = c.tool_joint->joint_length - lt;
      const double mud_tj = options.internal_mud_axial ? tj.internal_fluid_mass : 0.0;
      s.axial_stiffness = series(lb, body.ea, lt, tj.ea);
      s.axial_mass = average(lb, body.mass_per_length + mud, lt, tj.mass_per_length + mud_tj);
      s.torsional_stiffness = series(lb, body.gj, lt, tj.gj);
      s.polar_inertia = average(lb, body.polar_inertia_per_length, lt, tj.polar_inertia_per_length);
      s.tool_joint_equivalent = true;
    }
    s.axial_wave_speed = std::sqrt(s.axial_stiffness / s.axial_mass);
    s.torsional_wave_speed = std::sqrt(s.torsional_stiffness / s.polar_inertia);
    out.push_back(s);
  }
  return out;
}

RodModel axial_rod_model(const std::vector<NatfreqSection>& sections,
                         const NatfreqOptions& options) {
  RodModel rod =
      rod_segments(sections, &NatfreqSection::axial_stiffness, &NatfreqSection::axial_mass);
  set_bit_end(rod, options.bit, options.bit_axial_stiffness);
  if (options.surface == model::SurfaceCondition::kHook) {
    rod.top = RodEnd::kFree;
    rod.points.push_back({rod_top(sections), options.hook_mass, options.hook_stiffness});
  } else {
    rod.top = RodEnd::kFixed;
  }
  for (const model::LumpedMass& m : options.lumped_masses) {
    if (m.mass > 0.0) rod.points.push_back({m.distance_from_bit, m.mass, 0.0});
  }
  return rod;
}

RodModel torsional_rod_model(const std::vector<NatfreqSection>& sections,
                             const NatfreqOptions& options) {
  RodModel rod =
      rod_segments(sections, &NatfreqSection::torsional_stiffness, &NatfreqSection::polar_inertia);
  set_bit_end(rod, options.bit, options.bit_torsional_stiffness);
  if (options.surface == model::SurfaceCondition::kHook && options.top_drive_stiffness > 0.0) {
    rod.top = RodEnd::kFree;
    rod.points.push_back(
        {rod_top(sections), options.top_drive_inertia, options.top_drive_stiffness});
  } else {
    rod.top = RodEnd::kFixed;  // rotary table or top drive rigid in twist
  }
  for (const model::LumpedMass& m : options.lumped_masses) {
    if (m.inertia > 0.0) rod.points.push_back({m.distance_from_bit, m.inertia, 0.0});
  }
  return rod;
}

std::vector<Excitation> bit_excitations(const model::Study& study) {
  std::vector<Excitation> out{{1, "1x"}};
  const model::BitExcitation bit = model::bit_excitation(study.bha);
  const int k = bit.multiple;
  if (bit.kind == model::BitKind::kRollerCone && k > 1) {
    out.push_back({k, std::to_string(k) + "x (roller cone)"});
  } else if (bit.kind == model::BitKind::kPdc && k > 1) {
    out.push_back({k, std::to_string(k) + "x (PDC blades)"});
  }
  return out;
}

std::vector<CriticalSpeed> critical_speeds(const RodModesResult& modes, model::ModeKind kind,
                                           const std::vector<Excitation>& excitations) {
  std::vector<CriticalSpeed> out;
  for (const RodMode& m : modes.modes) {
    for (const Excitation& e : excitations) {
      CriticalSpeed c;
      c.rpm = m.angular_frequency / e.multiple / units::kRpm;
      c.mode = m.number;
      c.kind = kind;
      c.frequency_hz = m.frequency;
      c.excitation = model::Excitation::kBitPass;
      c.multiple = e.multiple;
      c.label = e.label;
      out.push_back(c);
    }
  }
  return out;
}

NatfreqResult natfreq(const model::Study& study, const NatfreqOptions& options) {
  options.validate();
  NatfreqResult out;
  out.sections = natfreq_sections(study, options);
  if (out.sections.empty()) throw InputError("bha", "the string has no components");
  out.string_length = out.sections.back().top;
  for (std::size_t i = 0; i < options.lumped_masses.size(); ++i) {
    if (options.lumped_masses[i].distance_from_bit > out.string_length * (1.0 + 1e-12)) {
      throw InputError(kField + "lumped_masses[" + std::to_string(i) + "].distance_from_bit",
                       "lies above the top of the string (" + std::to_string(out.string_length) +
                           " m from the bit)");
    }
  }
  out.axial_model = axial_rod_model(out.sections, options);
  out.torsional_model = torsional_rod_model(out.sections, options);
  RodSolverOptions solver = options.solver;
  solver.mode_count = options.mode_count;
  out.axial = solve_rod_modes(out.axial_model, solver);
  out.torsional = solve_rod_modes(out.torsional_model, solver);
  out.excitations = bit_excitations(study);
  out.critical_speeds = critical_speeds(out.axial, model::ModeKind::kAxial, out.excitations);
  for (const CriticalSpeed& c :
       critical_speeds(out.torsional, model::ModeKind::kTorsional, out.excitations)) {
    out.critical_speeds.push_back(c);
  }
  std::stable_sort(out.critical_speeds.begin(), out.critical_speeds.end(),
                   [](const auto& a, const auto& b) { return a.rpm < b.rpm; });
  out.mud_model = study.fluid.density > 0.0 && options.internal_mud_axial
                      ? "internal mud moves with the pipe axially (added to the axial inertia); "
                        "no mud inertia in torsion; no added mass or damping from the annulus"
                      : "no mud inertia (steel only)";
  const RodModesResult& bad = out.axial.report.ok() ? out.torsional : out.axial;
  out.report.status = bad.report.status;
  out.report.message =
      "axial: " + out.axial.report.message + "; torsional: " + out.torsional.report.message;
  out.report.last_residual =
      std::max(out.axial.report.last_residual, out.torsional.report.last_residual);
  out.report.elapsed_seconds =
      out.axial.report.elapsed_seconds + out.torsional.report.elapsed_seconds;
  return out;
}

}  // namespace bhadyn::analytic
