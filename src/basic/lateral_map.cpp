#include "bhadyn/basic/lateral_map.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/threads.hpp"

namespace bhadyn::basic {

LateralMapOptions LateralMapOptions::from_study(const model::Study& study) {
  LateralMapOptions o;
  o.modal = ModalOptions::from_study(study);
  o.mode_count = study.analysis.lateral_map.mode_count;
  o.wob = study.analysis.lateral_map.wob;
  return o;
}

void LateralMapOptions::validate() const {
  modal.validate();
  if (mode_count < 1 || mode_count > 20) {
    throw InputError("analysis.lateral_map.mode_count", "must be between 1 and 20");
  }
  const bool automatic = wob.steps == 0 && wob.to == 0.0;
  if (!automatic) {
    if (!(std::isfinite(wob.from) && std::isfinite(wob.to) && wob.from >= 0.0 &&
          wob.to >= wob.from)) {
      throw InputError("analysis.lateral_map.wob", "WOB range must satisfy 0 <= from <= to");
    }
    if (wob.steps < 0 || wob.steps > 1000) {
      throw InputError("analysis.lateral_map.wob.steps", "must be between 0 and 1000");
    }
  }
}

LateralMapResult lateral_map(const model::Study& study, const LateralMapOptions& options) {
  options.validate();
  LateralMapResult r;
  StraightHoleOptions so = options.modal.model;
  so.wob = 0.0;
  StraightHoleModel model = build_straight_hole(study, so);

  const BucklingResult buckling = fe_buckling(model, 1);
  r.buckling_report = buckling.report;
  r.buckling_wob = buckling.report.ok() ? buckling.critical_wob : 0.0;

  model::Range range = options.wob;
  if (range.steps == 0 && range.to == 0.0) {
    if (!buckling.report.ok()) {
      r.report.status = buckling.report.status;
      r.report.message =
          "no WOB range given and the buckling WOB could not be found: " + buckling.report.message;
      return r;
    }
    range = {0.0, 0.95 * r.buckling_wob, 20};
  }

  // Enough modes for the lateral pairs plus axial and torsional modes in between.
  ModalOptions mo = options.modal;
  mo.mode_count = std::min(200, 2 * options.mode_count + 8);
  // The WOB points are independent: each solves its own copy of the model on its own thread
  // (model/threads.hpp), so the map is the same bit for bit whatever the thread count.
  std::vector<LateralMapPoint> points(static_cast<std::size_t>(range.points()));
  std::vector<SolveReport> reports(points.size());
  model::parallel_for(range.points(), options.threads, [&](int i) {
    LateralMapPoint& p = points[i];
    p.wob = range.at(i);
    StraightHoleModel at_wob = model;
    at_wob.wob = p.wob;
    const ModalResult m = modal_analysis(at_wob, at_wob.stiffness_at_wob(p.wob), mo);
    p.status = m.report.status;
    reports[i] = m.report;
    if (!m.report.ok()) return;
    for (const Mode& mode : m.modes) {
      if (mode.kind != ModeKind::kLateral) continue;
      if (!p.frequency_hz.empty() &&
          std::abs(mode.frequency_hz - p.frequency_hz.back()) <= 1e-6 * mode.frequency_hz) {
        continue;  // the other lateral plane
      }
      p.frequency_hz.push_back(mode.frequency_hz);
      p.critical_rpm.push_back(60.0 * mode.frequency_hz);
      if (static_cast<int>(p.frequency_hz.size()) == options.mode_count) break;
    }
  });
  int buckled = 0, failures = 0;
  for (const SolveReport& m : reports) {
    if (m.ok()) continue;
    if (m.status == SolveStatus::kUnstable) {
      ++buckled;
    } else {
      ++failures;
      r.report.status = m.status;
      r.report.last_residual = m.last_residual;
    }
  }
  r.points = std::move(points);
  std::ostringstream os;
  os << r.points.size() << " WOB points";
  if (r.buckling_wob > 0.0) os << ", buckling WOB " << r.buckling_wob / 1e3 << " kN";
  if (buckled > 0) os << "; " << buckled << " point(s) beyond buckling (no frequencies there)";
  if (failures > 0) os << "; " << failures << " point(s) FAILED to solve";
  r.report.message = os.str();
  return r;
}

}  // namespace bhadyn::basic
