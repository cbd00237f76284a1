#pragma once
// NATFREQ: axial and torsional natural frequencies of the whole string (bit to surface) from the
// exact continuum solution of each section (rod_modes.hpp), and the critical rotary speeds they
// give for the bit's excitations. Undamped. Theory, assumptions and limits: docs/theory/analytic.md
// section 1.
//
// Sections come from model::layout_string(study.bha, study.drill_string, bit_depth(study)) and
// model::section_properties(component, fluid density), one rod segment per component:
//   axial:     S = E A,  m = steel mass per length (catalogue weight when given)
//                            + internal mud rho_f pi id^2/4 (the mud column moves with the pipe
//                            axially; switch off with internal_mud_axial = false)
//   torsional: S = G J,  m = polar mass moment of inertia per length (steel only: the mud inside
//                            is not assumed to twist with the pipe)
// Tool joints (include_tool_joints): a section with tool-joint data becomes a uniform equivalent
// section over one joint of pipe: stiffness in series, 1/S_eq = ((Lj - Lt)/S_body + Lt/S_tj)/Lj,
// mass averaged, m_eq = (m_body (Lj - Lt) + m_tj Lt)/Lj (Lj = joint length, Lt = box + pin). Exact
// for the static stiffness and the total mass; good while the wavelength >> Lj (f << c/Lj ~ 500
// Hz).

#include <string>
#include <vector>

#include "bhadyn/analytic/rod_modes.hpp"
#include "bhadyn/model/critical_speed.hpp"
#include "bhadyn/model/settings.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::analytic {

struct NatfreqOptions {
  int mode_count = 6;  // modes of each kind (axial, torsional)
  model::SurfaceCondition surface = model::SurfaceCondition::kFixed;
  double hook_stiffness = 0.0;       // [N/m] hook: spring from hook to ground (derrick, lines)
  double hook_mass = 0.0;            // [kg] hook: travelling block, hook, top drive
  double top_drive_stiffness = 0.0;  // [N.m/rad] hook: 0 = rigid rotary table (fixed in twist)
  double top_drive_inertia = 0.0;    // [kg.m2] hook: top-drive rotor and gearbox
  model::NatfreqBitCondition bit = model::NatfreqBitCondition::kFree;
  double bit_axial_stiffness = 0.0;              // [N/m] spring: rock or shock sub (> 0)
  double bit_torsional_stiffness = 0.0;          // [N.m/rad] spring: 0 = free in torsion
  std::vector<model::LumpedMass> lumped_masses;  // mass (axial) and inertia (torsional)
  bool include_tool_joints = false;
  bool internal_mud_axial = true;  // internal mud adds to the axial inertia
  RodSolverOptions solver;         // solver.mode_count is set from mode_count

  // Options from the study's analysis.natfreq block.
  static NatfreqOptions from(const model::Study& study);
  // Throws InputError naming the option ("analysis.natfreq.hook_stiffness", ...).
  void validate() const;
};

// One section of the string as NATFREQ sees it.
struct NatfreqSection {
  std::string name;
  int component_index = 0;            // in the string layout, 0 = bit
  double bottom = 0.0;                // [m] distance from bit
  double top = 0.0;                   // [m] distance from bit
  double axial_stiffness = 0.0;       // [N] EA (equivalent with tool joints)
  double axial_mass = 0.0;            // [kg/m] steel (+ internal mud)
  double torsional_stiffness = 0.0;   // [N.m2] GJ
  double polar_inertia = 0.0;         // [kg.m] per length
  double axial_wave_speed = 0.0;      // [m/s]
  double torsional_wave_speed = 0.0;  // [m/s]
  bool tool_joint_equivalent = false;
};

// An excitation of the string by the bit: `multiple` events per revolution.
struct Excitation {
  int multiple = 1;
  std::string label;  // "1x", "3x (roller cone)", "6x (PDC blades)"
};

// The critical-speed type of every analysis (model/critical_speed.hpp). Here: excitation
// kBitPass, `multiple` bit events per revolution, label the Excitation's, mode the rod mode's
// number within its kind, no avoid band.
using model::CriticalSpeed;

struct NatfreqResult {
  std::vector<NatfreqSection> sections;  // bit first
  double string_length = 0.0;            // [m]
  RodModel axial_model;
  RodModel torsional_model;
  RodModesResult axial;
  RodModesResult torsional;
  std::vector<Excitation> excitations;         // 1x and the bit's blade / cone count
  std::vector<CriticalSpeed> critical_speeds;  // ascending rpm
  std::string damping = "undamped";            // no damping in this model: peaks are unbounded
  std::string mud_model;                       // what is done with the mud, in words
  SolveReport report;                          // worst of the two solves
};

NatfreqResult natfreq(const model::Study& study, const NatfreqOptions& options);

// The pieces natfreq() uses, for comparison with other models (e.g. the FE modal analysis).
std::vector<NatfreqSection> natfreq_sections(const model::Study& study,
                                             const NatfreqOptions& options);
RodModel axial_rod_model(const std::vector<NatfreqSection>& sections,
                         const NatfreqOptions& options);
RodModel torsional_rod_model(const std::vector<NatfreqSection>& sections,
                             const NatfreqOptions& options);
// 1x always; plus model::BitSpec::excitation_multiple() of the first component with a bit spec
// (cone count for roller cone, blade count for PDC; nothing more for BitKind::kOther).
std::vector<Excitation> bit_excitations(const model::Study& study);
// Critical speeds of a set of modes: omega_n / multiple for each excitation.
std::vector<CriticalSpeed> critical_speeds(const RodModesResult& modes, model::ModeKind kind,
                                           const std::vector<Excitation>& excitations);

}  // namespace bhadyn::analytic
