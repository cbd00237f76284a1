#pragma once
// Lateral map: critical 1x rpm (60 f) of the lowest lateral modes versus WOB, from 0 to the
// user's maximum (analysis.lateral_map.wob) or, by default, to 95 % of the FE buckling WOB in 20
// steps; the buckling WOB (where the first lateral frequency reaches zero) is reported with it.

#include <vector>

#include "bhadyn/basic/buckling.hpp"
#include "bhadyn/basic/modal.hpp"

namespace bhadyn::basic {

struct LateralMapOptions {
  ModalOptions modal;
  int mode_count = 3;  // lowest lateral modes per WOB
  model::Range wob;    // [N]; steps == 0 and to == 0: 0 to 0.95 x buckling WOB, 20 steps
  int threads = 0;     // over the WOB points (model/threads.hpp); <= 0: every core
  static LateralMapOptions from_study(const model::Study& study);
  void validate() const;  // "analysis.lateral_map.*"
};

struct LateralMapPoint {
  double wob = 0.0;                       // [N]
  std::vector<double> frequency_hz;       // lowest lateral modes [Hz] (fewer if not found)
  std::vector<double> critical_rpm;       // 60 f [rpm]
  SolveStatus status = SolveStatus::kOk;  // kUnstable beyond buckling
};

struct LateralMapResult {
  SolveReport report;
  std::vector<LateralMapPoint> points;
  double buckling_wob = 0.0;  // [N] FE buckling WOB (0 when the buckling solve failed)
  SolveReport buckling_report;
};

LateralMapResult lateral_map(const model::Study& study, const LateralMapOptions& options);

}  // namespace bhadyn::basic
