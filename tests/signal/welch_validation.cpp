// Welch PSD, peak finding and the sampling check against signals with known spectra
// (docs/validation.md, "Spectrum"): sines of known amplitude in Gaussian noise, a sine between
// two bins, a ramp. The references are closed forms: a sine of amplitude A has power A^2 / 2,
// white noise of standard deviation sigma has variance sigma^2, and the integral of a one-sided
// density equals the variance (Parseval).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/signal/field_spectrum.hpp"
#include "bhadyn/signal/peaks.hpp"
#include "bhadyn/signal/sampling.hpp"
#include "bhadyn/signal/welch.hpp"

namespace bhadyn::signal {
namespace {

constexpr double kRate = 50.0;       // [Hz]
constexpr double kDuration = 640.0;  // [s] 16 segments of 40 s at 50 % overlap, about 31 averages
constexpr double kSegment = 40.0;    // [s] resolution 0.025 Hz

struct Tone {
  double frequency;  // [Hz]
  double amplitude;  // [unit]
};

const std::vector<Tone> kTones = {{0.73, 3.0}, {2.9, 1.5}, {7.1, 0.8}};
constexpr double kNoise = 0.5;  // [unit] standard deviation of the Gaussian noise

std::vector<double> tones_in_noise(const std::vector<Tone>& tones, double noise, double rate,
                                   double duration, unsigned seed = 20261217) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  const auto n = static_cast<std::size_t>(duration * rate);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate;
    double v = noise > 0.0 ? gauss(rng) : 0.0;
    for (std::size_t k = 0; k < tones.size(); ++k) {
      v += tones[k].amplitude *
           std::sin(2.0 * units::kPi * tones[k].frequency * t + 0.7 * static_cast<double>(k));
    }
    x[i] = v;
  }
  return x;
}

double variance(const std::vector<double>& x) {
  double mean = 0.0, sq = 0.0;
  for (double v : x)
    mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x)
    sq += (v - mean) * (v - mean);
  return sq / static_cast<double>(x.size());
}

WelchOptions segment_of(double seconds) {
  WelchOptions o;
  o.segment_duration = seconds;
  return o;
}

TEST(SpectrumValidation, ThreeTonesInNoisePeaksWithinOneBin) {
  const std::vector<double> x = tones_in_noise(kTones, kNoise, kRate, kDuration);
  const Spectrum s = welch_psd(x, kRate, segment_of(kSegment));
  EXPECT_DOUBLE_EQ(s.resolution, kRate / 2000.0);
  EXPECT_EQ(s.segments, 31);
  PeakOptions po;
  po.fmax = 20.0;
  const std::vector<Peak> peaks = find_peaks(s, po);
  ASSERT_EQ(peaks.size(), kTones.size()) << "one peak per tone, no noise peak 10x the floor";
  for (std::size_t k = 0; k < kTones.size(); ++k) {
    // Interpolated between bins: well inside one bin (the top bin alone is up to half a bin off).
    EXPECT_NEAR(peaks[k].frequency, kTones[k].frequency, 0.1 * s.resolution)
        << "tone " << kTones[k].frequency << " Hz";
    // Band power under the main lobe: A^2 / 2, less the Hann leakage beyond +-3 bins (< 0.1 %)
    // plus the noise in 7 bins (7 df sigma^2 / (fs / 2) = 1.75e-3 unit^2); 2 % covers the
    // scatter of 31 averages.
    const double expected = 0.5 * kTones[k].amplitude * kTones[k].amplitude;
    std::cout << "[ measured ] tone " << kTones[k].frequency << " Hz: peak " << peaks[k].frequency
              << " Hz (" << (peaks[k].frequency - kTones[k].frequency) / s.resolution
              << " bin), band power / (A^2/2) " << peaks[k].band_power / expected << "\n";
    EXPECT_NEAR(peaks[k].band_power / expected, 1.0, 0.02) << "tone " << kTones[k].frequency;
  }
}

