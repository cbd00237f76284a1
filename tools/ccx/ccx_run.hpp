#pragma once
// Running CalculiX on a deck and comparing frequencies mode kind by mode kind.

#include <filesystem>
#include <string>
#include <vector>

#include "ccx_deck.hpp"

namespace bhadyn::tools {

struct CcxRun {
  bool ok = false;
  std::string message;               // why not ok
  std::vector<double> frequencies;   // [Hz]
  std::vector<CcxModeShares> kinds;  // per mode
  CcxResults results;
  double seconds = 0.0;  // [s] wall time of ccx
};

// Writes `deck` to DIR/bha.inp, runs `ccx bha` there (one thread) and reads bha.dat / bha.frd.
CcxRun run_ccx(const std::filesystem::path& workdir, const fem::Mesh& mesh, const CcxDeck& deck);

struct ClassifiedFrequency {
  CcxModeKind kind = CcxModeKind::kLateral;
  double frequency_hz = 0.0;  // [Hz]
};

struct KindTolerances {
  double lateral = 0.005;    // [-] relative
  double axial = 0.005;      // [-]
  double torsional = 0.005;  // [-]
  double of(CcxModeKind k) const;
};

struct KindComparison {
  CcxModeKind kind = CcxModeKind::kLateral;
  std::vector<double> ours;    // [Hz] bhadyn, ascending, paired by order with theirs
  std::vector<double> theirs;  // [Hz] CalculiX
  double worst = 0.0;          // [-] largest |ours / theirs - 1|
  double tolerance = 0.0;      // [-]
  bool ok() const { return worst <= tolerance; }
};

// Pairs the i-th bhadyn mode of each kind with the i-th CalculiX mode of that kind (lateral modes
// come twice, one per plane, in both codes). Every CalculiX mode must have a partner: bhadyn is
// asked for more modes than CalculiX so that its range covers CalculiX's; a kind whose CalculiX
// modes outnumber bhadyn's is compared over bhadyn's count and reported as missing modes.
std::vector<KindComparison> compare_by_kind(const std::vector<ClassifiedFrequency>& ours,
                                            const std::vector<ClassifiedFrequency>& theirs,
                                            const KindTolerances& tolerances);

// Prints one table per kind ("kind  i  bhadyn [Hz]  ccx [Hz]  error") and a verdict line per kind:
// "lateral: N modes, worst X % (tolerance Y %) PASS|FAIL", every line after `prefix`. Returns
// true when every kind passes.
bool print_comparison(const std::vector<KindComparison>& c, std::ostream& out,
                      const std::string& prefix = "");

// [-] a CalculiX mode whose largest share is below this is not one kind: the comparison by kind
// would be meaningless for it (never seen on a straight string; the cases give >= 0.998).
inline constexpr double kMinimumKindShare = 0.8;

// Prints "mode kinds: N CalculiX modes, M mixed" and false when some mode is mixed.
bool check_ccx_kinds(const CcxRun& run, std::ostream& out);

// Shares of the CalculiX modes, one line per mode (for the engineer checking the classifier).
void print_ccx_modes(const CcxRun& run, std::ostream& out);

}  // namespace bhadyn::tools
