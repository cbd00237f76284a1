#include "bhadyn/report/spectrum_report.hpp"

#include <cmath>
#include <sstream>

namespace bhadyn::report {

namespace {

using units::Dimension;

Column column(std::string title, std::string key, Dimension dimension = Dimension::kDimensionless) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = dimension;
  return c;
}

Column hz_column(std::string title, std::string key) {
  Column c = column(std::move(title), std::move(key), Dimension::kAngularVelocity);
  c.unit_override = "Hz";
  return c;
}

Column plain_column(std::string title, std::string key, int precision = 4) {
  Column c = column(std::move(title), std::move(key));
  c.precision = precision;
  return c;
}

double squared(double x) {
  return x * x;
}

// The channel's density and power in its own unit.
double psd_in_unit(const signal::ChannelSpectrum& c, double si) {
  return si / squared(c.unit_factor);
}

std::string mode_text(const signal::ModalFrequency& m) {
  return std::to_string(m.mode) + " " + model::mode_kind_name(m.kind);
}

double critical_rpm_1x(const signal::ModalFrequency& m) {
  for (const model::CriticalSpeed& c : m.critical_speeds) {
    if (c.excitation == model::Excitation::kStringOnce) return c.rpm;
  }
  return 60.0 * m.frequency_hz;
}

}  // namespace

std::string psd_unit(const signal::ChannelSpectrum& c) {
  return c.unit == "-" ? "1/Hz" : c.unit + "^2/Hz";
}

Table spectrum_mode_table(const signal::FieldSpectrum& r) {
  Table t("Natural frequencies of the case (" + r.case_name + ")");
  t.add_column(count_column("Mode", "mode"));
  t.add_column(column("Kind", "kind"));
  t.add_column(hz_column("Frequency", "frequency_hz"));
  Column rpm = column("1x critical", "critical_rpm", Dimension::kAngularVelocity);
  rpm.unit_override = "rpm";
  t.add_column(rpm);
  for (const signal::ModalFrequency& m : r.modes) {
    t.add_row({static_cast<double>(m.mode), std::string(model::mode_kind_name(m.kind)),
               m.frequency_hz * units::kHertz, critical_rpm_1x(m) * units::kRpm});
  }
  return t;
}

Table spectrum_peak_table(const signal::FieldSpectrum& r) {
  Table t("Peaks");
  t.add_column(column("Channel", "channel"));
  t.add_column(hz_column("Frequency", "frequency_hz"));
  t.add_column(plain_column("PSD", "psd"));
  t.add_column(plain_column("Band power", "band_power"));
  t.add_column(column("Level unit", "psd_unit"));
  t.add_column(plain_column("Over floor", "prominence", 3));
  t.add_column(column("Nearest mode", "nearest_mode"));
  t.add_column(hz_column("Mode frequency", "mode_frequency_hz"));
  t.add_column(plain_column("Difference [%]", "relative_difference_percent", 3));
  t.add_column(plain_column("Difference [bins]", "difference_bins", 3));
  t.add_column(plain_column("Order [x rpm]", "order", 3));
  for (const signal::ChannelSpectrum& c : r.channels) {
    for (const signal::PeakMatch& p : c.peaks) {
      std::vector<Cell> row = {c.name,
                               p.peak.frequency * units::kHertz,
                               psd_in_unit(c, p.peak.density),
                               psd_in_unit(c, p.peak.band_power),
                               psd_unit(c),
                               p.peak.prominence};
      if (p.nearest) {
        row.insert(row.end(), {mode_text(*p.nearest), p.nearest->frequency_hz * units::kHertz,
                               100.0 * p.relative_difference, p.difference_bins});
      } else {
        row.insert(row.end(),
                   {std::string("-"), std::string("-"), std::string("-"), std::string("-")});
      }
      row.push_back(p.order > 0.0 ? Cell{p.order} : Cell{std::string("-")});
      t.add_row(std::move(row));
    }
  }
  return t;
}

Table spectrum_density_table(const signal::FieldSpectrum& r, const signal::ChannelSpectrum& c) {
  Table t(c.name);
  t.add_column(hz_column("Frequency", "frequency_hz"));
  t.add_column(plain_column(c.name + " PSD [" + psd_unit(c) + "]", "psd", 6));
  const signal::Spectrum& s = c.spectrum;
  for (std::size_t k = 0; k < s.frequency.size() && s.frequency[k] <= r.fmax; ++k) {
    t.add_row({s.frequency[k] * units::kHertz, psd_in_unit(c, s.density[k])});
  }
  return t;
}

