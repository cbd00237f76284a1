#include "bhadyn/signal/field_spectrum.hpp"

#include <cmath>

namespace bhadyn::signal {

std::vector<PeakMatch> match_peaks(const std::vector<Peak>& peaks,
                                   const std::vector<ModalFrequency>& modes, double resolution,
                                   double operating_rpm) {
  std::vector<PeakMatch> out;
  for (const Peak& p : peaks) {
    PeakMatch m;
    m.peak = p;
    if (operating_rpm > 0.0) m.order = p.frequency / (operating_rpm / 60.0);
    const ModalFrequency* best = nullptr;
    for (const ModalFrequency& mode : modes) {
      if (mode.frequency_hz <= 0.0) continue;
      if (best == nullptr ||
          std::abs(p.frequency - mode.frequency_hz) < std::abs(p.frequency - best->frequency_hz)) {
        best = &mode;
      }
    }
    if (best != nullptr) {
      m.nearest = *best;
      m.relative_difference = (p.frequency - best->frequency_hz) / best->frequency_hz;
      m.difference_bins = (p.frequency - best->frequency_hz) / resolution;
    }
    out.push_back(std::move(m));
  }
  return out;
}

ChannelSpectrum channel_spectrum(std::string name, std::string unit, double unit_factor,
                                 std::span<const double> values, double sample_rate,
                                 const WelchOptions& welch, const PeakOptions& peaks,
                                 const std::vector<ModalFrequency>& modes, double operating_rpm) {
  ChannelSpectrum c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.unit_factor = unit_factor;
  double mean = 0.0;
  for (double v : values)
    mean += v;
  mean /= static_cast<double>(values.size());
  for (double v : values)
    c.variance += (v - mean) * (v - mean);
  c.variance /= static_cast<double>(values.size());
  c.spectrum = welch_psd(values, sample_rate, welch);
  c.noise_floor = noise_floor(c.spectrum, peaks);
  c.peaks = match_peaks(find_peaks(c.spectrum, peaks), modes, c.spectrum.resolution, operating_rpm);
  return c;
}

}  // namespace bhadyn::signal
