// Case fields added for issue 13 item 8 (docs/file-format.md): internal mud on/off per component,
// point contacts (blades without a length), a bit gauge apart from the bit body OD, Mpsi for
// moduli. Each: parsed, bad input named, saved and read back unchanged.
#include <gtest/gtest.h>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::io {
namespace {

using nlohmann::json;

json small_case() {
  return json::parse(R"({
    "bhadyn": 1, "name": "fields", "units": "oilfield",
    "bha": [
      {"type": "bit", "name": "PDC", "length": "1 ft", "od": 6.5, "id": 2.0,
       "bit": {"kind": "pdc", "blades": 6, "gauge": 8.5}},
      {"type": "stabilizer", "name": "NB stab at gauge", "length": 5, "od": 6.75, "id": 2.5,
       "blades": [{"od": 8.5, "position": 2.5}]},
      {"type": "drill_collar", "name": "DC", "length": 90, "od": 6.5, "id": 2.8125,
       "internal_mud": false, "material": {"youngs_modulus": "30 Mpsi", "density": 7850}}
    ],
    "drill_string": {"extend_to_surface": false, "sections": []},
    "survey": [{"md": 0, "inc": 0, "azi": 0}, {"md": 10000, "inc": 30, "azi": 0}],
    "hole": [{"name": "open hole", "from": 0, "to": 10000, "diameter": 8.5}]
  })");
}

model::Study parse(const json& doc) {
  static const ToolLibrary lib;
  return parse_study(doc, lib, ".", "case.json");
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

TEST(CaseFields, NewFieldsParse) {
  const model::Study s = parse(small_case());
  const model::Component& bit = s.bha.components[0];
  ASSERT_TRUE(bit.bit.has_value());
  EXPECT_DOUBLE_EQ(bit.bit->gauge, 8.5 * units::kInch);
  EXPECT_DOUBLE_EQ(bit.od, 6.5 * units::kInch);
  EXPECT_DOUBLE_EQ(model::contact_radius(bit), 0.5 * 8.5 * units::kInch);
  const model::Blade& pin = s.bha.components[1].blades[0];
  EXPECT_EQ(pin.length, 0.0);  // a point contact
  EXPECT_TRUE(s.bha.components[0].internal_mud);
  EXPECT_FALSE(s.bha.components[2].internal_mud);
  // 30 Mpsi = 30e6 lbf/in2 = 206.84 GPa.
  EXPECT_NEAR(s.bha.components[2].material.youngs_modulus,
              30e6 * 4.4482216152605 / (0.0254 * 0.0254), 1.0);
}

TEST(CaseFields, BadInputNamesTheField) {
  json d = small_case();
  d["bha"][0]["bit"]["gauge"] = 6.0;  // smaller than the 6.5 in body
  expect_error(d, "bha[0].bit.gauge", "smaller than the bit body OD");
  d = small_case();
  d["bha"][0]["bit"]["gauge"] = 9.0;  // larger than the 8.5 in hole
  expect_error(d, "bha[0].bit.gauge", "larger than the hole");
  d = small_case();
  d["bha"][0]["bit"]["gauge"] = -1.0;
  expect_error(d, "bha[0].bit.gauge", "");
  d = small_case();
  d["bha"][2]["internal_mud"] = "no";
  expect_error(d, "bha[2].internal_mud", "");
  d = small_case();
  d["bha"][1]["blades"][0]["length"] = -0.1;
  expect_error(d, "bha[1].blades[0].length", "");
  d = small_case();
  d["bha"][2]["material"]["youngs_modulus"] = "30 Mpsi/in";
  expect_error(d, "bha[2].material.youngs_modulus", "");
}

TEST(CaseFields, RoundTrip) {
  const model::Study s = parse(small_case());
  for (const units::UnitSystem sys : {units::UnitSystem::kOilfield, units::UnitSystem::kSi}) {
    model::Study t = s;
    t.units = sys;
    const json saved = json::parse(study_to_json(t).dump());
    const model::Study back = parse(saved);
    EXPECT_TRUE(back == t) << saved.dump(2);
    EXPECT_FALSE(back.bha.components[2].internal_mud);
    EXPECT_DOUBLE_EQ(back.bha.components[0].bit->gauge, t.bha.components[0].bit->gauge);
    EXPECT_EQ(back.bha.components[1].blades[0].length, 0.0);
  }
}

}  // namespace
}  // namespace bhadyn::io
