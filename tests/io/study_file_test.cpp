// Study files (docs/file-format.md, "Study files"): the full factorial count and order, the short
// form of operating factors, units at the edges, and every bad field named with the study file.

#include <gtest/gtest.h>

#include <string>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/study_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::io {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(BHADYN_SOURCE_DIR) / "examples";

const ToolLibrary& library() {
  static const ToolLibrary lib =
      ToolLibrary::load_directory(std::filesystem::path(BHADYN_SOURCE_DIR) / "tool_library");
  return lib;
}

model::DesignStudy parse(const std::string& text) {
  return parse_design_study(nlohmann::json::parse(text), library(), kExamples, "s.json");
}

// The InputError of a document: its field and message (fails the test when none is thrown).
InputError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << text;
  return InputError("", "");
}

const char* kHead = R"("bhadyn_study": 1, "base_case": "motor-6.75in-near-vertical.json", )";

TEST(StudyFile, FullFactorialHasEveryCombinationLastFactorFastest) {
  const model::DesignStudy d = parse(std::string("{") + kHead + R"(
    "factors": [
      {"name": "stab", "levels": [
        {"name": "none"},
        {"name": "stab at 19 ft", "changes": [
          {"change": "add_stabilizer", "distance_from_bit": "19 ft", "od": "8.375 in",
           "length": "1.25 ft"}]}]},
      {"name": "rpm", "change": "rpm", "values": ["40 rpm", 60, "80 rpm"]},
      {"name": "mud", "change": "mud_weight", "values": ["10 ppg", "12 ppg"]}]})");
  ASSERT_EQ(d.variants.size(), 1u + 2u * 3u * 2u);  // the base, then 2 x 3 x 2
  EXPECT_EQ(d.variants[0].name, "base");
  EXPECT_TRUE(d.variants[0].changes.empty());
  EXPECT_EQ(d.variants[1].name, "none, rpm 40 rpm, mud 10 ppg");
  EXPECT_EQ(d.variants[2].name, "none, rpm 40 rpm, mud 12 ppg");
  EXPECT_EQ(d.variants[3].name, "none, rpm 60, mud 10 ppg");
  EXPECT_EQ(d.variants[12].name, "stab at 19 ft, rpm 80 rpm, mud 12 ppg");
  // Units at the edges: a bare number in the study's unit system (oilfield: rpm), strings with
  // their unit, everything SI inside.
  const model::DesignVariant& v = d.variants[12];
  ASSERT_EQ(v.changes.size(), 3u);
  EXPECT_EQ(v.changes[0].kind, model::DesignChangeKind::kAddStabilizer);
  EXPECT_DOUBLE_EQ(v.changes[0].distance_from_bit, 19.0 * units::kFoot);
  EXPECT_DOUBLE_EQ(v.changes[0].od, 8.375 * units::kInch);
  EXPECT_DOUBLE_EQ(v.changes[1].value, 80.0 * units::kRpm);
  EXPECT_DOUBLE_EQ(v.changes[2].value, 12.0 * units::kPoundPerGallon);
  EXPECT_DOUBLE_EQ(d.variants[3].changes[0].value, 60.0 * units::kRpm);  // "none" adds no change
}

TEST(StudyFile, ListedVariantsAndTheirChangesApply) {
  const model::DesignStudy d = parse(std::string("{") + kHead + R"(
    "sections": [{"name": "motor", "components": [1]}],
    "variants": [
      {"name": "no sleeve", "changes": [{"change": "remove_stabilizer", "stabilizer": 0}]},
      {"name": "sleeve 8 1/4", "changes": [
        {"change": "stabilizer_gauge", "stabilizer": 0, "od": "8.25 in"}]},
      {"name": "string stab up", "changes": [
        {"change": "move_stabilizer", "stabilizer": 1, "distance_from_bit": "50 ft"}]},
      {"name": "short collars", "changes": [
        {"change": "component_length", "component": 6, "length": "93 ft"},
        {"change": "wob", "value": "30 klbf"}, {"change": "flow_rate", "value": "450 gpm"}]},
      {"name": "6 1/2 in NMDC", "changes": [
        {"change": "swap_component", "component": 5,
         "with": {"ref": "dc-6.5in-2.8125in", "length": "31 ft"}}]}]})");
  ASSERT_EQ(d.variants.size(), 6u);
  ASSERT_EQ(d.sections.size(), 1u);
  const model::Study& base = d.base;
  const model::Study no_sleeve = model::apply_variant(base, d.variants[1]);
  EXPECT_TRUE(no_sleeve.bha.components[1].blades.empty());
  const model::Study gauge = model::apply_variant(base, d.variants[2]);
  EXPECT_DOUBLE_EQ(gauge.bha.components[1].blades[0].od, 8.25 * units::kInch);
  // Stabilizer 1 (the string stabilizer, bha[3]) moved to 50 ft: bha[4], the MWD (36.5 to
  // 67.5 ft), carries it 13.5 ft above its lower end.
  const model::Study moved = model::apply_variant(base, d.variants[3]);
  EXPECT_TRUE(moved.bha.components[3].blades.empty());
  ASSERT_EQ(moved.bha.components[4].blades.size(), 1u);
  EXPECT_NEAR(moved.bha.components[4].blades[0].position, 13.5 * units::kFoot, 1e-12);
  const model::Study shorter = model::apply_variant(base, d.variants[4]);
  EXPECT_DOUBLE_EQ(shorter.bha.components[6].length, 93.0 * units::kFoot);
  EXPECT_DOUBLE_EQ(shorter.operating.wob, 30.0 * units::kKilopoundForce);
  EXPECT_DOUBLE_EQ(shorter.operating.flow_rate, 450.0 * units::kGallonPerMinute);
  const model::Study swapped = model::apply_variant(base, d.variants[5]);
  EXPECT_EQ(swapped.bha.components[5].library_id, "dc-6.5in-2.8125in");
  EXPECT_DOUBLE_EQ(swapped.bha.components[5].od, 6.5 * units::kInch);
  const model::SectionExtent motor = model::section_extent(base, d.sections[0]);
  EXPECT_NEAR(motor.from, 1.0 * units::kFoot, 1e-12);
  EXPECT_NEAR(motor.to, 27.5 * units::kFoot, 1e-12);
}

