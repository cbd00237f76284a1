#include "bhadyn/signal/peaks.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"

namespace bhadyn::signal {

namespace {

struct BinRange {
  std::size_t first = 1;  // never the DC bin
  std::size_t last = 0;   // inclusive
};

BinRange searched_bins(const Spectrum& s, const PeakOptions& o) {
  BinRange r;
  if (s.frequency.size() < 3) return {1, 0};
  r.last = s.frequency.size() - 1;
  while (r.first <= r.last && s.frequency[r.first] < o.fmin)
    ++r.first;
  if (o.fmax > 0.0) {
    while (r.last >= r.first && s.frequency[r.last] > o.fmax)
      --r.last;
  }
  return r;
}

}  // namespace

void PeakOptions::validate() const {
  if (!(fmin >= 0.0) || !std::isfinite(fmin)) {
    throw InputError("option --fmin", "the lowest frequency must be 0 or positive");
  }
  if (!(fmax >= 0.0) || !std::isfinite(fmax) || (fmax > 0.0 && fmax <= fmin)) {
    throw InputError("option --fmax", "the highest frequency " + units::format_number(fmax, 6) +
                                          " Hz must be positive (and above --fmin)");
  }
  if (!(min_prominence >= 1.0)) {
    throw InputError("option --prominence", "a peak's ratio to the noise floor must be >= 1");
  }
  if (max_peaks < 1) throw InputError("option --max-peaks", "at least one peak");
  if (!(dynamic_range >= 1.0)) throw InputError("option --dynamic-range", "must be >= 1");
}

int main_lobe_bins(Window w) {
  return w == Window::kHann ? 3 : 1;
}

double noise_floor(const Spectrum& spectrum, const PeakOptions& options) {
  const BinRange r = searched_bins(spectrum, options);
  if (r.first > r.last) return 0.0;
  std::vector<double> d(spectrum.density.begin() + static_cast<std::ptrdiff_t>(r.first),
                        spectrum.density.begin() + static_cast<std::ptrdiff_t>(r.last + 1));
  const std::size_t mid = d.size() / 2;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(mid), d.end());
  return d[mid];
}

std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options) {
  options.validate();
  const BinRange r = searched_bins(spectrum, options);
  const double floor = noise_floor(spectrum, options);
  const std::vector<double>& d = spectrum.density;
  const auto lobe = static_cast<std::size_t>(main_lobe_bins(spectrum.window));
  const std::size_t n = d.size();
  double highest_density = 0.0;
  for (std::size_t k = r.first; k <= r.last && k < n; ++k)
    highest_density = std::max(highest_density, d[k]);
  std::vector<Peak> peaks;
  for (std::size_t k = r.first; k <= r.last && k + 1 < n; ++k) {
    if (!(d[k] > d[k - 1] && d[k] >= d[k + 1])) continue;
    if (floor > 0.0 && d[k] < options.min_prominence * floor) continue;
    if (d[k] <= 0.0 || d[k] * options.dynamic_range < highest_density) continue;
    // The highest bin of its main lobe (a side lobe or a shoulder is not a peak of its own).
    const std::size_t lo = k > lobe ? k - lobe : 0;
    const std::size_t hi = std::min(n - 1, k + lobe);
    bool highest = true;
    for (std::size_t j = lo; j <= hi; ++j) {
      if (d[j] > d[k]) highest = false;
    }
    if (!highest) continue;
    Peak p;
    p.bin = k;
    p.density = d[k];
    p.prominence = floor > 0.0 ? d[k] / floor : 0.0;
    // Parabola through ln d at k-1, k, k+1 (exact for a Gaussian lobe, close for Hann's).
    double delta = 0.0;
    if (d[k - 1] > 0.0 && d[k + 1] > 0.0) {
      const double a = std::log(d[k - 1]), b = std::log(d[k]), c = std::log(d[k + 1]);
      const double curvature = a - 2.0 * b + c;
      if (curvature < 0.0) delta = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
    }
    p.frequency = (static_cast<double>(k) + delta) * spectrum.resolution;
    double sum = 0.0;
    for (std::size_t j = std::max<std::size_t>(lo, 1); j <= hi; ++j)
      sum += d[j];
    p.band_power = sum * spectrum.resolution;
    peaks.push_back(p);
  }
  if (peaks.size() > static_cast<std::size_t>(options.max_peaks)) {
    std::sort(peaks.begin(), peaks.end(),
              [](const Peak& a, const Peak& b) { return a.density > b.density; });
    peaks.resize(static_cast<std::size_t>(options.max_peaks));
    std::sort(peaks.begin(), peaks.end(),
              [](const Peak& a, const Peak& b) { return a.frequency < b.frequency; });
  }
  return peaks;
}

}  // namespace bhadyn::signal
