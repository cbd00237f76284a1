#pragma once
// Spectra of recorded channels (field data, or the sensor channels of `bhadyn simulate`) and the
// comparison of their peaks with a model's natural frequencies: which mode is nearest to each
// peak, how far in per cent and in frequency bins. Plain data for the writers and the plots.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bhadyn/model/critical_speed.hpp"
#include "bhadyn/model/mode_kind.hpp"
#include "bhadyn/model/status.hpp"
#include "bhadyn/signal/peaks.hpp"
#include "bhadyn/signal/welch.hpp"

namespace bhadyn::signal {

// A natural frequency of the model to compare peaks with.
struct ModalFrequency {
  model::ModeKind kind = model::ModeKind::kLateral;
  int mode = 0;                                       // 1-based index in the model's mode list
  double frequency_hz = 0.0;                          // [Hz]
  std::vector<model::CriticalSpeed> critical_speeds;  // the mode's critical rpm per excitation
};

struct PeakMatch {
  Peak peak;
  std::optional<ModalFrequency> nearest;  // none when no modal frequencies are given
  double relative_difference = 0.0;       // [-] (f_peak - f_mode) / f_mode
  double difference_bins = 0.0;           // [-] (f_peak - f_mode) / resolution
  // [-] f_peak / (operating rpm / 60): the excitation multiple of the string speed; 0 unknown
  double order = 0.0;
};

struct ChannelSpectrum {
  std::string name;          // "bending_moment"
  std::string unit;          // the file's unit of the channel, "ft.lbf"
  double unit_factor = 1.0;  // SI value of one `unit`
  double variance = 0.0;     // [SI unit^2] of the record (after the mean is removed)
  Spectrum spectrum;         // of the SI values: density in SI unit^2/Hz
  double noise_floor = 0.0;  // [SI unit^2/Hz]
  std::vector<PeakMatch> peaks;
};

// The spectra of a record and, with a case, the model's frequencies they are compared with.
struct FieldSpectrum {
  std::string file;          // the record's file name
  std::size_t samples = 0;   // per channel
  double sample_rate = 0.0;  // [Hz]
  double duration = 0.0;     // [s] samples / sample_rate
  std::vector<ChannelSpectrum> channels;
  // The model's side (empty without a case): where the frequencies come from, in words.
  std::string case_name;
  std::string modes_source;           // "straight-hole model (critical-speeds) of CASE: ..."
  SolveReport modes_report;           // the modal solve's status; modes are empty unless ok()
  std::vector<ModalFrequency> modes;  // ascending frequency, below the Nyquist frequency
  double operating_rpm = 0.0;         // [rpm] the case's; 0 without a case
  double fmax = 0.0;                  // [Hz] searched up to (the Nyquist frequency when not set)
  double min_prominence = 0.0;        // [-] a peak's least ratio to the noise floor
};

// The nearest modal frequency to each peak (`modes` may be empty), with its differences;
// `operating_rpm` [rpm] > 0 gives each peak its order.
std::vector<PeakMatch> match_peaks(const std::vector<Peak>& peaks,
                                   const std::vector<ModalFrequency>& modes, double resolution,
                                   double operating_rpm = 0.0);

// One channel's spectrum, peaks and matches: `values` [SI] sampled at `sample_rate` [Hz].
ChannelSpectrum channel_spectrum(std::string name, std::string unit, double unit_factor,
                                 std::span<const double> values, double sample_rate,
                                 const WelchOptions& welch, const PeakOptions& peaks,
                                 const std::vector<ModalFrequency>& modes,
                                 double operating_rpm = 0.0);

}  // namespace bhadyn::signal
