// The case file's named sensors (docs/file-format.md, "Sensors"): read with units, saved and read
// back unchanged, and every bad value named by its field.
#include <gtest/gtest.h>

#include <filesystem>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/sensor.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::io {
namespace {

using nlohmann::json;

// 100 ft of BHA (bit 1 ft, collar 99 ft with an MWD sensor 30 ft above its lower end).
json sensor_case() {
  return json::parse(R"({
    "bhadyn": 1, "name": "sensors", "units": "oilfield",
    "bha": [
      {"type": "bit", "length": 1, "od": 8.5, "id": 2.0},
      {"type": "drill_collar", "length": 99, "od": 6.5, "id": 2.8125, "sensors": [30]}
    ],
    "survey": [{"md": 0, "inc": 0, "azi": 0}, {"md": 10000, "inc": 20, "azi": 50}],
    "hole": [{"from": 0, "to": 10000, "diameter": 8.5}],
    "sensors": [{"name": "near_bit", "distance_from_bit": "2 m"},
                {"name": "top", "distance_from_bit": 100}]
  })");
}

const ToolLibrary& empty_library() {
  static const ToolLibrary lib;
  return lib;
}

model::Study parse(const json& doc) {
  return parse_study(doc, empty_library(), ".", "case.json");
}

void expect_error(const json& doc, const std::string& field, const std::string& needle) {
  try {
    parse(doc);
    FAIL() << "accepted; expected an error on " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
  }
}

TEST(CaseSensors, NamedSensorsAreReadWithUnits) {
  const model::Study s = parse(sensor_case());
  ASSERT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.sensors[0].name, "near_bit");
  EXPECT_DOUBLE_EQ(s.sensors[0].distance_from_bit, 2.0);
  EXPECT_EQ(s.sensors[1].name, "top");
  EXPECT_NEAR(s.sensors[1].distance_from_bit, 100.0 * units::kFoot, 1e-12);  // bare = ft
}

TEST(CaseSensors, AllSensorsAddTheComponentSensorsAndDefaultToTheBit) {
  const model::Study s = parse(sensor_case());
  const std::vector<model::Sensor> all = model::all_sensors(s);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[2].name, "bha1_sensor0");
  EXPECT_NEAR(all[2].distance_from_bit, 31.0 * units::kFoot, 1e-12);  // 1 ft bit + 30 ft
  json d = sensor_case();
  d.erase("sensors");
  d["bha"][1].erase("sensors");
  const std::vector<model::Sensor> none = model::all_sensors(parse(d));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].name, "bit");
  EXPECT_EQ(none[0].distance_from_bit, 0.0);
}

TEST(CaseSensors, SaveAndLoadAgainIsLossless) {
  const model::Study s = parse(sensor_case());
  const json saved = json::parse(study_to_json(s).dump());
  EXPECT_TRUE(parse(saved) == s) << saved.dump(2);
}

TEST(CaseSensors, BadSensorsNameTheirField) {
  json d = sensor_case();
  d["sensors"][0]["where"] = 3;
  expect_error(d, "sensors[0].where", "distance_from_bit");
  d = sensor_case();
  d["sensors"][1].erase("name");
  expect_error(d, "sensors[1].name", "missing required field");
  d = sensor_case();
  d["sensors"][1].erase("distance_from_bit");
  expect_error(d, "sensors[1].distance_from_bit", "missing required field");
  d = sensor_case();
  d["sensors"][1]["distance_from_bit"] = "-1 m";
  expect_error(d, "sensors[1].distance_from_bit", "");
  d = sensor_case();
  d["sensors"][1]["distance_from_bit"] = "101 ft";  // the string is 100 ft long
  expect_error(d, "sensors[1].distance_from_bit", "beyond the top of the string");
  d = sensor_case();
  d["sensors"][1]["name"] = "near_bit";
  expect_error(d, "sensors[1].name", "already used by sensors[0]");
  d = sensor_case();
  d["sensors"][1]["name"] = "a/b";
  expect_error(d, "sensors[1].name", "letters, digits");
  d = sensor_case();
  d["sensors"] = 3;
  expect_error(d, "sensors", "array");
}

}  // namespace
}  // namespace bhadyn::io
