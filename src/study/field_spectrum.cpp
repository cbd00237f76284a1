#include "bhadyn/study/field_spectrum.hpp"

#include "bhadyn/model/error.hpp"
#include "bhadyn/signal/sampling.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::study {

std::vector<signal::ModalFrequency> modal_frequencies(const basic::CriticalSpeedResult& result,
                                                      double fmax) {
  std::vector<signal::ModalFrequency> out;
  for (const basic::Mode& m : result.modal.modes) {
    if (m.pair_of != 0 || m.frequency_hz > fmax) continue;
    signal::ModalFrequency f;
    f.kind = m.kind;
    f.mode = m.index;
    f.frequency_hz = m.frequency_hz;
    for (const model::CriticalSpeed& c : result.critical_speeds) {
      if (c.mode == m.index) f.critical_speeds.push_back(c);
    }
    out.push_back(std::move(f));
  }
  return out;
}

signal::FieldSpectrum field_spectrum(const io::TimeSeries& series,
                                     const FieldSpectrumOptions& options,
                                     const model::Study* study) {
  options.welch.validate();
  options.peaks.validate();
  signal::FieldSpectrum out;
  out.file = series.file;
  double dt = 0.0;
  try {
    dt = signal::uniform_sample_interval(series.time, series.time_column, series.line_numbers);
  } catch (const InputError& e) {
    throw e.with_file(series.file);
  }
  out.samples = series.time.size();
  out.sample_rate = 1.0 / dt;
  out.duration = static_cast<double>(out.samples) * dt;
  const double nyquist = 0.5 * out.sample_rate;
  out.min_prominence = options.peaks.min_prominence;
  out.fmax = options.peaks.fmax > 0.0 ? std::min(options.peaks.fmax, nyquist) : nyquist;

  std::vector<const io::TimeSeriesChannel*> chosen;
  for (const std::string& name : options.channels) {
    const io::TimeSeriesChannel* c = series.find(name);
    if (c == nullptr) {
      throw InputError("option --channel", "no channel \"" + name + "\" in " + series.file +
                                               "; its channels: " + series.channel_names());
    }
    chosen.push_back(c);
  }
  if (chosen.empty()) {
    for (const io::TimeSeriesChannel& c : series.channels)
      chosen.push_back(&c);
  }

  if (study != nullptr) {
    out.case_name = study->name;
    const Result r = run("critical-speeds", *study);
    const auto& cs = r.get<basic::CriticalSpeedResult>();
    out.modes_report = cs.report;
    out.operating_rpm = cs.operating_rpm;
    out.modes_source = "straight-hole model (critical-speeds, the case file's analysis options): " +
                       std::to_string(cs.modal.modes.size()) +
                       " lateral, axial and torsional modes of the BHA with the stabilizers and "
                       "the bit as pin supports, " +
                       std::to_string(cs.modal.element_count) + " beam elements";
    if (cs.report.ok()) out.modes = modal_frequencies(cs, out.fmax);
  }

  signal::PeakOptions peaks = options.peaks;
  peaks.fmax = out.fmax;
  for (const io::TimeSeriesChannel* c : chosen) {
    try {
      out.channels.push_back(signal::channel_spectrum(c->name, c->unit, c->unit_factor, c->values,
                                                      out.sample_rate, options.welch, peaks,
                                                      out.modes, out.operating_rpm));
    } catch (const InputError& e) {
      throw e.with_file(series.file);
    }
  }
  return out;
}

}  // namespace bhadyn::study
