#include "bhadyn/basic/critical_speeds.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "bhadyn/model/bit_excitation.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::basic {

const char* operating_verdict_name(OperatingVerdict v) {
  switch (v) {
    case OperatingVerdict::kClear:
      return "clear";
    case OperatingVerdict::kInBand:
      return "in_band";
    case OperatingVerdict::kNotChecked:
      return "not_checked";
  }
  return "?";
}

CriticalSpeedOptions CriticalSpeedOptions::from_study(const model::Study& study) {
  CriticalSpeedOptions o;
  o.modal = ModalOptions::from_study(study);
  o.avoid_band = study.analysis.modal.avoid_band;
  return o;
}

void CriticalSpeedOptions::validate() const {
  modal.validate();
  if (!(std::isfinite(avoid_band) && avoid_band >= 0.0 && avoid_band < 1.0)) {
    throw InputError("analysis.modal.avoid_band", "must be in [0, 1) (a fraction, 0.15 = +-15 %)");
  }
  if (!(std::isfinite(max_rpm) && max_rpm >= 0.0)) {
    throw InputError("max_rpm", "must be zero (automatic) or positive");
  }
  if (!(std::isfinite(required_rpm) && required_rpm >= 0.0)) {
    throw InputError("required_rpm", "must be zero (automatic) or positive");
  }
  if (max_modes < 1 || max_modes > kMaxModeCount) {
    throw InputError("max_modes", "must be between 1 and " + std::to_string(kMaxModeCount));
  }
}

double required_rpm(const model::Study& study, double avoid_band) {
  const double n = std::max({study.operating.rotary_speed / units::kRpm,
                             study.ranges.rotary_speed.to / units::kRpm, kDefaultRpmLimit});
  return n / (1.0 - avoid_band);
}

namespace {

struct Drive {
  int bit_multiple = 0;
  double motor_rpm = 0.0;  // [rpm]
  int motor_lobes = 0;
};

Drive drive_of(const model::Study& study) {
  Drive d;
  d.bit_multiple = model::bit_excitation(study.bha).multiple;
  for (const model::Component& c : study.bha.components) {
    if (c.motor && d.motor_lobes == 0) {
      d.motor_lobes = c.motor->rotor_lobes;
      // [rev/m3] x [m3/s] = rev/s -> rpm
      d.motor_rpm = c.motor->rev_per_volume * study.operating.flow_rate * 60.0;
    }
  }
  return d;
}

bool has_motor(const Drive& d) {
  return d.motor_rpm > 0.0 && d.motor_lobes > 0;
}

// [Hz] highest frequency needed so that every excitation is complete on [0, required] rpm.
double needed_frequency(const Drive& d, double required) {
  double f = required / 60.0;
  if (d.bit_multiple > 0) f = std::max(f, d.bit_multiple * (required + d.motor_rpm) / 60.0);
  if (has_motor(d)) {
    const double nut = d.motor_lobes * d.motor_rpm;
    f = std::max(f, std::max(nut, required - nut) / 60.0);
  }
  return f;
}

std::vector<Coverage> coverage_of(const Drive& d, double f_max, double max_rpm, double required) {
  std::vector<Coverage> out;
  const double f60 = 60.0 * f_max;
  auto push = [&](Excitation e, int k, std::string name, double from, double to) {
    Coverage c;
    c.excitation = e;
    c.multiple = k;
    c.name = std::move(name);
    c.from_rpm = std::max(0.0, from);
    c.to_rpm = std::max(0.0, std::min(to, max_rpm));
    c.complete = c.from_rpm <= 0.0 && c.to_rpm >= std::min(required, max_rpm) * (1.0 - 1e-12);
    out.push_back(std::move(c));
  };
  push(Excitation::kStringOnce, 1, "1x", 0.0, f60);
  if (d.bit_multiple > 0) {
    push(Excitation::kBitPass, d.bit_multiple, std::to_string(d.bit_multiple) + "x", 0.0,
         f60 / d.bit_multiple - d.motor_rpm);
  }
  if (has_motor(d)) {
    const double nut = d.motor_lobes * d.motor_rpm;
    push(Excitation::kMotorNutation, d.motor_lobes, "motor", nut - f60, nut + f60);
  }
  return out;
}

}  // namespace

