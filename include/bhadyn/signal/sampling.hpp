#pragma once
// Uniform sampling, which the Welch estimator needs: a time column whose steps all equal its
// median step within a tolerance. Field data are not resampled: a gap, a repeated or a jittered
// time stamp is an InputError naming the row, so that a spectrum is never computed on a wrong
// clock.

#include <cstddef>
#include <span>
#include <string>

namespace bhadyn::signal {

// [-] a step may differ from the median step by this fraction (time stamps printed with 4 to 6
// significant digits round by up to about 0.1 % of a 200 Hz step)
inline constexpr double kSampleIntervalTolerance = 0.01;

// [s] the sample interval of `time` [s], its mean step (at least two samples, strictly increasing,
// every step within `tolerance` of the median step). Throws InputError naming the row: field "line
// N, column COLUMN" when `line_numbers` (one per sample, 1-based file lines) is given, else
// "COLUMN[i]".
double uniform_sample_interval(std::span<const double> time, const std::string& column,
                               std::span<const std::size_t> line_numbers = {},
                               double tolerance = kSampleIntervalTolerance);

}  // namespace bhadyn::signal
