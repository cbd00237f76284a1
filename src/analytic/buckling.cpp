#include "bhadyn/analytic/buckling.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "bhadyn/analytic/brent.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::analytic {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using Vec4 = std::array<double, 4>;

// Heavy column, dimensionless (length unit (EI/w)^(1/3)), s from the bit, compression K - s:
// y'''' = y' - (K - s) y''. Classic RK4 with a fixed step: the solution is smooth and short.
Vec4 integrate_column(Vec4 y, double k, int steps = 2000) {
  const double h = k / steps;
  const auto f = [k](double s, const Vec4& v) {
    return Vec4{v[1], v[2], v[3], v[1] - (k - s) * v[2]};
  };
  double s = 0.0;
  for (int i = 0; i < steps; ++i) {
    const Vec4 k1 = f(s, y);
    Vec4 t;
    for (int j = 0; j < 4; ++j)
      t[j] = y[j] + 0.5 * h * k1[j];
    const Vec4 k2 = f(s + 0.5 * h, t);
    for (int j = 0; j < 4; ++j)
      t[j] = y[j] + 0.5 * h * k2[j];
    const Vec4 k3 = f(s + 0.5 * h, t);
    for (int j = 0; j < 4; ++j)
      t[j] = y[j] + h * k3[j];
    const Vec4 k4 = f(s + h, t);
    for (int j = 0; j < 4; ++j)
      y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    s += h;
  }
  return y;
}

// Characteristic determinant: two bottom solutions (unit values of the free derivatives at the
// bit), two top conditions (indices of the derivatives that vanish at the neutral point; at the
// top the compression is zero, so the shear EI y''' + F y' reduces to EI y''').
double column_determinant(double k, std::array<int, 2> free_at_bit,
                          std::array<int, 2> zero_at_top) {
  Vec4 a{0, 0, 0, 0};
  Vec4 b{0, 0, 0, 0};
  a[free_at_bit[0]] = 1.0;
  b[free_at_bit[1]] = 1.0;
  const Vec4 ya = integrate_column(a, k);
  const Vec4 yb = integrate_column(b, k);
  return ya[zero_at_top[0]] * yb[zero_at_top[1]] - ya[zero_at_top[1]] * yb[zero_at_top[0]];
}

double first_column_root(std::array<int, 2> free_at_bit, std::array<int, 2> zero_at_top) {
  const auto det = [&](double k) { return column_determinant(k, free_at_bit, zero_at_top); };
  double a = 0.1;
  double da = det(a);
  for (double b = a + 0.01; b < 10.0; b += 0.01) {
    const double db = det(b);
    if ((da < 0.0) != (db < 0.0)) return brent(det, a, b, 1e-12).root;
    a = b;
    da = db;
  }
  BHADYN_ASSERT(false, "no heavy-column root below K = 10");
  return kNaN;
}

// First zero of Ai'(-z): y'' = x y from x = 0 (Ai(0), Ai'(0)) to x = -z.
double airy_derivative_first_zero() {
  const double ai0 = 1.0 / (std::pow(3.0, 2.0 / 3.0) * std::tgamma(2.0 / 3.0));
  const double dai0 = -1.0 / (std::pow(3.0, 1.0 / 3.0) * std::tgamma(1.0 / 3.0));
  const auto dai = [=](double z) {
    const int steps = 2000;
    const double h = -z / steps;
    double x = 0.0;
    double y = ai0;
    double v = dai0;
    for (int i = 0; i < steps; ++i) {  // RK4 on (y, v)' = (v, x y)
      const double k1y = v, k1v = x * y;
      const double k2y = v + 0.5 * h * k1v, k2v = (x + 0.5 * h) * (y + 0.5 * h * k1y);
      const double k3y = v + 0.5 * h * k2v, k3v = (x + 0.5 * h) * (y + 0.5 * h * k2y);
      const double k4y = v + h * k3v, k4v = (x + h) * (y + h * k3y);
      y += h / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
      v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      x += h;
    }
    return v;
  };
  return brent(dai, 0.5, 1.5, 1e-13).root;
}

