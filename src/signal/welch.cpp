#include "bhadyn/signal/welch.hpp"

#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::signal {

namespace {

constexpr int kMinSegment = 8;       // samples: below, there is no spectrum to speak of
constexpr int kDefaultSegments = 8;  // automatic segment length: about 8 averages

// Removes the mean or the least-squares line a + b n from the segment in place.
void detrend(std::vector<double>& x, Detrend mode) {
  if (mode == Detrend::kNone) return;
  const double n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x)
    mean += v;
  mean /= n;
  if (mode == Detrend::kMean) {
    for (double& v : x)
      v -= mean;
    return;
  }
  // n centred on its mean (n - 1) / 2: slope = sum (i - c)(x - mean) / sum (i - c)^2.
  const double c = 0.5 * (n - 1.0);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = static_cast<double>(i) - c;
    sxy += d * (x[i] - mean);
    sxx += d * d;
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] -= mean + slope * (static_cast<double>(i) - c);
}

}  // namespace

const char* window_name(Window w) {
  switch (w) {
    case Window::kHann:
      return "hann";
    case Window::kRectangular:
      return "rectangular";
  }
  return "unknown";
}

const char* detrend_name(Detrend d) {
  switch (d) {
    case Detrend::kNone:
      return "none";
    case Detrend::kMean:
      return "mean";
    case Detrend::kLinear:
      return "linear";
  }
  return "unknown";
}

void WelchOptions::validate() const {
  if (!(overlap >= 0.0 && overlap <= 0.95)) {
    throw InputError("option --overlap", "overlap " + units::format_number(overlap, 4) +
                                             " is outside 0 to 0.95 (a fraction of a segment)");
  }
  if (segment_samples < 0 || !(segment_duration >= 0.0) || !std::isfinite(segment_duration)) {
    throw InputError("option --segment", "the segment length must be positive");
  }
}

std::vector<double> window_coefficients(Window w, int length) {
  std::vector<double> out(static_cast<std::size_t>(length), 1.0);
  if (w == Window::kHann) {
    for (int n = 0; n < length; ++n) {
      out[static_cast<std::size_t>(n)] =
          0.5 - 0.5 * std::cos(2.0 * units::kPi * n / static_cast<double>(length));
    }
  }
  return out;
}

int segment_length(const WelchOptions& options, std::size_t samples, double sample_rate) {
  int length = options.segment_samples;
  if (length == 0 && options.segment_duration > 0.0) {
    length = static_cast<int>(std::lround(options.segment_duration * sample_rate));
  }
  const std::string record = std::to_string(samples) + " samples (" +
                             units::format_number(static_cast<double>(samples) / sample_rate, 6) +
                             " s at " + units::format_number(sample_rate, 6) + " Hz)";
  if (length == 0) {
    // K segments overlapping by r cover L (1 + (K - 1)(1 - r)) samples.
    const double per = 1.0 + (kDefaultSegments - 1) * (1.0 - options.overlap);
    length = std::max(2 * kMinSegment, static_cast<int>(static_cast<double>(samples) / per));
  }
  if (length < kMinSegment) {
    throw InputError("option --segment", "a segment of " + std::to_string(length) +
                                             " samples is too short; at least " +
                                             std::to_string(kMinSegment) + " are needed");
  }
  if (static_cast<std::size_t>(length) > samples) {
    throw InputError("option --segment", "the record holds " + record +
                                             ", shorter than one segment of " +
                                             std::to_string(length) + " samples");
  }
  return length;
}

Spectrum welch_psd(std::span<const double> samples, double sample_rate,
                   const WelchOptions& options) {
  options.validate();
  BHADYN_ASSERT(sample_rate > 0.0, "sample rate " << sample_rate);
  const int length = segment_length(options, samples.size(), sample_rate);
  const auto l = static_cast<std::size_t>(length);
  const std::vector<double> w = window_coefficients(options.window, length);
  double s1 = 0.0, s2 = 0.0;
  for (double v : w) {
    s1 += v;
    s2 += v * v;
  }
  const std::size_t step =
      std::max<std::size_t>(1, l - static_cast<std::size_t>(std::lround(options.overlap * length)));
  const std::size_t segments = 1 + (samples.size() - l) / step;
  const std::size_t bins = l / 2 + 1;

  Spectrum s;
  s.sample_rate = sample_rate;
  s.resolution = sample_rate / length;
  s.noise_bandwidth = s.resolution * length * s2 / (s1 * s1);
  s.segment_samples = length;
  s.segments = static_cast<int>(segments);
  s.overlap = options.overlap;
  s.window = options.window;
  s.detrend = options.detrend;
  s.frequency.resize(bins);
  s.density.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k)
    s.frequency[k] = static_cast<double>(k) * s.resolution;

  Eigen::FFT<double> fft;
  std::vector<double> segment(l);
  std::vector<std::complex<double>> spectrum;
  for (std::size_t g = 0; g < segments; ++g) {
    std::copy_n(samples.begin() + static_cast<std::ptrdiff_t>(g * step), l, segment.begin());
    detrend(segment, options.detrend);
    for (std::size_t n = 0; n < l; ++n)
      segment[n] *= w[n];
    fft.fwd(spectrum, segment);
    for (std::size_t k = 0; k < bins; ++k)
      s.density[k] += std::norm(spectrum[k]);
  }
  // One-sided: every bin but DC and (L even) Nyquist stands for its negative-frequency twin.
  const double scale = 1.0 / (sample_rate * s2 * static_cast<double>(segments));
  for (std::size_t k = 0; k < bins; ++k) {
    const bool single = k == 0 || (l % 2 == 0 && k == bins - 1);
    s.density[k] *= (single ? 1.0 : 2.0) * scale;
  }
  return s;
}

double band_power(const Spectrum& spectrum, double from, double to) {
  double sum = 0.0;
  for (std::size_t k = 0; k < spectrum.frequency.size(); ++k) {
    if (spectrum.frequency[k] >= from && spectrum.frequency[k] <= to) sum += spectrum.density[k];
  }
  return sum * spectrum.resolution;
}

}  // namespace bhadyn::signal
