#pragma once
// Peaks of a power spectral density: local maxima standing out of the noise floor, their
// frequency refined between bins, their level and the band power under them.

#include <cstddef>
#include <vector>

#include "bhadyn/signal/welch.hpp"

namespace bhadyn::signal {

struct PeakOptions {
  // [-] a peak's density over the noise floor (the median density of the searched bins, which a
  // few narrow peaks do not move) must reach this ratio; 10 = 10 dB
  double min_prominence = 10.0;
  double fmin = 0.0;   // [Hz] bins below are not searched (the DC bin never is)
  double fmax = 0.0;   // [Hz] bins above are not searched; 0 = up to the Nyquist frequency
  int max_peaks = 12;  // the highest ones, returned in ascending frequency
  // [-] peaks more than this factor below the highest are not reported (80 dB: below the
  // rounding of a noiseless signal's FFT and the far leakage of the window, never a tone)
  double dynamic_range = 1e8;
  void validate() const;  // InputError("option --fmax", ...) etc.
};

struct Peak {
  double frequency = 0.0;   // [Hz] parabolic interpolation of ln(density) over the top 3 bins
  double density = 0.0;     // [unit^2/Hz] the top bin's density
  std::size_t bin = 0;      // index of the top bin in the spectrum
  double prominence = 0.0;  // [-] density / noise floor
  // [unit^2] density summed over the main lobe (the top bin +- main_lobe_bins(window)) times
  // the resolution: A^2 / 2 for a sine of amplitude A
  double band_power = 0.0;
};

// Half-width of the window's main lobe in bins plus one for a tone between two bins (Hann: 3,
// rectangular: 1, whose leakage is not contained by any small width).
int main_lobe_bins(Window w);

// [unit^2/Hz] the noise floor used by find_peaks: median density of the bins searched.
double noise_floor(const Spectrum& spectrum, const PeakOptions& options);

// The peaks of the spectrum, ascending in frequency; a local maximum counts only when it is the
// highest bin within +- main_lobe_bins (one tone gives one peak, not its side lobes).
std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options = {});

}  // namespace bhadyn::signal