std::string field_spectrum_text(const signal::FieldSpectrum& r) {
  std::ostringstream os;
  os << "Spectrum of " << r.file << ": " << r.samples << " samples at "
     << format_number(r.sample_rate, 6) << " Hz (" << format_number(r.duration, 6) << " s)\n";
  if (!r.channels.empty()) {
    const signal::Spectrum& s = r.channels.front().spectrum;
    os << "Welch PSD: " << signal::window_name(s.window) << " window, segments of "
       << s.segment_samples << " samples (" << format_number(s.segment_samples / r.sample_rate, 4)
       << " s), " << format_number(100.0 * s.overlap, 3) << " % overlap, " << s.segments
       << " averages, " << signal::detrend_name(s.detrend) << " removed; resolution "
       << format_number(s.resolution, 4) << " Hz, peaks searched up to " << format_number(r.fmax, 4)
       << " Hz\n";
  }
  if (!r.case_name.empty()) {
    os << "Model: " << r.modes_source << "\n";
    if (!r.modes_report.ok()) {
      os << "Modes: " << status_name(r.modes_report.status) << ": " << r.modes_report.message
         << " (peaks are not compared)\n";
    } else {
      if (r.operating_rpm > 0.0) {
        os << "Operating speed " << format_number(r.operating_rpm, 4) << " rpm ("
           << format_number(r.operating_rpm / 60.0, 4) << " Hz): the order is f / (rpm / 60)\n";
      }
      os << "\n" << spectrum_mode_table(r).to_text(units::UnitSystem::kSi);
    }
  }
  for (const signal::ChannelSpectrum& c : r.channels) {
    os << "\nChannel " << c.name << " [" << c.unit << "]: RMS "
       << format_number(std::sqrt(c.variance) / c.unit_factor, 4) << " " << c.unit
       << ", noise floor " << format_number(psd_in_unit(c, c.noise_floor), 4) << " " << psd_unit(c)
       << ", " << c.peaks.size() << " peak(s) at least " << format_number(r.min_prominence, 3)
       << " x above it\n";
  }
  const Table peaks = spectrum_peak_table(r);
  if (!peaks.rows().empty()) os << "\n" << peaks.to_text(units::UnitSystem::kSi);
  return os.str();
}

nlohmann::json field_spectrum_json(const signal::FieldSpectrum& r) {
  nlohmann::json j;
  j["file"] = r.file;
  j["samples"] = r.samples;
  j["sample_rate_hz"] = r.sample_rate;
  j["duration_s"] = r.duration;
  j["fmax_hz"] = r.fmax;
  if (!r.channels.empty()) {
    const signal::Spectrum& s = r.channels.front().spectrum;
    j["welch"] = {{"window", signal::window_name(s.window)},
                  {"detrend", signal::detrend_name(s.detrend)},
                  {"segment_samples", s.segment_samples},
                  {"segment_s", s.segment_samples / r.sample_rate},
                  {"segments", s.segments},
                  {"overlap", s.overlap},
                  {"resolution_hz", s.resolution},
                  {"noise_bandwidth_hz", s.noise_bandwidth}};
  }
  if (r.case_name.empty()) {
    j["case"] = nullptr;
  } else {
    nlohmann::json modes = nlohmann::json::array();
    for (const signal::ModalFrequency& m : r.modes) {
      nlohmann::json cs = nlohmann::json::array();
      for (const model::CriticalSpeed& c : m.critical_speeds) {
        cs.push_back({{"excitation", model::excitation_name(c.excitation)},
                      {"multiple", c.multiple},
                      {"label", c.label},
                      {"critical_rpm", c.rpm}});
      }
      modes.push_back({{"mode", m.mode},
                       {"kind", model::mode_kind_name(m.kind)},
                       {"frequency_hz", m.frequency_hz},
                       {"critical_speeds", cs}});
    }
    j["case"] = {{"name", r.case_name},
                 {"modes_source", r.modes_source},
                 {"status", status_name(r.modes_report.status)},
                 {"message", r.modes_report.message},
                 {"operating_rpm", r.operating_rpm},
                 {"modes", modes}};
  }
  nlohmann::json channels = nlohmann::json::array();
  for (const signal::ChannelSpectrum& c : r.channels) {
    nlohmann::json f = nlohmann::json::array(), d = nlohmann::json::array();
    for (std::size_t k = 0; k < c.spectrum.frequency.size() && c.spectrum.frequency[k] <= r.fmax;
         ++k) {
      f.push_back(c.spectrum.frequency[k]);
      d.push_back(psd_in_unit(c, c.spectrum.density[k]));
    }
    nlohmann::json peaks = nlohmann::json::array();
    for (const signal::PeakMatch& p : c.peaks) {
      nlohmann::json pj = {{"frequency_hz", p.peak.frequency},
                           {"psd", psd_in_unit(c, p.peak.density)},
                           {"band_power", psd_in_unit(c, p.peak.band_power)},
                           {"prominence", p.peak.prominence},
                           {"order", p.order}};
      if (p.nearest) {
        pj["nearest_mode"] = {{"mode", p.nearest->mode},
                              {"kind", model::mode_kind_name(p.nearest->kind)},
                              {"frequency_hz", p.nearest->frequency_hz},
                              {"relative_difference", p.relative_difference},
                              {"difference_bins", p.difference_bins}};
      } else {
        pj["nearest_mode"] = nullptr;
      }
      peaks.push_back(pj);
    }
    channels.push_back({{"name", c.name},
                        {"unit", c.unit},
                        {"psd_unit", psd_unit(c)},
                        {"variance", c.variance / squared(c.unit_factor)},
                        {"rms", std::sqrt(c.variance) / c.unit_factor},
                        {"noise_floor", psd_in_unit(c, c.noise_floor)},
                        {"frequency_hz", f},
                        {"psd", d},
                        {"peaks", peaks}});
  }
  j["channels"] = channels;
  return j;
}

}  // namespace bhadyn::report
