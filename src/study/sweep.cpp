#include "bhadyn/study/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/threads.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::study {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool runs(const SweepOptions& o, const std::string& analysis) {
  return std::find(o.analyses.begin(), o.analyses.end(), analysis) != o.analyses.end();
}

std::string automatic_criterion(const SweepOptions& o) {
  if (o.rank_by != "") return o.rank_by;
  if (runs(o, "critical-speeds")) return "critical-margin";
  if (runs(o, "forced")) return "peak-moment";
  return "side-force";
}

// The analysis a criterion needs.
std::string criterion_analysis(const std::string& c) {
  if (c == "critical-margin") return "critical-speeds";
  if (c == "peak-moment" || c.rfind("moment:", 0) == 0) return "forced";
  return "statics";
}

void fill_critical_speeds(const model::Study& s, model::DesignOutcome& o) {
  const Result r = run("critical-speeds", s);
  if (!r.ok()) {
    o.status = model::DesignStatus::kFailed;
    o.message = "critical-speeds: " + r.report.message;
    return;
  }
  const auto& cs = r.get<basic::CriticalSpeedResult>();
  o.operating_in_band = cs.operating_in_band;
  o.nearest_critical_speed = kNan;
  o.critical_speed_margin = kNan;
  double best = std::numeric_limits<double>::infinity();
  for (const basic::CriticalSpeed& c : cs.critical_speeds) {
    const double d = std::abs(cs.operating_rpm - c.rpm);
    if (c.rpm > 0.0 && d < best) {
      best = d;
      o.nearest_critical_speed = c.rpm * units::kRpm;
      o.critical_speed_margin = d / c.rpm;
      o.nearest_critical_label = c.label + ", mode " + std::to_string(c.mode);
    }
  }
}

void fill_forced(const model::DesignStudy& design, const model::Study& s, model::DesignOutcome& o) {
  pro::ForcedOptions fo = pro::ForcedOptions::from_study(s);
  fo.keep_profiles = true;
  const Result r = run("forced", s, fo);
  o.section_peak_moment.assign(design.sections.size(), kNan);
  o.peak_dynamic_moment = kNan;
  o.peak_moment_speed = kNan;
  if (!r.ok()) {
    o.status = model::DesignStatus::kFailed;
    o.message = "forced: " + r.report.message;
    return;
  }
  const auto& f = r.get<pro::ForcedResult>();
  // The forced response's own check (linear upper bound, nothing excites it) goes with the row.
  const Verdict verdict = f.verdict();
  if (verdict.level != Validity::kOk) o.message = "forced: " + verdict.reason;
  const int peak = f.peak_index();
  if (peak < 0) return;  // nothing excites the model: no figure (NaN), not a failure
  o.peak_dynamic_moment = f.points[peak].max_bending_moment;
  o.peak_moment_speed = f.points[peak].string_speed;
  for (std::size_t k = 0; k < design.sections.size(); ++k) {
    const model::SectionExtent e = model::section_extent(s, design.sections[k]);
    double m = 0.0;
    for (const pro::ForcedPoint& p : f.points) {
      if (!p.ok()) continue;
      for (const pro::ForcedNode& n : p.nodes) {
        if (n.distance_from_bit >= e.from && n.distance_from_bit <= e.to) {
          m = std::max(m, n.bending_moment_amplitude);
        }
      }
    }
    o.section_peak_moment[k] = m;
  }
}

void fill_statics(const model::Study& s, model::DesignOutcome& o) {
  const Result r = run("statics", s);
  o.max_side_force = kNan;
  o.bit_side_force = kNan;
  o.bit_tilt = kNan;
  if (!r.ok()) {
    o.status = model::DesignStatus::kFailed;
    o.message = "statics: " + r.report.message;
    return;
  }
  const auto& st = r.get<pro::StaticsResult>();
  const double bha = model::bha_length(s.bha);
  o.max_side_force = 0.0;
  for (const pro::StaticsContact& c : st.contacts) {
    if (c.distance_from_bit <= bha) o.max_side_force = std::max(o.max_side_force, c.force);
  }
  o.bit_side_force = st.bit.side_force;
  o.bit_tilt = st.bit.tilt;
}

