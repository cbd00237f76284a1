#pragma once
// Harmonic excitations of the forced response (docs/theory/forced.md, section 2).
//
// Convention: a load is f(t) = Re(F e^{i omega t}) with omega > 0 and F complex on the full DOF
// vector (nodal hole frames, fem/dof.hpp). A load fixed to the string at angle phi rotating
// forward (clockwise seen from above = positive about the downhole tangent, high side towards
// right side) with amplitude A has F_hs = A e^{i phi}, F_rs = -i A e^{i phi}; a backward whirl
// has F_rs = +i A e^{i phi}.
//   imbalance m e at a node        A = m e Omega^2, forward, omega = Omega the speed of the part
//                                  that carries it: Omega_s, or Omega_s + Omega_m below a motor
//   bent housing / bent sub        the natural kink a (sin tf, -cos tf) turns with the string:
//                                  equivalent load T^T K_b dn (dn: complex kink), omega = Omega_s,
//                                  about the bend-free static state (forced_response.hpp)
//   PDM rotor (reference.md 5.3)   the rotor centre orbits at Omega_s - n_r Omega_m in the fixed
//                                  frame: A = m_r e_r (Omega_s - n_r Omega_m)^2, backward when
//                                  negative, omega = |Omega_s - n_r Omega_m|
//   axial bit excitation           force F_b or imposed displacement on u3 of the bit, omega =
//                                  k (Omega_s + Omega_m) (bit speed; Omega_m = 0 without motor)
//   point loads                    fixed direction, omega = multiple x Omega_s

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/pro/forced_options.hpp"
#include "bhadyn/pro/static_model.hpp"

namespace bhadyn::pro {

using Complex = std::complex<double>;
using Vector12cd = Eigen::Matrix<Complex, 12, 1>;

enum class ExcitationKind { kImbalance, kBend, kMotor, kBitAxial, kPointLoad };
const char* excitation_kind_name(ExcitationKind k);  // "imbalance", "bend", ...

// Where the excitations sit on the mesh (found once per model).
struct ExcitationSources {
  struct Imbalance {
    int node = 0;
    double mass_eccentricity = 0.0;  // [kg.m]
    double angle = 0.0;              // [rad]
    // Below the lowest mud motor (a component under it, bit side): it turns with the bit, at
    // Omega_s + Omega_m; elsewhere (the motor housing included) with the string.
    bool below_motor = false;
    std::string label;
  };
  struct Bend {
    int node = 0;           // bend node
    int element = 0;        // element above the bend node that carries the kink
    double angle = 0.0;     // [rad]
    double toolface = 0.0;  // [rad] at t = 0 (the static state)
    std::string label;
  };
  struct Motor {
    int node = 0;  // rotor mass centre
    int rotor_lobes = 0;
    double rev_per_volume = 0.0;      // [rev/m3]
    double rotor_mass = 0.0;          // [kg]
    double rotor_eccentricity = 0.0;  // [m]
    std::string label;
  };
  std::vector<Imbalance> imbalances;
  std::vector<Bend> bends;
  std::vector<Motor> motors;
  // The lowest mud motor drives everything below it (bit speed Omega_s + Omega_m), whether or
  // not its rotor nutation is an excitation (ForcedOptions::motor).
  bool has_drive = false;
  double drive_rev_per_volume = 0.0;  // [rev/m3]
  std::string drive_label;
  std::vector<int> point_load_nodes;  // one per ForcedOptions::point_loads
  int bit_multiple = 0;               // k of the axial bit excitation (0 = none)
  std::string bit_label;
  std::vector<std::string> skipped;  // sources outside the model, in plain words
};

// Finds the sources of `options` on the model's mesh. The bends come from `study` (the case as
// given): the model itself may be the bend-free one the response is linearised about. Throws
// InputError when a point load is not at a mesh node.
ExcitationSources find_excitation_sources(const StaticModel& model, const model::Study& study,
                                          const ForcedOptions& options);

// Motor speed relative to the housing [rad/s]: ForcedOptions::motor_speed when given, else
// rev_per_volume x flow rate.
double motor_speed(double rev_per_volume, const ForcedOptions& options);
double motor_speed(const ExcitationSources::Motor& m, const ForcedOptions& options);
// Speed of the bit relative to the string [rad/s]: the lowest motor's speed (0 without one).
double drive_speed(const ExcitationSources& sources, const ForcedOptions& options);

// One harmonic case: every excitation at the same frequency, superposed.
struct HarmonicLoad {
  double frequency = 0.0;  // [rad/s] omega > 0
  std::string label;       // "1x string: imbalance, bend", "6x bit axial", ...
  std::vector<ExcitationKind> kinds;
  Eigen::VectorXcd force;  // [N, N.m] full DOF vector
  // Imposed change of the natural (stress-free) shape of elements (rotating bends), element
  // frame: the internal force of element e is K_t,e T U - K_b dn_e.
  std::vector<std::pair<int, Vector12cd>> natural_shape;
  int prescribed_dof = -1;         // imposed displacement (bit axial), -1 = none
  Complex prescribed_value = 0.0;  // [m]
};

// The harmonic cases at string speed Omega_s [rad/s], frequencies > 0 only (an excitation at
// zero frequency is static, not a vibration), merged by frequency (relative 1e-9).
std::vector<HarmonicLoad> harmonic_loads(const StaticModel& model, const ExcitationSources& sources,
                                         const ForcedOptions& options, double string_speed);

}  // namespace bhadyn::pro
