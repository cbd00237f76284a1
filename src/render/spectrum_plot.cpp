#include "bhadyn/render/spectrum_plot.hpp"

#include <algorithm>
#include <cmath>

#include "bhadyn/model/format.hpp"

namespace bhadyn::render {

namespace {

Rgba mode_color(model::ModeKind k) {
  switch (k) {
    case model::ModeKind::kLateral:
      return series_color(1);
    case model::ModeKind::kAxial:
      return series_color(2);
    case model::ModeKind::kTorsional:
      return series_color(3);
  }
  return kMarkerLineColor;
}

}  // namespace

PlotSpec spectrum_plot(const signal::FieldSpectrum& result, const signal::ChannelSpectrum& c) {
  PlotSpec spec;
  spec.title = "Spectrum of " + c.name +
               (result.case_name.empty() ? std::string() : " against " + result.case_name);
  spec.x = {"Frequency", "Hz"};
  spec.x.min = 0.0;
  spec.x.max = result.fmax;
  const std::string unit = c.unit == "-" ? "1/Hz" : c.unit + "^2/Hz";
  spec.y = {"log10 PSD", unit};
  const double to_unit = 1.0 / (c.unit_factor * c.unit_factor);
  const signal::Spectrum& s = c.spectrum;
  Series psd;
  psd.label = "Welch PSD (" + std::to_string(s.segments) + " averages, " +
              units::format_number(s.resolution, 3) + " Hz bins)";
  psd.color = series_color(0);
  for (std::size_t k = 1; k < s.frequency.size() && s.frequency[k] <= result.fmax; ++k) {
    psd.x.push_back(s.frequency[k]);
    psd.y.push_back(s.density[k] > 0.0 ? std::log10(s.density[k] * to_unit) : NAN);
  }
  spec.series.push_back(std::move(psd));
  Series peaks;
  peaks.label = "peaks";
  peaks.style = SeriesStyle::kMarkers;
  peaks.marker = MarkerShape::kDiamond;
  peaks.marker_size = 5.0f;
  peaks.color = kTextColor;
  for (const signal::PeakMatch& p : c.peaks) {
    peaks.x.push_back(p.peak.frequency);
    peaks.y.push_back(std::log10(p.peak.density * to_unit));
  }
  if (!peaks.x.empty()) spec.series.push_back(std::move(peaks));
  for (const signal::ModalFrequency& m : result.modes) {
    if (m.frequency_hz > result.fmax) continue;
    spec.lines.push_back({PlotAxisId::kX, m.frequency_hz,
                          std::to_string(m.mode) + " " + model::mode_kind_name(m.kind) + " " +
                              units::format_number(m.frequency_hz, 3) + " Hz",
                          mode_color(m.kind), Dash::kDashed});
  }
  if (result.operating_rpm > 0.0 && result.operating_rpm / 60.0 <= result.fmax) {
    spec.lines.push_back({PlotAxisId::kX, result.operating_rpm / 60.0,
                          "1x " + units::format_number(result.operating_rpm, 3) + " rpm",
                          kMarkerLineColor, Dash::kDotted});
  }
  return spec;
}

}  // namespace bhadyn::render