// The figure of a criterion and whether larger is better.
double figure(const model::DesignSweep& sweep, const model::DesignOutcome& o,
              const std::string& c) {
  if (c == "critical-margin") return o.critical_speed_margin;
  if (c == "peak-moment") return o.peak_dynamic_moment;
  if (c == "side-force") return o.max_side_force;
  if (c == "bit-side-force") return o.bit_side_force;
  if (c == "bit-tilt") return o.bit_tilt;
  for (std::size_t k = 0; k < sweep.section_names.size(); ++k) {
    if (c == "moment:" + sweep.section_names[k] && k < o.section_peak_moment.size()) {
      return o.section_peak_moment[k];
    }
  }
  return kNan;
}

}  // namespace

const std::vector<std::string>& sweep_analyses() {
  static const std::vector<std::string> names = {"critical-speeds", "forced", "statics"};
  return names;
}

std::vector<std::string> rank_criteria(const model::DesignStudy& design) {
  std::vector<std::string> c = {"critical-margin", "peak-moment", "side-force", "bit-side-force",
                                "bit-tilt"};
  for (const model::DesignSection& s : design.sections)
    c.push_back("moment:" + s.name);
  return c;
}

void SweepOptions::validate(const model::DesignStudy& design) const {
  const std::vector<std::string>& valid = sweep_analyses();
  std::string list;
  for (const std::string& a : valid)
    list += (list.empty() ? "" : ", ") + a;
  if (analyses.empty()) throw InputError("--analyses", "give at least one of " + list);
  for (const std::string& a : analyses) {
    if (std::find(valid.begin(), valid.end(), a) == valid.end()) {
      throw InputError("--analyses", "unknown analysis '" + a + "' for a sweep: one of " + list);
    }
  }
  const std::string c = automatic_criterion(*this);
  const std::vector<std::string> criteria = rank_criteria(design);
  if (std::find(criteria.begin(), criteria.end(), c) == criteria.end()) {
    std::string names;
    for (const std::string& n : criteria)
      names += (names.empty() ? "" : ", ") + n;
    throw InputError("--rank-by", "unknown criterion '" + c + "': one of " + names);
  }
  if (!runs(*this, criterion_analysis(c))) {
    throw InputError("--rank-by",
                     "'" + c + "' needs the " + criterion_analysis(c) + " analysis in --analyses");
  }
}