// Indices into (y, y', y'', y''').
constexpr int kY = 0, kSlope = 1, kMoment = 2, kShear = 3;

}  // namespace

double dawson_paslay_load(double ei, double buoyed_weight, double inclination, double clearance) {
  if (!(clearance > 0.0)) return kInf;
  const double q = buoyed_weight * std::sin(inclination);
  if (!(q > 0.0)) return 0.0;
  return 2.0 * std::sqrt(ei * q / clearance);
}

double helical_factor(HelicalCriterion c) {
  switch (c) {
    case HelicalCriterion::kChenLinCheatham:
      return std::sqrt(2.0);
    case HelicalCriterion::kWuJuvkamWold:
      return 2.0 * std::sqrt(2.0) - 1.0;
    case HelicalCriterion::kMitchellLoading:
      return 2.0 * std::sqrt(2.0);
    case HelicalCriterion::kMitchellUnloading:
      return std::sqrt(2.0);
  }
  return kNaN;
}

const char* helical_criterion_name(HelicalCriterion c) {
  switch (c) {
    case HelicalCriterion::kChenLinCheatham:
      return "chen_lin_cheatham";
    case HelicalCriterion::kWuJuvkamWold:
      return "wu_juvkam_wold";
    case HelicalCriterion::kMitchellLoading:
      return "mitchell_loading";
    case HelicalCriterion::kMitchellUnloading:
      return "mitchell_unloading";
  }
  return "?";
}

const char* vertical_condition_name(VerticalCondition c) {
  switch (c) {
    case VerticalCondition::kClampedFree:
      return "clamped_free";
    case VerticalCondition::kPinnedPinned:
      return "pinned_pinned";
    case VerticalCondition::kPinnedGuided:
      return "pinned_guided";
    case VerticalCondition::kFixedPinned:
      return "fixed_pinned";
    case VerticalCondition::kPinnedTension:
      return "pinned_tension";
  }
  return "?";
}

double vertical_buckling_coefficient(VerticalCondition c) {
  // Computed once per condition (thread-safe static initialisation).
  static const std::array<double, 5> k = [] {
    std::array<double, 5> v{};
    v[0] = first_column_root({kMoment, kShear}, {kMoment, kShear});  // clamped bit, free top
    v[1] = first_column_root({kSlope, kShear}, {kY, kMoment});       // pinned-pinned
    v[2] = first_column_root({kSlope, kShear}, {kSlope, kShear});    // pinned bit, guided top
    v[3] = first_column_root({kMoment, kShear}, {kY, kMoment});      // fixed bit, pinned top
    v[4] = airy_derivative_first_zero();                             // pinned bit, tension above
    return v;
  }();
  return k[static_cast<int>(c)];
}

double vertical_buckling_load(double ei, double buoyed_weight, VerticalCondition c) {
  if (!(buoyed_weight > 0.0)) return kInf;
  return vertical_buckling_coefficient(c) * std::cbrt(ei * buoyed_weight * buoyed_weight);
}

const char* buckling_state_name(BucklingState s) {
  switch (s) {
    case BucklingState::kTension:
      return "tension";
    case BucklingState::kStable:
      return "stable";
    case BucklingState::kSinusoidal:
      return "sinusoidal";
    case BucklingState::kHelical:
      return "helical";
    case BucklingState::kNoHole:
      return "no_hole";
  }
  return "?";
}

BucklingOptions BucklingOptions::from(const model::Study& study) {
  BucklingOptions o;
  o.wob = study.operating.wob;
  o.use_tool_joint_clearance = study.analysis.snaking.use_tool_joint_clearance;
  return o;
}

void BucklingOptions::validate() const {
  if (!(std::isfinite(wob) && wob >= 0.0)) {
    throw InputError("wob", "weight on bit must be finite and not negative");
  }
  if (!(sample_spacing > 0.0)) throw InputError("sample_spacing", "must be positive");
}

