#pragma once
// A design study: one base case and the variants an engineer compares (issue 17), as plain values.
// The study file (io/study_file.hpp) reads it, the study layer (study/sweep.hpp) runs it, report
// writes its table. Each variant is the base case with a list of changes applied in order.
//
// Stabilizers are counted from the bit over every blade set of the BHA (stabilizer 0 is the first
// blade set above the bit: a motor's sleeve, a near-bit stabilizer), in the order of the
// components and, inside a component, of Component::blades. Adding or moving a stabilizer puts a
// blade set on the component that covers its distance from the bit (a sleeve on a motor housing,
// a blade set on a collar); the body of a stabilizer sub whose blades are moved away stays in the
// string as a short collar of its body OD.

#include <string>
#include <vector>

#include "bhadyn/model/component.hpp"
#include "bhadyn/model/study.hpp"

namespace bhadyn::model {

enum class DesignChangeKind {
  kAddStabilizer,     // a blade set at distance_from_bit, od, length
  kMoveStabilizer,    // stabilizer `stabilizer` to distance_from_bit
  kStabilizerGauge,   // stabilizer `stabilizer` to blade OD od
  kRemoveStabilizer,  // stabilizer `stabilizer` taken off
  kSwapComponent,     // bha[component] replaced by `replacement` (a tool-library entry)
  kComponentLength,   // bha[component] (a collar, HWDP) to `length`
  kRpm,               // operating string speed
  kWob,               // operating weight on bit
  kFlowRate,          // operating flow rate through the motor
  kMudWeight,         // mud density
};
// The study-file spelling: "add_stabilizer", ..., "mud_weight".
const char* design_change_name(DesignChangeKind k);

struct DesignChange {
  DesignChangeKind kind = DesignChangeKind::kRpm;
  std::string field;               // where it was read ("variants[2].changes[0]"), for errors
  int stabilizer = 0;              // move, gauge, remove: blade set counted from the bit
  int component = 0;               // swap, length: index into bha
  double distance_from_bit = 0.0;  // [m] add, move: blade centre
  double od = 0.0;                 // [m] add, gauge: blade OD
  double length = 0.0;             // [m] add: blade length (0 = point contact); length: new
                                   // component length; swap: 0 keeps the entry's own length
  Component replacement;           // swap
  double value = 0.0;              // rpm [rad/s], wob [N], flow rate [m3/s], mud weight [kg/m3]
  bool operator==(const DesignChange&) const = default;
};

struct DesignVariant {
  std::string name;   // "base", "sleeve + stab at 13 ft, 60 rpm"
  std::string field;  // "variants[2]", "factors[0].levels[1] x factors[1].levels[0]"
  std::vector<DesignChange> changes;
  bool operator==(const DesignVariant&) const = default;
};

// A named part of the BHA whose peak dynamic bending moment the sweep reports ("motor").
struct DesignSection {
  std::string name;
  std::vector<int> components;  // indices into bha
  bool operator==(const DesignSection&) const = default;
};

struct DesignStudy {
  std::string name;
  std::string description;
  Study base;
  // variants[0] is the base case itself ("base", no change); then the listed set or the full
  // factorial in the order of the factors (the last factor varies fastest).
  std::vector<DesignVariant> variants;
  std::vector<DesignSection> sections;
  bool operator==(const DesignStudy&) const = default;
};

// The base study with the variant's changes applied in order, then model::validate. Throws
// InputError with the change's field ("variants[2].changes[0].stabilizer: the BHA has 2
// stabilizers ...") or the field of the varied case ("bha[1].blades[1].od: ... larger than the
// hole"), prefixed by the variant name.
Study apply_variant(const Study& base, const DesignVariant& variant);

// What a sweep found for one variant: the figures an engineer ranks designs by. Filled by the
// study layer (study/sweep.hpp), written by report (report/sweep_report.hpp); it lives here, the
// lowest layer both see. NaN marks a figure whose analysis was not asked for or failed.
enum class DesignStatus {
  kOk,         // every analysis asked for converged
  kBadInput,   // the variant is not a valid case (field and message say why); nothing ran
  kFailed,     // an analysis did not converge (message: which, its report)
  kCancelled,  // cancel pressed before or while it ran
};
const char* design_status_name(DesignStatus s);  // "ok", "bad_input", "failed", "cancelled"

struct DesignOutcome {
  std::string variant;
  DesignStatus status = DesignStatus::kOk;
  std::string field;  // kBadInput: the offending field
  // "ok", what went wrong in plain words, or the forced verdict when it is not ok ("forced: the
  // linear response is an upper bound ...": the moments are then upper bounds).
  std::string message;
  double operating_rpm = 0.0;           // [rad/s] operating string speed of the variant
  double nearest_critical_speed = 0.0;  // [rad/s] critical string speed nearest to it
  std::string nearest_critical_label;   // "1x (imbalance, whirl, bent housing), mode 2"
  // [-] |operating - nearest critical| / nearest critical: compare with the avoid band (0.15).
  double critical_speed_margin = 0.0;
  bool operating_in_band = false;           // inside a merged avoid band
  std::vector<double> section_peak_moment;  // [N.m] per DesignStudy::sections: peak dynamic
                                            // bending moment amplitude over the forced sweep
  double peak_dynamic_moment = 0.0;         // [N.m] over the BHA and the forced sweep
  double peak_moment_speed = 0.0;           // [rad/s] string speed of that peak
  double max_side_force = 0.0;              // [N] largest wall contact force on the BHA (statics)
  double bit_side_force = 0.0;              // [N] (statics)
  double bit_tilt = 0.0;                    // [rad] (statics)
  double seconds = 0.0;                     // [s] wall time of the variant's analyses
  int rank = 0;                             // 1 = best by the sweep's criterion; 0 = not ranked
  int mpi_rank = 0;  // the MPI process that ran it (0 in a single process; study/distributed.hpp)
};

struct DesignSweep {
  std::string name;                        // the study's
  std::vector<std::string> analyses;       // what ran: "critical-speeds", "forced", "statics"
  std::vector<std::string> section_names;  // the columns of section_peak_moment
  std::string rank_by;                     // the criterion of DesignOutcome::rank
  std::vector<DesignOutcome> outcomes;     // one per variant, in the study's order
  std::vector<int> ranking;                // indices into outcomes, best first (ranked only)
  int threads = 1;                         // threads used (per process)
  int ranks = 1;                           // MPI processes (1: a single process)
  bool cancelled = false;                  // cancel pressed: some outcomes are kCancelled
  // MPI processes that ended before delivering all their variants (those are kFailed, "lost");
  // empty in a single process.
  std::vector<int> lost_ranks;
  double seconds = 0.0;  // [s] wall time of the sweep
  int failed() const;    // outcomes that are not kOk
};

// The [from, to] distances from the bit [m] of a section in a study (its components' extent).
struct SectionExtent {
  double from = 0.0;  // [m]
  double to = 0.0;    // [m]
};
SectionExtent section_extent(const Study& study, const DesignSection& section);

}  // namespace bhadyn::model
