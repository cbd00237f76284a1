// Time-series CSV (docs/file-format.md "Time series CSV"): units in the header converted to SI,
// and every malformed file an InputError naming the file, the line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bhadyn/io/time_series_csv.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::io {
namespace {

TEST(TimeSeriesCsv, ReadsUnitsFromTheHeader) {
  const std::string text =
      "# synthetic\n"
      "time [s], bending_moment [ft.lbf], accel_x [g], rpm [rpm], \"wob (klbf)\"\n"
      "0.0, 1000, 0.5, 80, 20\n"
      "0.01, 2000, -1, 81, 21\n";
  const TimeSeries ts = parse_time_series_csv(text, "f.csv");
  ASSERT_EQ(ts.channels.size(), 4u);
  EXPECT_EQ(ts.time_column, "time [s]");
  EXPECT_EQ(ts.line_numbers, (std::vector<std::size_t>{3, 4}));
  EXPECT_DOUBLE_EQ(ts.time[1], 0.01);
  EXPECT_EQ(ts.channels[0].name, "bending_moment");
  EXPECT_EQ(ts.channels[0].unit, "ft.lbf");
  EXPECT_DOUBLE_EQ(ts.channels[0].values[1], 2000 * units::kFootPoundForce);
  EXPECT_EQ(ts.channels[1].dimension, units::Dimension::kAcceleration);
  EXPECT_DOUBLE_EQ(ts.channels[1].values[1], -units::kStandardGravity);
  EXPECT_DOUBLE_EQ(ts.channels[2].values[0], 80 * units::kRpm);
  EXPECT_DOUBLE_EQ(ts.channels[3].values[0], 20 * units::kKilopoundForce);
  ASSERT_NE(ts.find("Bending Moment"), nullptr);
  EXPECT_EQ(ts.find("torque"), nullptr);
  EXPECT_EQ(ts.channel_names(), "bending_moment, accel_x, rpm, wob");
}

TEST(TimeSeriesCsv, SemicolonAndDecimalComma) {
  const TimeSeries ts = parse_time_series_csv("time [ms];torque [kN.m]\n0;1,5\n2;2,5\n", "f.csv");
  EXPECT_DOUBLE_EQ(ts.time[1], 0.002);
  EXPECT_DOUBLE_EQ(ts.channels[0].values[0], 1500.0);
}

struct BadFile {
  const char* what;
  const char* text;
  const char* field;
  const char* message_part;
};

TEST(TimeSeriesCsv, BadFilesNameTheLineAndColumn) {
  const BadFile cases[] = {
      {"missing unit", "time [s], bending_moment\n0, 1\n", "line 1, column bending_moment",
       "no unit"},
      {"unknown unit", "time [s], bending_moment [ft.lbs]\n0, 1\n",
       "line 1, column bending_moment [ft.lbs]", "unknown unit \"ft.lbs\""},
      {"time not a time", "time [m], x [g]\n0, 1\n", "line 1, column time [m]", "not a time"},
      {"no time column", "t0 [s], x [g]\n0, 1\n", "line 1", "no time column"},
      {"NaN", "time [s], x [g]\n0, 1\n0.1, nan\n", "line 3, column x [g]", "not a finite number"},
      {"missing cell", "time [s], x [g], y [g]\n0, 1, 2\n0.1, 1\n", "line 3, column y [g]",
       "missing value"},
      {"text", "time [s], x [g]\n0, 1\n0.1, abc\n", "line 3, column x [g]", "\"abc\""},
  };
  for (const BadFile& c : cases) {
    try {
      parse_time_series_csv(c.text, "f.csv");
      ADD_FAILURE() << c.what << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "f.csv") << c.what;
      EXPECT_EQ(e.field(), c.field) << c.what;
      EXPECT_NE(e.message().find(c.message_part), std::string::npos)
          << c.what << ": " << e.message();
    }
  }
}

}  // namespace
}  // namespace bhadyn::io
