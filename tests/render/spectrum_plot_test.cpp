// The spectrum plot (`bhadyn spectrum --png`) draws the result it is given: log10 of the density
// in the channel's unit, the peaks as markers at their interpolated frequency, one labelled
// vertical line per modal frequency below fmax, the 1x line of the operating speed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bhadyn/model/units.hpp"
#include "bhadyn/render/headless.hpp"
#include "bhadyn/render/spectrum_plot.hpp"

namespace bhadyn::render {
namespace {

signal::FieldSpectrum tone_with_modes() {
  const double fs = 40.0;
  std::vector<double> x(40 * 64);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = 100.0 * std::sin(2.0 * std::numbers::pi * 2.5 * static_cast<double>(i) / fs);
  signal::WelchOptions w;
  w.segment_samples = 320;  // 8 s: 0.125 Hz bins
  const std::vector<signal::ModalFrequency> modes = {
      {model::ModeKind::kLateral, 1, 2.4, {}},
      {model::ModeKind::kTorsional, 3, 7.0, {}},
      {model::ModeKind::kAxial, 4, 30.0, {}}};  // above fmax: not drawn
  signal::FieldSpectrum r;
  r.sample_rate = fs;
  r.fmax = 10.0;
  r.case_name = "test case";
  r.modes = modes;
  r.operating_rpm = 60.0;
  signal::PeakOptions p;
  p.fmax = r.fmax;
  // Moment in ft.lbf: the density is plotted in ft.lbf^2/Hz.
  std::vector<double> si(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    si[i] = x[i] * units::kFootPoundForce;
  r.channels.push_back(signal::channel_spectrum("bending_moment", "ft.lbf", units::kFootPoundForce,
                                                si, fs, w, p, modes, 60.0));
  return r;
}

TEST(SpectrumPlot, LogDensityPeaksAndModeLines) {
  const signal::FieldSpectrum r = tone_with_modes();
  const PlotSpec spec = spectrum_plot(r, r.channels[0]);
  EXPECT_EQ(spec.y.unit, "ft.lbf^2/Hz");
  ASSERT_EQ(spec.series.size(), 2u);
  const Series& psd = spec.series[0];
  // log10 of the density in ft.lbf^2/Hz at the tone's bin (2.5 Hz = bin 20).
  const signal::Spectrum& s = r.channels[0].spectrum;
  const double in_unit = s.density[20] / (units::kFootPoundForce * units::kFootPoundForce);
  ASSERT_GT(psd.x.size(), 20u);
  EXPECT_DOUBLE_EQ(psd.x[19], 2.5);  // the DC bin is not drawn
  EXPECT_NEAR(psd.y[19], std::log10(in_unit), 1e-12);
  ASSERT_EQ(spec.series[1].x.size(), 1u);
  EXPECT_NEAR(spec.series[1].x[0], 2.5, 0.01);
  // Lateral 1 and torsional 3 below fmax, then the 1x line at 1 Hz.
  ASSERT_EQ(spec.lines.size(), 3u);
  EXPECT_DOUBLE_EQ(spec.lines[0].value, 2.4);
  EXPECT_EQ(spec.lines[0].label, "1 lateral 2.4 Hz");
  EXPECT_EQ(spec.lines[1].label, "3 torsional 7 Hz");
  EXPECT_DOUBLE_EQ(spec.lines[2].value, 1.0);
  EXPECT_EQ(spec.x.max.value_or(0.0), 10.0);
  // It draws off-screen.
  HeadlessRenderer renderer(800, 400);
  renderer.frame(
      [&] { draw_plot(ImGui::GetBackgroundDrawList(), ImVec2(0, 0), ImVec2(800, 400), spec); });
}

}  // namespace
}  // namespace bhadyn::render