TEST(SpectrumValidation, ParsevalIntegralOfDensityIsVariance) {
  const std::vector<double> x = tones_in_noise(kTones, kNoise, kRate, kDuration);
  const Spectrum s = welch_psd(x, kRate, segment_of(kSegment));
  const double integral = band_power(s, 0.0, kRate);
  // Closed form: sum A^2/2 + sigma^2 = 4.5 + 1.125 + 0.32 + 0.25 = 6.195 unit^2.
  double expected = kNoise * kNoise;
  for (const Tone& t : kTones)
    expected += 0.5 * t.amplitude * t.amplitude;
  std::cout << "[ measured ] integral / variance " << integral / variance(x)
            << ", integral / closed form " << integral / expected << "\n";
  EXPECT_NEAR(integral / variance(x), 1.0, 0.01);
  EXPECT_NEAR(integral / expected, 1.0, 0.01);
  // White noise alone: a flat density 2 sigma^2 / fs; its median bin within 5 %.
  const Spectrum noise =
      welch_psd(tones_in_noise({}, kNoise, kRate, kDuration), kRate, segment_of(kSegment));
  EXPECT_NEAR(noise_floor(noise, {}) / (2.0 * kNoise * kNoise / kRate), 1.0, 0.05);
  EXPECT_NEAR(band_power(noise, 0.0, kRate) / (kNoise * kNoise), 1.0, 0.01);
}

TEST(SpectrumValidation, HannContainsThePureSineBetweenTwoBinsInItsMainLobe) {
  // A sine half way between bins 100 and 101 of a 40 s segment: the worst case for leakage.
  const double df = 1.0 / kSegment;
  const double f = 100.5 * df;
  const std::vector<double> x = tones_in_noise({{f, 1.0}}, 0.0, kRate, kDuration);
  const Spectrum hann = welch_psd(x, kRate, segment_of(kSegment));
  const double total = band_power(hann, 0.0, kRate);
  EXPECT_NEAR(total, 0.5, 0.5 * 0.002);
  const double lobe = band_power(hann, f - 3.0 * df, f + 3.0 * df);
  // Hann side lobes fall 18 dB per octave: less than 0.1 % of the power beyond +-3 bins.
  std::cout << "[ measured ] Hann +-3 bins " << lobe / total << ", rectangular +-3 bins " << [&] {
    WelchOptions r = segment_of(kSegment);
    r.window = Window::kRectangular;
    const Spectrum b = welch_psd(x, kRate, r);
    return band_power(b, f - 3.0 * df, f + 3.0 * df) / band_power(b, 0.0, kRate);
  }() << "\n";
  EXPECT_GT(lobe / total, 0.999);
  EXPECT_LT(hann.density[140] / hann.density[100], 1e-6);  // 40 bins away
  // The rectangular window leaks: side lobes fall 6 dB per octave, over 2 % beyond +-3 bins.
  WelchOptions rect = segment_of(kSegment);
  rect.window = Window::kRectangular;
  const Spectrum box = welch_psd(x, kRate, rect);
  EXPECT_LT(band_power(box, f - 3.0 * df, f + 3.0 * df) / band_power(box, 0.0, kRate), 0.98);
  EXPECT_NEAR(hann.noise_bandwidth / hann.resolution, 1.5, 1e-12);  // Hann's ENBW: 1.5 bins
}