model::DesignOutcome run_variant(const model::DesignStudy& design, int index,
                                 const SweepOptions& options, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const model::DesignVariant& v = design.variants[index];
  model::DesignOutcome o;
  o.variant = v.name;
  o.message = "ok";
  o.section_peak_moment.assign(design.sections.size(), kNan);
  o.nearest_critical_speed = o.critical_speed_margin = kNan;
  o.peak_dynamic_moment = o.peak_moment_speed = kNan;
  o.max_side_force = o.bit_side_force = o.bit_tilt = kNan;
  model::Study s;
  try {
    s = model::apply_variant(design.base, v);
  } catch (const InputError& e) {
    o.status = model::DesignStatus::kBadInput;
    o.field = e.field();
    o.message = e.message();
    return o;
  }
  o.operating_rpm = s.operating.rotary_speed;
  for (const std::string& a : sweep_analyses()) {
    if (!runs(options, a) || o.status != model::DesignStatus::kOk) continue;
    if (progress.cancelled()) {
      o.status = model::DesignStatus::kCancelled;
      o.message = "cancelled";
      break;
    }
    try {
      if (a == "critical-speeds") fill_critical_speeds(s, o);
      if (a == "forced") fill_forced(design, s, o);
      if (a == "statics") fill_statics(s, o);
    } catch (const InputError& e) {
      // The varied case passed model::validate but an analysis' own options reject it.
      o.status = model::DesignStatus::kBadInput;
      o.field = e.field();
      o.message = a + ": " + e.message();
    }
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

void rank_sweep(model::DesignSweep& sweep, const std::string& criterion) {
  sweep.rank_by = criterion;
  const bool larger_first = criterion == "critical-margin";
  sweep.ranking.clear();
  for (std::size_t i = 0; i < sweep.outcomes.size(); ++i) {
    model::DesignOutcome& o = sweep.outcomes[i];
    o.rank = 0;
    if (o.status == model::DesignStatus::kOk && std::isfinite(figure(sweep, o, criterion))) {
      sweep.ranking.push_back(static_cast<int>(i));
    }
  }
  std::stable_sort(sweep.ranking.begin(), sweep.ranking.end(), [&](int a, int b) {
    const double fa = figure(sweep, sweep.outcomes[a], criterion);
    const double fb = figure(sweep, sweep.outcomes[b], criterion);
    return larger_first ? fa > fb : fa < fb;
  });
  for (std::size_t r = 0; r < sweep.ranking.size(); ++r) {
    sweep.outcomes[sweep.ranking[r]].rank = static_cast<int>(r) + 1;
  }
}

model::DesignSweep empty_sweep(const model::DesignStudy& design, const SweepOptions& options) {
  model::DesignSweep sweep;
  sweep.name = design.name;
  for (const std::string& a : sweep_analyses()) {
    if (runs(options, a)) sweep.analyses.push_back(a);
  }
  for (const model::DesignSection& s : design.sections)
    sweep.section_names.push_back(s.name);
  sweep.outcomes.resize(design.variants.size());
  return sweep;
}

std::vector<model::DesignOutcome> run_variants(const model::DesignStudy& design,
                                               const std::vector<int>& indices,
                                               const SweepOptions& options,
                                               const Progress& progress,
                                               const SweepProgress& on_variant) {
  const int count = static_cast<int>(indices.size());
  std::vector<model::DesignOutcome> outcomes(indices.size());
  std::mutex mutex;
  int done = 0;
  model::parallel_for(count, options.threads, [&](int k) {
    model::DesignOutcome o = run_variant(design, indices[k], options, progress);
    std::lock_guard lock(mutex);
    outcomes[k] = std::move(o);
    ++done;
    if (on_variant) on_variant(outcomes[k], indices[k], done, count);
  });
  return outcomes;
}

void finish_sweep(model::DesignSweep& sweep, const SweepOptions& options) {
  sweep.cancelled = false;
  for (const model::DesignOutcome& o : sweep.outcomes)
    sweep.cancelled = sweep.cancelled || o.status == model::DesignStatus::kCancelled;
  rank_sweep(sweep, automatic_criterion(options));
}

model::DesignSweep run_sweep(const model::DesignStudy& design, const SweepOptions& options,
                             Progress& progress, const SweepProgress& on_variant) {
  options.validate(design);
  const auto t0 = std::chrono::steady_clock::now();
  model::DesignSweep sweep = empty_sweep(design, options);
  const int total = static_cast<int>(design.variants.size());
  sweep.threads = std::min(model::thread_count(options.threads), std::max(total, 1));
  std::vector<int> all(design.variants.size());
  for (int i = 0; i < total; ++i)
    all[i] = i;
  progress.set(0.0, "sweep: " + std::to_string(total) + " variants");
  std::vector<model::DesignOutcome> outcomes = run_variants(
      design, all, options, progress, [&](const model::DesignOutcome& o, int index, int done, int) {
        progress.set(static_cast<double>(done) / total,
                     "variant " + std::to_string(done) + " of " + std::to_string(total));
        if (on_variant) on_variant(o, index, done, total);
      });
  for (int i = 0; i < total; ++i)
    sweep.outcomes[i] = std::move(outcomes[i]);
  finish_sweep(sweep, options);
  sweep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sweep;
}

}  // namespace bhadyn::study
