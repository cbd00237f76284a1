#include "bhadyn/render/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bhadyn::render {

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);  // in [1, 10)
  double nice = 10.0;
  if (round) {
    if (fraction < 1.5) {
      nice = 1.0;
    } else if (fraction < 3.0) {
      nice = 2.0;
    } else if (fraction < 7.0) {
      nice = 5.0;
    }
  } else {
    if (fraction <= 1.0) {
      nice = 1.0;
    } else if (fraction <= 2.0) {
      nice = 2.0;
    } else if (fraction <= 5.0) {
      nice = 5.0;
    }
  }
  return nice * std::pow(10.0, exponent);
}

TickSet nice_ticks(double lo, double hi, int target) {
  if (lo > hi) std::swap(lo, hi);
  if (!(hi - lo > 1e-12 * std::max(std::abs(lo), std::abs(hi)))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  // Heckbert first rounds the range up to a nice number, which can waste a third of the axis;
  // rounding the step alone keeps the axis tight (3048 -> 0..3500 by 500, not 0..4000 by 1000).
  const double step = nice_number((hi - lo) / (target - 1), true);
  TickSet t;
  t.step = step;
  // A small tolerance so that a data bound sitting on a tick does not add an empty interval.
  t.lo = std::floor(lo / step + 1e-9) * step;
  t.hi = std::ceil(hi / step - 1e-9) * step;
  const int n = static_cast<int>(std::lround((t.hi - t.lo) / step));
  for (int i = 0; i <= n; ++i)
    t.values.push_back(t.lo + i * step);
  return t;
}

std::string format_tick(double value, double step) {
  if (std::abs(value) < 1e-9 * std::abs(step)) return "0";
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 8);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string format_value(double value) {
  const double a = std::abs(value);
  const int decimals = a >= 100.0 ? 0 : a >= 10.0 ? 1 : a >= 1.0 ? 2 : 3;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0')
      s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  // A new string rather than `s = "0"`: gcc 12 at -O2 with -fsanitize=address,undefined reports a
  // false -Wrestrict overlap for that assignment after the pop_back loop (an error under -Werror).
  if (s == "-0") return std::string("0");
  return s;
}

}  // namespace bhadyn::render
