#pragma once
// Welch's averaged-periodogram estimate of the one-sided power spectral density of a uniformly
// sampled real signal (Welch 1967; docs/theory/signal.md). The signal is cut into segments of L
// samples overlapping by a fraction r; each segment is detrended (mean or least-squares line),
// multiplied by the window w[n] and transformed (Eigen's FFT, kissfft); the periodograms are
// averaged:
//
//   P[k] = c_k / (fs * S2) * mean over segments |X[k]|^2,   S2 = sum_n w[n]^2,
//   c_k = 1 at k = 0 and at the Nyquist bin (L even), 2 between (the one-sided fold),
//   f[k] = k fs / L,  k = 0 .. floor(L/2).
//
// Dividing by S2 (the window's power, not its coherent gain) makes the density's integral equal
// to the mean square of the windowed-out signal: sum_k P[k] df = variance (Parseval), df = fs / L.
// A sine of amplitude A then shows as a peak whose band power (the density summed over the main
// lobe) is A^2 / 2. Units: P is in (signal unit)^2 / Hz.

#include <span>
#include <string>
#include <vector>

namespace bhadyn::signal {

enum class Window { kHann, kRectangular };
enum class Detrend { kNone, kMean, kLinear };
const char* window_name(Window w);    // "hann", "rectangular"
const char* detrend_name(Detrend d);  // "none", "mean", "linear"

struct WelchOptions {
  // Segment length: `segment_samples` when > 0, else `segment_duration` [s] rounded to samples;
  // both 0: 8 segments' worth of the record with the overlap below, at least 16 samples.
  int segment_samples = 0;
  double segment_duration = 0.0;  // [s]
  double overlap = 0.5;           // [-] fraction of a segment shared with the next, [0, 0.95]
  Window window = Window::kHann;
  Detrend detrend = Detrend::kMean;
  // InputError("option --overlap", ...), ("option --segment", ...) for impossible values.
  void validate() const;
};

struct Spectrum {
  std::vector<double> frequency;  // [Hz] k * resolution, k = 0 .. segment_samples / 2
  std::vector<double> density;    // [unit^2/Hz] one-sided power spectral density
  double sample_rate = 0.0;       // [Hz]
  double resolution = 0.0;        // [Hz] bin spacing fs / L
  // [Hz] equivalent noise bandwidth of a bin, resolution * L * S2 / (sum w)^2 (1.5 bins, Hann)
  double noise_bandwidth = 0.0;
  int segment_samples = 0;  // L
  int segments = 0;         // averaged periodograms
  double overlap = 0.0;     // [-]
  Window window = Window::kHann;
  Detrend detrend = Detrend::kMean;
};

// The window's L coefficients (Hann: periodic form 0.5 - 0.5 cos(2 pi n / L), as in Welch PSDs).
std::vector<double> window_coefficients(Window w, int length);

// The segment length the options give for a record of `samples` at `sample_rate` [Hz]. Throws
// InputError("option --segment", ...) when it is under 8 samples or longer than the record ("the
// record holds N samples (T s), shorter than one segment of L samples").
int segment_length(const WelchOptions& options, std::size_t samples, double sample_rate);

// The Welch PSD of `samples` taken at `sample_rate` [Hz] (options validated here).
Spectrum welch_psd(std::span<const double> samples, double sample_rate,
                   const WelchOptions& options = {});

// [unit^2] the density summed over the bins with from <= f <= to (times the resolution): the
// power of the signal in that band (the whole spectrum gives the variance).
double band_power(const Spectrum& spectrum, double from, double to);

}  // namespace bhadyn::signal
