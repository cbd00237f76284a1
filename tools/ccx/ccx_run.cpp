#include "ccx_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace bhadyn::tools {

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CcxRun run_ccx(const fs::path& workdir, const fem::Mesh& mesh, const CcxDeck& deck) {
  CcxRun run;
  fs::create_directories(workdir);
  fs::remove(workdir / "bha.dat");
  fs::remove(workdir / "bha.frd");
  {
    std::ofstream inp(workdir / "bha.inp");
    write_ccx_deck(mesh, deck, inp);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd =
      "cd '" + workdir.string() + "' && OMP_NUM_THREADS=1 ccx bha > ccx.log 2>&1";
  const int rc = std::system(cmd.c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.frequencies = read_ccx_frequencies(read_text(workdir / "bha.dat"));
  const int ccx_nodes = mesh.node_count() + mesh.element_count();
  run.results = read_ccx_frd(read_text(workdir / "bha.frd"), ccx_nodes);
  if (rc != 0 || run.frequencies.empty() || run.results.modes.size() != run.frequencies.size() ||
      run.results.static_displacement.empty()) {
    run.message = "ccx failed (exit " + std::to_string(rc) + ", " +
                  std::to_string(run.frequencies.size()) + " frequencies, " +
                  std::to_string(run.results.modes.size()) + " mode shapes); see " +
                  (workdir / "ccx.log").string();
    return run;
  }
  const std::vector<double> masses = ccx_node_masses(mesh);
  for (const auto& mode : run.results.modes)
    run.kinds.push_back(classify_ccx_mode(mode, masses));
  run.ok = true;
  return run;
}

double KindTolerances::of(CcxModeKind k) const {
  switch (k) {
    case CcxModeKind::kLateral:
      return lateral;
    case CcxModeKind::kAxial:
      return axial;
    case CcxModeKind::kTorsional:
      return torsional;
  }
  return 0.0;
}

std::vector<KindComparison> compare_by_kind(const std::vector<ClassifiedFrequency>& ours,
                                            const std::vector<ClassifiedFrequency>& theirs,
                                            const KindTolerances& tolerances) {
  std::vector<KindComparison> out;
  for (CcxModeKind k : {CcxModeKind::kLateral, CcxModeKind::kAxial, CcxModeKind::kTorsional}) {
    KindComparison c;
    c.kind = k;
    c.tolerance = tolerances.of(k);
    for (const ClassifiedFrequency& f : ours) {
      if (f.kind == k) c.ours.push_back(f.frequency_hz);
    }
    for (const ClassifiedFrequency& f : theirs) {
      if (f.kind == k) c.theirs.push_back(f.frequency_hz);
    }
    std::sort(c.ours.begin(), c.ours.end());
    std::sort(c.theirs.begin(), c.theirs.end());
    if (c.theirs.empty()) continue;
    if (c.ours.size() < c.theirs.size()) {
      c.worst = INFINITY;  // a CalculiX mode without a bhadyn partner: bhadyn misses a mode
    }
    const std::size_t n = std::min(c.ours.size(), c.theirs.size());
    c.ours.resize(n);
    c.theirs.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      c.worst = std::max(c.worst, std::abs(c.ours[i] / c.theirs[i] - 1.0));
    }
    out.push_back(c);
  }
  return out;
}

bool print_comparison(const std::vector<KindComparison>& comparisons, std::ostream& out,
                      const std::string& prefix) {
  bool all = !comparisons.empty();
  out << std::fixed;
  for (const KindComparison& c : comparisons) {
    const char* name = ccx_mode_kind_name(c.kind);
    out << prefix << name << " modes:  #  bhadyn [Hz]   ccx [Hz]   error\n";
    for (std::size_t i = 0; i < c.theirs.size(); ++i) {
      out << prefix << std::setw(16) << name << " " << std::setw(2) << i + 1 << std::setprecision(5)
          << std::setw(12) << c.ours[i] << std::setw(12) << c.theirs[i] << std::setprecision(4)
          << std::setw(10) << 100.0 * (c.ours[i] / c.theirs[i] - 1.0) << " %\n";
    }
  }
  for (const KindComparison& c : comparisons) {
    out << prefix << ccx_mode_kind_name(c.kind) << ": " << c.theirs.size() << " modes, worst "
        << std::setprecision(4) << 100.0 * c.worst << " % (tolerance " << 100.0 * c.tolerance
        << " %) " << (c.ok() ? "PASS" : "FAIL") << "\n";
    all = all && c.ok();
  }
  out << std::defaultfloat;
  return all;
}

bool check_ccx_kinds(const CcxRun& run, std::ostream& out) {
  int mixed = 0;
  for (const CcxModeShares& k : run.kinds) {
    if (std::max({k.lateral, k.axial, k.rest}) < kMinimumKindShare) ++mixed;
  }
  out << "mode kinds: " << run.kinds.size() << " CalculiX modes, " << mixed
      << " mixed (largest kinetic-energy share below " << kMinimumKindShare << ")\n";
  return mixed == 0;
}

void print_ccx_modes(const CcxRun& run, std::ostream& out) {
  out << "CalculiX modes (kinetic-energy shares: lateral, axial, rest = rotations):\n";
  for (std::size_t i = 0; i < run.frequencies.size() && i < run.kinds.size(); ++i) {
    const CcxModeShares& s = run.kinds[i];
    out << "  " << std::setw(2) << i + 1 << std::fixed << std::setprecision(5) << std::setw(12)
        << run.frequencies[i] << " Hz  " << std::setprecision(3) << s.lateral << " " << s.axial
        << " " << s.rest << "  " << ccx_mode_kind_name(s.kind) << "\n";
  }
  out << std::defaultfloat;
}

}  // namespace bhadyn::tools