CriticalSpeedResult critical_speeds_from_modes(const model::Study& study, ModalResult modal,
                                               const CriticalSpeedOptions& options) {
  options.validate();
  CriticalSpeedResult r;
  r.modal = std::move(modal);
  r.report = r.modal.report;
  r.operating_rpm = study.operating.rotary_speed / units::kRpm;
  r.required_rpm =
      options.required_rpm > 0.0 ? options.required_rpm : required_rpm(study, options.avoid_band);
  r.mode_count = static_cast<int>(r.modal.modes.size());
  const double rpm_scale = std::max(r.operating_rpm, study.ranges.rotary_speed.to / units::kRpm);
  const double max_rpm = options.max_rpm > 0.0 ? options.max_rpm : std::max(300.0, 1.5 * rpm_scale);

  const Drive drive = drive_of(study);
  r.bit_multiple = drive.bit_multiple;
  r.motor_rpm = drive.motor_rpm;
  r.motor_lobes = drive.motor_lobes;
  if (!r.report.ok()) return r;
  mark_lateral_pairs(r.modal.modes);

  auto add = [&](double rpm, const Mode& m, Excitation e, int k, std::string label) {
    if (!(rpm > 0.0) || rpm > max_rpm) return;
    CriticalSpeed cs;
    cs.rpm = rpm;
    cs.mode = m.index;
    cs.kind = m.kind;
    cs.frequency_hz = m.frequency_hz;
    cs.excitation = e;
    cs.multiple = k;
    cs.label = std::move(label);
    cs.band_low = rpm * (1.0 - options.avoid_band);
    cs.band_high = rpm * (1.0 + options.avoid_band);
    r.critical_speeds.push_back(cs);
  };

  for (const Mode& m : r.modal.modes) {
    if (m.pair_of != 0) continue;  // the other plane of a degenerate pair: same critical speeds
    const double f60 = 60.0 * m.frequency_hz;  // [rpm] equivalent of the frequency
    if (m.kind == ModeKind::kLateral) {
      add(f60, m, Excitation::kStringOnce, 1, "1x (mass imbalance, whirl, bent housing)");
      if (has_motor(drive)) {
        const double nut = r.motor_lobes * r.motor_rpm;
        std::ostringstream os;
        os << "motor nutation " << r.motor_lobes << " x " << std::lround(r.motor_rpm)
           << " rpm motor";
        add(nut - f60, m, Excitation::kMotorNutation, r.motor_lobes, os.str());
        add(nut + f60, m, Excitation::kMotorNutation, r.motor_lobes, os.str());
      }
    } else if (r.bit_multiple > 0) {
      std::ostringstream os;
      os << r.bit_multiple << "x bit (" << (r.bit_multiple == 3 ? "roller cone / " : "")
         << "blade pass) at the bit speed, " << mode_kind_name(m.kind);
      add(f60 / r.bit_multiple - r.motor_rpm, m, Excitation::kBitPass, r.bit_multiple, os.str());
    }
  }
  std::sort(r.critical_speeds.begin(), r.critical_speeds.end(),
            [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.rpm < b.rpm; });

  // Merged avoid bands.
  for (const CriticalSpeed& c : r.critical_speeds) {
    if (!r.avoid_bands_rpm.empty() && c.band_low <= r.avoid_bands_rpm.back().second) {
      r.avoid_bands_rpm.back().second = std::max(r.avoid_bands_rpm.back().second, c.band_high);
    } else {
      r.avoid_bands_rpm.emplace_back(c.band_low, c.band_high);
    }
  }
  for (const auto& [lo, hi] : r.avoid_bands_rpm) {
    if (r.operating_rpm >= lo && r.operating_rpm <= hi) r.operating_in_band = true;
  }

  // Coverage and the verdict: clear only if every critical speed whose band could contain the
  // operating speed (op / (1 + b) .. op / (1 - b)) has been computed, for every excitation.
  double f_max = 0.0;
  for (const Mode& m : r.modal.modes)
    f_max = std::max(f_max, m.frequency_hz);
  r.coverage = coverage_of(drive, f_max, max_rpm, r.required_rpm);
  r.complete = true;
  bool around_operating = true;
  const double lo = r.operating_rpm / (1.0 + options.avoid_band);
  const double hi = r.operating_rpm / (1.0 - options.avoid_band);
  for (const Coverage& c : r.coverage) {
    r.complete = r.complete && c.complete;
    if (c.from_rpm > lo || c.to_rpm < hi) around_operating = false;
  }
  if (r.operating_in_band) {
    r.verdict = OperatingVerdict::kInBand;
  } else {
    r.verdict = around_operating ? OperatingVerdict::kClear : OperatingVerdict::kNotChecked;
  }
  return r;
}

CriticalSpeedResult critical_speeds(const model::Study& study,
                                    const CriticalSpeedOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const StraightHoleModel model = build_straight_hole(study, options.modal.model);
  const double assembly =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double required =
      options.required_rpm > 0.0 ? options.required_rpm : required_rpm(study, options.avoid_band);
  const double f_need = needed_frequency(drive_of(study), required);
  const fem::SparseMatrix k = model.stiffness();
  ModalOptions mo = options.modal;
  ModalResult modal;
  bool capped = false;
  int solves = 0;
  for (;;) {
    modal = modal_analysis(model, k, mo);
    ++solves;
    if (!modal.report.ok() || modal.modes.empty()) break;
    const bool all_modes = static_cast<int>(modal.modes.size()) < mo.mode_count;
    if (modal.modes.back().frequency_hz >= f_need || all_modes) break;
    if (mo.mode_count >= options.max_modes) {
      capped = true;
      break;
    }
    mo.mode_count = std::min(2 * mo.mode_count, options.max_modes);
  }
  modal.assembly_seconds = assembly;
  CriticalSpeedOptions co = options;
  co.required_rpm = required;
  CriticalSpeedResult r = critical_speeds_from_modes(study, std::move(modal), co);
  r.mode_count = mo.mode_count;
  r.mode_cap_reached = capped;
  if (r.report.ok()) {
    std::ostringstream os;
    os << r.report.message << "; " << r.mode_count << " modes requested (" << solves
       << (solves == 1 ? " solve" : " solves") << "); critical speeds complete";
    for (std::size_t i = 0; i < r.coverage.size(); ++i) {
      const Coverage& c = r.coverage[i];
      os << (i == 0 ? " " : ", ");
      if (c.from_rpm > 0.0) os << "from " << std::lround(c.from_rpm) << " ";
      os << "up to " << std::lround(c.to_rpm) << " rpm for " << c.name;
    }
    if (capped) {
      os << " (mode cap " << options.max_modes << " reached before " << std::lround(required)
         << " rpm)";
    }
    r.report.message = os.str();
  }
  return r;
}

}  // namespace bhadyn::basic