TEST(StudyFile, BadFieldsAreNamedWithTheFile) {
  struct Case {
    std::string body, field, message;
  };
  const std::vector<Case> cases = {
      {R"("variants": [{"name": "a", "changes": [{"change": "add_stab"}]}])",
       "variants[0].changes[0].change", "valid values: add_stabilizer"},
      {R"("variants": [{"name": "a", "changes": [{"change": "rpm", "value": "60 ft"}]}])",
       "variants[0].changes[0].value", "rpm"},
      {R"("variants": [{"name": "a", "changes": [{"change": "add_stabilizer", "od": 8}]}])",
       "variants[0].changes[0].distance_from_bit", "missing"},
      {R"("variants": [{"name": "a", "changes": [{"change": "remove_stabilizer"}]}])",
       "variants[0].changes[0].stabilizer", "missing"},
      {R"("variants": [{"name": "a", "changes": [{"change": "swap_component", "component": 5,
          "with": {"ref": "no-such-tool"}}]}])",
       "variants[0].changes[0].with.ref", "unknown tool-library id"},
      {R"("variants": [{"name": "a"}, {"name": "a"}])", "variants[1].name", "used twice"},
      {R"("variants": [{"name": "a", "colour": 1}])", "variants[0].colour", ""},
      {R"("factors": [{"name": "f", "levels": []}])", "factors[0]", "at least one level"},
      {R"("factors": [{"name": "f", "change": "add_stabilizer", "values": [1]}])",
       "factors[0].change", "take rpm"},
      {R"("variants": [], "factors": [])", "variants", "not both"},
      {R"("sections": [{"name": "m", "components": [42]}], "variants": [])",
       "sections[0].components[0]", "bha index"},
  };
  for (const Case& c : cases) {
    const InputError e = error_of(std::string("{") + kHead + c.body + "}");
    EXPECT_EQ(e.field(), c.field) << c.body << "\n" << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.body << "\n" << e.what();
    EXPECT_EQ(e.file(), "s.json") << c.body;
  }
  const InputError no_case = error_of(R"({"bhadyn_study": 1, "base_case": "nothing.json",
                                          "variants": []})");
  EXPECT_EQ(no_case.field(), "base_case");
  const InputError version = error_of(R"({"bhadyn_study": 2})");
  EXPECT_EQ(version.field(), "bhadyn_study");
}

TEST(StudyFile, AVariantThatCannotApplyNamesItsChange) {
  const model::DesignStudy d = parse(std::string("{") + kHead + R"(
    "variants": [
      {"name": "stab 9", "changes": [{"change": "stabilizer_gauge", "stabilizer": 9, "od": 8}]},
      {"name": "too big", "changes": [{"change": "stabilizer_gauge", "stabilizer": 0,
                                       "od": "9 in"}]},
      {"name": "past the BHA", "changes": [{"change": "add_stabilizer",
          "distance_from_bit": "5000 ft", "od": 8}]}]})");
  const auto field_of = [&](int i) {
    try {
      model::apply_variant(d.base, d.variants[i]);
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("variant '" + d.variants[i].name + "'"), std::string::npos);
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of(1), "variants[0].changes[0].stabilizer");
  EXPECT_EQ(field_of(2), "bha[1].blades[0].od");  // model::validate: larger than the hole
  EXPECT_EQ(field_of(3), "variants[2].changes[0].distance_from_bit");
}

}  // namespace
}  // namespace bhadyn::io