BucklingResult buckling(const model::Study& study, const BucklingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  BucklingResult out;
  out.wob = options.wob;
  out.helical = options.helical;
  out.vertical = options.vertical;
  out.vertical_coefficient = vertical_buckling_coefficient(options.vertical);
  const double factor = helical_factor(options.helical);
  int buckled = 0;
  for (const SectionLoads& s : string_loads(study, options.sample_spacing)) {
    SectionBuckling b;
    b.name = s.name;
    b.component_index = s.component_index;
    b.bottom = s.bottom;
    b.top = s.top;
    b.ei = s.properties.ei;
    b.buoyed_weight = s.properties.buoyed_weight;
    b.vertical_load = vertical_buckling_load(b.ei, b.buoyed_weight, options.vertical);
    b.sinusoidal_onset_wob = kInf;
    b.helical_onset_wob = kInf;
    b.max_compression = -kInf;
    bool any_hole = false;
    bool first = true;
    for (const LoadSample& p : s.samples) {
      const double force = options.wob - p.weight_below;
      b.max_compression = std::max(b.max_compression, force);
      if (!(p.hole_diameter > 0.0)) continue;
      any_hole = true;
      const double r_body = 0.5 * (p.hole_diameter - s.properties.outer_diameter);
      const double r_tj = s.tool_joint_od ? 0.5 * (p.hole_diameter - *s.tool_joint_od) : kNaN;
      const double r_contact = 0.5 * p.hole_diameter - s.contact_radius;
      const double r = options.use_tool_joint_clearance ? r_contact : r_body;
      const double fp = dawson_paslay_load(b.ei, b.buoyed_weight, p.inclination, r);
      const double f_sin = std::max(fp, b.vertical_load);
      const double f_hel = std::max(factor * fp, f_sin);
      const double onset_sin = f_sin + p.weight_below;
      b.helical_onset_wob = std::min(b.helical_onset_wob, f_hel + p.weight_below);
      if (first || onset_sin < b.sinusoidal_onset_wob) {
        first = false;
        b.sinusoidal_onset_wob = onset_sin;
        b.critical_distance_from_bit = p.distance_from_bit;
        b.inclination = p.inclination;
        b.hole_diameter = p.hole_diameter;
        b.body_clearance = r_body;
        b.tool_joint_clearance = r_tj;
        b.clearance = r;
        b.dawson_paslay_load = fp;
        b.dawson_paslay_load_tool_joint =
            s.tool_joint_od ? dawson_paslay_load(b.ei, b.buoyed_weight, p.inclination, r_tj) : kNaN;
        b.sinusoidal_load = f_sin;
        b.helical_load = f_hel;
        for (int c = 0; c < 4; ++c) {
          b.helical_loads[c] =
              std::max(helical_factor(static_cast<HelicalCriterion>(c)) * fp, f_sin);
        }
        b.axial_force = force;
      }
    }
    if (!any_hole) {
      b.state = BucklingState::kNoHole;
      b.axial_force = options.wob - s.samples.front().weight_below;
      b.critical_distance_from_bit = s.bottom;
      b.sinusoidal_onset_wob = b.helical_onset_wob = kNaN;
      b.dawson_paslay_load = b.sinusoidal_load = b.helical_load = kNaN;
      b.body_clearance = b.tool_joint_clearance = b.clearance = kNaN;
      b.dawson_paslay_load_tool_joint = kNaN;
      for (double& h : b.helical_loads)
        h = kNaN;
    } else if (options.wob >= b.helical_onset_wob) {
      b.state = BucklingState::kHelical;
    } else if (options.wob >= b.sinusoidal_onset_wob) {
      b.state = BucklingState::kSinusoidal;
    } else {
      b.state = b.max_compression > 0.0 ? BucklingState::kStable : BucklingState::kTension;
    }
    if (b.state == BucklingState::kSinusoidal || b.state == BucklingState::kHelical) ++buckled;
    out.sections.push_back(b);
  }
  std::ostringstream os;
  os << out.sections.size() << " sections screened at WOB " << options.wob / units::kKilonewton
     << " kN: " << buckled << " buckled";
  out.report.message = os.str();
  out.report.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace bhadyn::analytic
