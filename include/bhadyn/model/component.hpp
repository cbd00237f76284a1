#pragma once
// BHA and drill-string components: plain, copyable, comparable value types, SI units.
// Positions inside a component are measured from its lower (bit-side) end, because components are
// listed bit first and results are reported by distance from bit.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bhadyn::model {

// [m] Points along the string closer than this are one point: the discretiser merges them into
// one mesh node, and model::validate rejects two features that would have to share one (two
// bends at one joint).
inline constexpr double kFeatureMergeDistance = 1e-3;

enum class ComponentType {
  kBit,
  kDrillCollar,
  kHeavyWeight,  // heavy-weight drill pipe
  kDrillPipe,
  kStabilizer,
  kMudMotor,
  kMwdLwd,
  kJar,
  kCrossover,  // crossover or sub
  kBentSub,
  kReamer,  // reamer or hole opener
  kGeneric,
};

// Canonical file spelling ("bit", "drill_collar", ...) and the reverse lookup.
std::string_view component_type_name(ComponentType t);
std::optional<ComponentType> component_type_from_name(std::string_view name);
const std::vector<ComponentType>& all_component_types();

struct Material {
  double youngs_modulus = 207e9;  // [Pa] E
  double shear_modulus = 79.3e9;  // [Pa] G
  double density = 7850.0;        // [kg/m3] steel
  bool operator==(const Material&) const = default;
};

// A stabilizer blade set, reamer cutter block, bit gauge or sleeve: the part that touches the wall.
// A blade of no length is a point contact (a stabilizer at gauge taken as a lateral pin in the
// straight-hole model and as one contact node in the 3D model).
struct Blade {
  double od = 0.0;            // [m] outer diameter over the blades
  double length = 0.0;        // [m] axial length of the blades; 0 = point contact
  double position = 0.0;      // [m] blade centre, from the component's lower end
  double eccentricity = 0.0;  // [m] offset of the blade circle centre from the tool axis
  double eccentric_angle = 0.0;  // [rad] direction of that offset in the tool's own frame
  bool operator==(const Blade&) const = default;
};

// A kink of the tool axis: bent housing of a motor or a bent sub.
struct Bend {
  double angle = 0.0;     // [rad] bend angle
  double position = 0.0;  // [m] bend point, from the component's lower end
  double toolface = 0.0;  // [rad] orientation of the bend, from the high side
  bool operator==(const Bend&) const = default;
};

enum class BitKind { kPdc, kRollerCone, kOther };

struct BitSpec {
  BitKind kind = BitKind::kPdc;
  int blade_count = 6;  // PDC blades; roller cone bits use cone_count
  int cone_count = 3;
  // [m] gauge diameter, the bit's contact diameter with the wall, when it differs from the bit
  // body OD (which gives the section); 0 = the OD is the gauge.
  double gauge = 0.0;
  bool operator==(const BitSpec&) const = default;
  // Axial excitations per revolution: blade count (PDC) or cone count (roller cone, 3x).
  int excitation_multiple() const {
    return kind == BitKind::kRollerCone ? cone_count : blade_count;
  }
};

struct ToolJoint {
  double od = 0.0;            // [m] tool-joint outer diameter
  double id = 0.0;            // [m] tool-joint bore
  double length = 0.0;        // [m] box + pin length per joint
  double joint_length = 9.144;  // [m] length of one joint of pipe (range 2: 30 ft)
  bool operator==(const ToolJoint&) const = default;
};

// Positive-displacement (Moineau) motor data. The power section turns the bit at
// rev_per_volume x flow rate relative to the housing.
struct MotorSpec {
  int rotor_lobes = 7;           // n_r; the stator has n_r + 1 lobes
  double rev_per_volume = 0.0;   // [rev/m3]
  double rotor_mass = 0.0;       // [kg]
  double rotor_eccentricity = 0.0;  // [m] rotor orbit radius
  double rotor_position = 0.0;   // [m] rotor mass centre, from the component's lower end
  bool operator==(const MotorSpec&) const = default;
};

struct MassImbalance {
  double mass_eccentricity = 0.0;  // [kg.m] m x e
  double angle = 0.0;              // [rad] phase, from the tool's reference line
  double position = 0.0;           // [m] from the component's lower end
  bool operator==(const MassImbalance&) const = default;
};

struct Component {
  std::string name;        // what the engineer calls it ("8 in NMDC")
  std::string library_id;  // tool-library id it came from, empty if defined in place
  ComponentType type = ComponentType::kGeneric;

  double length = 0.0;  // [m]
  double od = 0.0;      // [m] body outer diameter
  double id = 0.0;      // [m] bore (inner diameter); 0 for solid
  std::optional<double> area;           // [m2] steel area, overrides pi/4 (od^2 - id^2)
  std::optional<double> second_moment;  // [m4] bending I, overrides pi/64 (od^4 - id^4)
  std::optional<double> mass_per_length;  // [kg/m] in air, overrides density x area
  Material material;

  std::vector<Blade> blades;         // stabilizers, reamers, sleeves (may be several per tool)
  std::optional<Bend> bend;          // motors with bent housing, bent subs
  std::optional<BitSpec> bit;        // bits only
  std::optional<ToolJoint> tool_joint;  // drill pipe and heavy-weight
  std::optional<MotorSpec> motor;    // mud motors
  std::vector<double> sensor_positions;  // [m] MWD/LWD sensors, from the lower end
  std::vector<MassImbalance> imbalances;
  // The bore is full of mud (open-ended pipe, the default). False: empty (floated casing, a
  // closed float): no mud mass moves with the pipe and the buoyed weight is that of a closed
  // tube, steel weight minus the mud displaced by the whole outer volume.
  bool internal_mud = true;

  std::string source;  // where the numbers come from (catalogue, API RP 7G table, ...)

  bool operator==(const Component&) const = default;

  // Largest diameter that can touch the wall: blade OD, bit gauge, tool joint or body OD.
  double max_od() const;
};

// [m] Contact radius of a component's body: the radius of what touches the wall between its
// blades, the same in every model (straight-hole q/r foundation and tangency, 3D wall contact,
// snaking and buckling screens): half the tool-joint OD for jointed pipe (the joints carry the
// pipe; the body between them never reaches the wall), half the gauge of a bit with a gauge,
// else half the body OD. Blades and
// stabilizers are point features on top of this (fem::Node::contact_radius).
double contact_radius(const Component& c);

}  // namespace bhadyn::model