TEST(SpectrumValidation, ParabolicInterpolationFindsAToneBetweenBins) {
  const double df = 1.0 / kSegment;
  for (double offset : {0.0, 0.25, 0.4, 0.5}) {
    const double f = (80.0 + offset) * df;
    const Spectrum s =
        welch_psd(tones_in_noise({{f, 1.0}}, 0.0, kRate, kDuration), kRate, segment_of(kSegment));
    const std::vector<Peak> peaks = find_peaks(s, {});
    ASSERT_EQ(peaks.size(), 1u) << offset;
    // ln-parabola on Hann: bias under 0.06 bin over the bin (the top bin alone: up to 0.5).
    std::cout << "[ measured ] offset " << offset << " bin: interpolation error "
              << (peaks[0].frequency - f) / df << " bin\n";
    EXPECT_NEAR((peaks[0].frequency - f) / df, 0.0, 0.06) << "offset " << offset << " bin";
    EXPECT_NEAR(peaks[0].band_power, 0.5, 0.5 * 0.002) << offset;
  }
}

TEST(SpectrumValidation, LinearDetrendRemovesARamp) {
  std::vector<double> x = tones_in_noise({{2.0, 1.0}}, 0.0, kRate, kDuration);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] += 5.0 * static_cast<double>(i) / kRate;  // 5 unit/s ramp
  WelchOptions linear = segment_of(kSegment);
  linear.detrend = Detrend::kLinear;
  const Spectrum with_line = welch_psd(x, kRate, linear);
  const Spectrum with_mean = welch_psd(x, kRate, segment_of(kSegment));
  const double df = with_line.resolution;
  // Below 0.5 Hz only the ramp's leakage: gone with the line removed (what is left, 1e-5, is the
  // part of the sine that the fitted line takes with it), large with the mean only (a 200 unit
  // rise per 40 s segment, windowed).
  EXPECT_LT(band_power(with_line, 0.0, 20 * df), 1e-4);
  EXPECT_GT(band_power(with_mean, 0.0, 20 * df), 100.0);
  EXPECT_NEAR(band_power(with_line, 0.0, kRate), 0.5, 0.5 * 0.002);
}

TEST(SpectrumValidation, OneSegmentNeedsTheRecordToHoldIt) {
  const std::vector<double> x(999, 1.0);
  try {
    welch_psd(x, kRate, segment_of(kSegment));
    FAIL() << "no error for a record shorter than one segment";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "option --segment");
    EXPECT_NE(e.message().find("999 samples"), std::string::npos) << e.message();
  }
}

TEST(SpectrumSampling, NonUniformTimeNamesTheRow) {
  std::vector<double> t = {0.0, 0.01, 0.02, 0.03, 0.045, 0.055};
  const std::vector<std::size_t> lines = {2, 3, 4, 5, 6, 7};
  try {
    uniform_sample_interval(t, "time [s]", lines);
    FAIL() << "no error for a 50 % longer step";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "line 6, column time [s]");
    EXPECT_NE(e.message().find("non-uniform"), std::string::npos) << e.message();
  }
  t[4] = 0.03;
  EXPECT_THROW(uniform_sample_interval(t, "time [s]", lines), InputError);
  std::vector<double> ok = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  ok[3] = 0.03001;  // printed with 4 decimals: within the 1 % tolerance
  EXPECT_NEAR(uniform_sample_interval(ok, "time [s]", lines), 0.01, 1e-12);
}

TEST(SpectrumPeaks, NearestModeAndOrder) {
  Peak p;
  p.frequency = 2.0;
  ModalFrequency lateral{model::ModeKind::kLateral, 1, 1.9, {}};
  ModalFrequency torsional{model::ModeKind::kTorsional, 2, 2.3, {}};
  const std::vector<PeakMatch> m = match_peaks({p}, {lateral, torsional}, 0.05, 60.0);
  ASSERT_EQ(m.size(), 1u);
  ASSERT_TRUE(m[0].nearest.has_value());
  EXPECT_EQ(m[0].nearest->mode, 1);
  EXPECT_NEAR(m[0].relative_difference, 0.1 / 1.9, 1e-12);
  EXPECT_NEAR(m[0].difference_bins, 2.0, 1e-12);
  EXPECT_NEAR(m[0].order, 2.0, 1e-12);
}

}  // namespace
}  // namespace bhadyn::signal
