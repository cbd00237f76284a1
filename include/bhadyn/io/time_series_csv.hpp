#pragma once
// Time series as data loggers and `bhadyn simulate` write them (docs/file-format.md, "Time series
// CSV"): a header line naming a time column and the channels, each with its unit in brackets or
// parentheses ("time [s], bending_moment [ft.lbf], accel_x [g], rpm [rpm]"), then one sample per
// line. The CSV conventions of io/csv.hpp (separators, quotes, '#' comments, decimal comma).
// Every channel needs a unit bhadyn knows (units.hpp); values are converted to SI.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/model/units.hpp"

namespace bhadyn::io {

struct TimeSeriesChannel {
  std::string name;  // as written in the header, without the unit: "bending_moment"
  std::string unit;  // as written: "ft.lbf"
  units::Dimension dimension = units::Dimension::kDimensionless;
  double unit_factor = 1.0;    // SI value of one `unit`
  std::vector<double> values;  // [SI] one per sample
};

struct TimeSeries {
  std::string file;                       // the file's name, for messages
  std::string time_column;                // header text of the time column, "time [s]"
  std::vector<double> time;               // [s]
  std::vector<std::size_t> line_numbers;  // 1-based file line of each sample
  std::vector<TimeSeriesChannel> channels;
  // The channel of that name (as written or normalised: "Bending Moment" finds
  // "bending_moment"); nullptr when there is none.
  const TimeSeriesChannel* find(std::string_view name) const;
  std::string channel_names() const;  // "bending_moment, accel_x, rpm" for messages
};

// Throws InputError with file = file_label and field "line N, column TITLE" (a missing or
// unknown unit, a cell that is not a finite number, a row with too few cells) or "line N" (no
// time column, no channel).
TimeSeries parse_time_series_csv(std::string_view text, const std::string& file_label);
TimeSeries load_time_series_csv(const std::filesystem::path& path);

}  // namespace bhadyn::io
