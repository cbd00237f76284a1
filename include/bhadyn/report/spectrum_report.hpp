#pragma once
// Writers of `bhadyn spectrum` (signal::FieldSpectrum): the terminal text, the JSON document and
// the CSV tables. Levels are written in the record's own units (the channel's unit squared per Hz),
// frequencies in Hz.

#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/report/table.hpp"
#include "bhadyn/signal/field_spectrum.hpp"

namespace bhadyn::report {

// "ft.lbf^2/Hz": the density unit of a channel.
std::string psd_unit(const signal::ChannelSpectrum& c);

// The modes compared with (mode, kind, frequency [Hz], 1x critical rpm).
Table spectrum_mode_table(const signal::FieldSpectrum& r);
// One row per peak of every channel: channel, frequency [Hz], PSD and band power in the
// channel's units (their unit in a text column), over floor, nearest mode, its frequency,
// difference [%] and [bins], order of the operating speed.
Table spectrum_peak_table(const signal::FieldSpectrum& r);
// Frequency [Hz] and the density of one channel, up to r.fmax.
Table spectrum_density_table(const signal::FieldSpectrum& r, const signal::ChannelSpectrum& c);

std::string field_spectrum_text(const signal::FieldSpectrum& r);

// {"file", "samples", "sample_rate_hz", "duration_s", "fmax_hz",
//  "welch": {"window", "detrend", "segment_samples", "segment_s", "segments", "overlap",
//            "resolution_hz", "noise_bandwidth_hz"},
//  "case": {"name", "modes_source", "status", "message", "operating_rpm",
//           "modes": [{"mode", "kind", "frequency_hz",
//                      "critical_speeds": [{"excitation", "multiple", "label", "critical_rpm"}]}]}
//          (null without a case),
//  "channels": [{"name", "unit", "psd_unit", "variance", "rms", "noise_floor", "frequency_hz": [],
//                "psd": [], "peaks": [{"frequency_hz", "psd", "band_power", "prominence",
//                "order", "nearest_mode": {"mode", "kind", "frequency_hz",
//                "relative_difference", "difference_bins"} | null}]}]}
// A channel's numbers are in its "unit" (variance, band power: unit^2; psd: unit^2/Hz).
nlohmann::json field_spectrum_json(const signal::FieldSpectrum& r);

}  // namespace bhadyn::report
