#include "bhadyn/signal/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"

namespace bhadyn::signal {

namespace {

std::string row_field(const std::string& column, std::span<const std::size_t> lines,
                      std::size_t i) {
  if (i < lines.size()) return "line " + std::to_string(lines[i]) + ", column " + column;
  return column + "[" + std::to_string(i) + "]";
}

}  // namespace

double uniform_sample_interval(std::span<const double> time, const std::string& column,
                               std::span<const std::size_t> line_numbers, double tolerance) {
  if (time.size() < 2) {
    throw InputError(
        column, "a time series needs at least two samples, got " + std::to_string(time.size()));
  }
  for (std::size_t i = 1; i < time.size(); ++i) {
    if (!(time[i] > time[i - 1])) {
      throw InputError(row_field(column, line_numbers, i),
                       "time " + units::format_number(time[i], 8) +
                           " s does not increase (previous sample " +
                           units::format_number(time[i - 1], 8) + " s)");
    }
  }
  // The median step is the clock (one gap does not move it); every step must match it.
  std::vector<double> steps(time.size() - 1);
  for (std::size_t i = 1; i < time.size(); ++i)
    steps[i - 1] = time[i] - time[i - 1];
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  const double median = steps[steps.size() / 2];
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double step = time[i] - time[i - 1];
    if (std::abs(step - median) > tolerance * median) {
      throw InputError(
          row_field(column, line_numbers, i),
          "non-uniform sampling: the step to this sample is " + units::format_number(step, 6) +
              " s, the record's median step " + units::format_number(median, 6) +
              " s (a spectrum needs a uniform clock within " +
              units::format_number(100.0 * tolerance, 3) + " %; resample the record first)");
    }
  }
  return (time.back() - time.front()) / static_cast<double>(time.size() - 1);
}

}  // namespace bhadyn::signal
