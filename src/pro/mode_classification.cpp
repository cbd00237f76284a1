#include "bhadyn/pro/mode_classification.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/fem/dof.hpp"

namespace bhadyn::pro {

std::vector<CriticalSpeed> critical_speeds(const std::vector<double>& frequencies_hz,
                                           const std::vector<ModeKind>& kinds, int bit_multiple,
                                           const std::string& bit_label, double avoid_band) {
  std::vector<CriticalSpeed> out;
  for (size_t i = 0; i < frequencies_hz.size(); ++i) {
    CriticalSpeed c;
    c.mode = static_cast<int>(i) + 1;
    c.kind = kinds[i];
    c.frequency_hz = frequencies_hz[i];
    if (kinds[i] == ModeKind::kLateral) {
      c.multiple = 1;
      c.label = "1x (imbalance, whirl, bend)";
    } else {
      if (bit_multiple <= 0) continue;
      c.excitation = basic::Excitation::kBitPass;
      c.multiple = bit_multiple;
      c.label = bit_label;
    }
    c.rpm = 60.0 * c.frequency_hz / c.multiple;
    c.band_low = c.rpm * (1.0 - avoid_band);
    c.band_high = c.rpm * (1.0 + avoid_band);
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(),
            [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.rpm < b.rpm; });
  return out;
}

}  // namespace bhadyn::pro
