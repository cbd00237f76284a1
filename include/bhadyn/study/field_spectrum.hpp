#pragma once
// Field data against the model (`bhadyn spectrum`): the Welch spectra and peaks of a recorded
// time series and, with a case, the straight-hole natural frequencies (the critical-speeds
// analysis, run here through the registry) that each peak is compared with.

#include <string>
#include <vector>

#include "bhadyn/basic/critical_speeds.hpp"
#include "bhadyn/io/time_series_csv.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/signal/field_spectrum.hpp"

namespace bhadyn::study {

struct FieldSpectrumOptions {
  std::vector<std::string> channels;  // names to analyse; empty = every channel
  signal::WelchOptions welch;
  signal::PeakOptions peaks;
};

// Checks the sampling (InputError naming the file and row), the channel names ("option
// --channel": the file's channels listed) and the options; `study` may be nullptr (spectra and
// peaks only). A failed modal solve is data in FieldSpectrum::modes_report.
signal::FieldSpectrum field_spectrum(const io::TimeSeries& series,
                                     const FieldSpectrumOptions& options,
                                     const model::Study* study);

// The modal frequencies of a critical-speeds result below `fmax` [Hz] (one per degenerate lateral
// pair) with their critical speeds.
std::vector<signal::ModalFrequency> modal_frequencies(const basic::CriticalSpeedResult& result,
                                                      double fmax);

}  // namespace bhadyn::study
