// bhadyn spectrum DATA.csv [--case CASE]: field data against the model. The Welch spectra and
// peaks of a recorded time series (time plus channels, units in the header) and, with a case,
// each peak's nearest straight-hole natural frequency; text, JSON, CSV and a PNG per channel.

#include <charconv>
#include <filesystem>
#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/io/time_series_csv.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/text.hpp"
#include "bhadyn/report/spectrum_report.hpp"
#include "bhadyn/study/field_spectrum.hpp"
#include "commands.hpp"
#if BHADYN_HAVE_GUI
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/render/spectrum_plot.hpp"
#endif

namespace bhadyn::app {

namespace {

struct SpectrumCli {
  std::string data_path;
  std::string case_path;
  std::vector<std::string> channels;
  std::string segment;  // "8 s" or a sample count
  double overlap = 0.5;
  std::string fmax;  // "20 Hz"
  double prominence = 10.0;
  std::string detrend = "mean";
  std::string window = "hann";
  std::string png;
  std::string json;
  std::string csv_dir;
};

// "--segment 1600" (samples) or "--segment '8 s'" (a duration).
void set_segment(const std::string& text, signal::WelchOptions& w) {
  const std::string_view t = model::trim(text);
  int samples = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), samples);
  if (ec == std::errc() && ptr == t.data() + t.size()) {
    if (samples < 1) throw InputError("option --segment", "a sample count must be positive");
    w.segment_samples = samples;
    return;
  }
  w.segment_duration = io::parse_option_quantity(text, units::Dimension::kTime, "s", "--segment");
  if (!(w.segment_duration > 0.0)) {
    throw InputError("option --segment",
                     "the segment duration must be positive, got \"" + text + "\"");
  }
}

// FILE for one channel; FILE's stem + "_" + channel + extension for several.
std::filesystem::path png_path(const std::string& png, const std::string& channel, bool several) {
  if (!several) return png;
  std::filesystem::path p(png);
  return p.parent_path() / (p.stem().string() + "_" + channel + p.extension().string());
}

void write_pngs(const SpectrumCli& cli, const signal::FieldSpectrum& r) {
#if BHADYN_HAVE_GUI
  for (const signal::ChannelSpectrum& c : r.channels) {
    const std::filesystem::path path = png_path(cli.png, c.name, r.channels.size() > 1);
    render::write_png(path, render::render_panels({render::spectrum_plot(r, c)}, 1200, 700));
    if (cli.json != "-") std::cout << "wrote " << path.string() << "\n";
  }
#else
  (void)r;
  throw InputError("option --png",
                   "this bhadyn was built without the render layer (" + cli.png + " not written)");
#endif
}

int run_spectrum(const SpectrumCli& cli) {
  study::FieldSpectrumOptions options;
  options.channels = cli.channels;
  if (!cli.segment.empty()) set_segment(cli.segment, options.welch);
  options.welch.overlap = cli.overlap;
  options.welch.detrend = cli.detrend == "linear" ? signal::Detrend::kLinear
                          : cli.detrend == "none" ? signal::Detrend::kNone
                                                  : signal::Detrend::kMean;
  options.welch.window =
      cli.window == "rectangular" ? signal::Window::kRectangular : signal::Window::kHann;
  options.peaks.min_prominence = cli.prominence;
  if (!cli.fmax.empty()) {
    options.peaks.fmax =
        io::parse_option_quantity(cli.fmax, units::Dimension::kAngularVelocity, "Hz", "--fmax") /
        units::kHertz;
    if (!(options.peaks.fmax > 0.0)) {
      throw InputError("option --fmax", "must be > 0, got \"" + cli.fmax + "\"");
    }
  }
  const io::TimeSeries series = io::load_time_series_csv(cli.data_path);
  std::optional<model::Study> study;
  if (!cli.case_path.empty()) {
    CommonOptions common;
    common.case_path = cli.case_path;
    study = load_case(common);
  }
  const signal::FieldSpectrum r = study::field_spectrum(series, options, study ? &*study : nullptr);

  if (cli.json != "-") std::cout << report::field_spectrum_text(r);
  if (!cli.json.empty()) {
    CommonOptions common;
    common.json_path = cli.json;
    write_json_output(common, report::field_spectrum_json(r).dump(2));
  }
  if (!cli.csv_dir.empty()) {
    const std::filesystem::path dir(cli.csv_dir);
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "peaks.csv",
                          report::spectrum_peak_table(r).to_csv(units::UnitSystem::kSi));
    for (const signal::ChannelSpectrum& c : r.channels) {
      io::write_file_atomic(dir / ("psd_" + c.name + ".csv"),
                            report::spectrum_density_table(r, c).to_csv(units::UnitSystem::kSi));
    }
  }
  if (!cli.png.empty()) write_pngs(cli, r);
  if (!r.case_name.empty() && !r.modes_report.ok()) {
    std::cerr << "error: the case's modes: " << status_name(r.modes_report.status) << ": "
              << r.modes_report.message << "\n";
    return kExitNumerical;
  }
  return kExitOk;
}

const Registrar registrar{Command{
    "spectrum",
    "Field data against the model: Welch spectra and peaks of a time series, each peak's "
    "nearest natural frequency of a case",
    75, [](CLI::App& cmd) -> std::function<int()> {
      auto cli = std::make_shared<SpectrumCli>();
      cmd.add_option("DATA", cli->data_path,
                     "Time series CSV: a time column and channels, units in the header "
                     "(\"time [s], bending_moment [ft.lbf]\"), see docs/file-format.md")
          ->required();
      cmd.add_option("--case", cli->case_path,
                     "Case file whose straight-hole natural frequencies (critical-speeds) the "
                     "peaks are compared with; without it: spectra and peaks only");
      cmd.add_option("--channel", cli->channels,
                     "Channel to analyse (repeatable; default: every channel)");
      cmd.add_option("--segment", cli->segment,
                     "Welch segment: a duration (\"8 s\") or a sample count (default: about 8 "
                     "averages of the record)");
      cmd.add_option("--overlap", cli->overlap,
                     "Overlap of the segments, a fraction (default 0.5)");
      cmd.add_option("--fmax", cli->fmax,
                     "Highest frequency searched and plotted (\"20 Hz\", a bare number in Hz; "
                     "default: the Nyquist frequency)");
      cmd.add_option("--prominence", cli->prominence,
                     "A peak's least ratio to the noise floor, the median density (default 10)");
      cmd.add_option("--detrend", cli->detrend, "Per segment: mean (default), linear or none")
          ->check(CLI::IsMember({"mean", "linear", "none"}));
      cmd.add_option("--window", cli->window, "hann (default) or rectangular")
          ->check(CLI::IsMember({"hann", "rectangular"}));
      cmd.add_option("--png", cli->png,
                     "Write the plot (log PSD, peaks, modal frequencies) as PNG to FILE; with "
                     "several channels FILE_<channel>.png each");
      cmd.add_option("--json", cli->json, "Write the full result as JSON to PATH ('-' = stdout)");
      cmd.add_option("--csv", cli->csv_dir, "Write peaks.csv and psd_<channel>.csv into DIR");
      return [cli] { return run_spectrum(*cli); };
    }}};

}  // namespace

}  // namespace bhadyn::app
