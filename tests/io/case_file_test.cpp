// Case files: every error path names its field, load -> save -> load is lossless, saving is
// atomic, tool-library references resolve and are overridden by the case.
#include "bhadyn/io/case_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/error.hpp"

namespace bhadyn::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A small valid case, oilfield units: 8.5 in hole, motor with an 8 3/8 in stabilizer.
json base_case() {
  return json::parse(R"({
    "bhadyn": 1, "name": "test", "units": "oilfield",
    "bha": [
      {"type": "bit", "name": "PDC", "length": "1 ft", "od": 8.5, "id": 2.0},
      {"type": "mud_motor", "name": "motor", "length": 25, "od": 6.75, "id": 2.5,
       "blades": [{"od": 8.375, "length": 1.0, "position": 2.5}]},
      {"type": "drill_collar", "name": "DC", "length": 90, "od": 6.5, "id": 2.8125}
    ],
    "drill_string": {"sections": [{"type": "drill_pipe", "length": 9000, "od": 5, "id": 4.276,
                      "tool_joint": {"od": 6.625, "id": 3.25, "length": 1.5}}]},
    "survey": [{"md": 0, "inc": 0, "azi": 0}, {"md": 5000, "inc": 10, "azi": 45},
               {"md": 10000, "inc": 20, "azi": 50}],
    "hole": [{"name": "casing", "from": 0, "to": 5000, "diameter": 8.835, "cased": true},
             {"name": "open hole", "from": 5000, "to": 10000, "diameter": 8.5}]
  })");
}

const ToolLibrary& empty_library() {
  static const ToolLibrary lib;
  return lib;
}

model::Study parse(const json& doc, const ToolLibrary& lib = empty_library()) {
  return parse_study(doc, lib, ".", "case.json");
}

// Parses `doc`, expects an InputError on `field` whose message contains `needle`.
void expect_error(const json& doc, const std::string& field, const std::string& needle = "",
                  const ToolLibrary& lib = empty_library()) {
  try {
    parse(doc, lib);
    FAIL() << "accepted; expected an error on " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.file(), "case.json") << e.what();
    EXPECT_NE(e.message().find(needle), std::string::npos) << e.what();
  }
}

TEST(CaseFile, BaseCaseLoadsInSi) {
  const model::Study s = parse(base_case());
  ASSERT_EQ(s.bha.components.size(), 3u);
  EXPECT_DOUBLE_EQ(s.bha.components[0].length, 0.3048);
  EXPECT_DOUBLE_EQ(s.bha.components[1].od, 6.75 * 0.0254);
  EXPECT_DOUBLE_EQ(s.bha.components[1].blades[0].od, 8.375 * 0.0254);
  EXPECT_DOUBLE_EQ(s.bha.components[1].blades[0].position, 2.5 * 0.3048);
  EXPECT_EQ(s.bha.components[1].type, model::ComponentType::kMudMotor);
  EXPECT_DOUBLE_EQ(s.wellbore.survey[2].md, 3048.0);
  EXPECT_DOUBLE_EQ(s.wellbore.hole_sections[1].diameter, 8.5 * 0.0254);
  EXPECT_DOUBLE_EQ(s.wellbore.hole_sections[1].friction_factor, 0.25);  // default
  ASSERT_TRUE(s.drill_string.sections[0].tool_joint.has_value());
  EXPECT_DOUBLE_EQ(s.drill_string.sections[0].tool_joint->joint_length, 9.144);  // default
}

TEST(CaseFile, UnknownKeysAreErrorsListingTheValidKeys) {
  json d = base_case();
  d["bha"][1]["odd"] = 7;
  expect_error(d, "bha[1].odd", "did you mean \"od\"");
  expect_error(d, "bha[1].odd", "valid keys: type, name, ref, length, od");
  d = base_case();
  d["colour"] = "red";
  expect_error(d, "colour", "unknown key");
  d = base_case();
  d["bha"][1]["blades"][0]["offset"] = 0;
  expect_error(d, "bha[1].blades[0].offset", "unknown key");
  d = base_case();
  d["analysis"] = {{"modal", {{"modes", 3}}}};
  expect_error(d, "analysis.modal.modes", "did you mean \"mode_count\"");
}

TEST(CaseFile, MissingRequiredFields) {
  json d = base_case();
  d["bha"][2].erase("od");
  expect_error(d, "bha[2].od", "missing required field");
  d = base_case();
  d["bha"][0].erase("type");
  expect_error(d, "bha[0].type", "missing required field");
  d = base_case();
  d["bha"][0].erase("length");
  expect_error(d, "bha[0].length", "missing required field");
  d = base_case();
  d.erase("survey");
  expect_error(d, "survey", "missing required field");
  d = base_case();
  d.erase("hole");
  expect_error(d, "hole", "missing required field");
  d = base_case();
  d["hole"][0].erase("diameter");
  expect_error(d, "hole[0].diameter", "missing required field");
  d = base_case();
  d["bha"] = json::array();
  expect_error(d, "bha", "no components");
}

TEST(CaseFile, WrongTypes) {
  json d = base_case();
  d["bha"][0]["length"] = true;
  expect_error(d, "bha[0].length", "JSON boolean");
  d = base_case();
  d["hole"] = json::object();
  expect_error(d, "hole", "expected an array");
  d = base_case();
  d["bha"][0]["name"] = 3;
  expect_error(d, "bha[0].name", "expected a string");
  d = base_case();
  d["drill_string"]["extend_to_surface"] = "yes";
  expect_error(d, "drill_string.extend_to_surface", "true or false");
  d = base_case();
  d["analysis"] = {{"modal", {{"mode_count", 2.5}}}};
  expect_error(d, "analysis.modal.mode_count", "whole number");
  d = base_case();
  d["bha"][0]["type"] = "drill_colar";
  expect_error(d, "bha[0].type", "valid types: bit, drill_collar");
  d = base_case();
  d["units"] = "imperial";
  expect_error(d, "units", "\"oilfield\" or \"si\"");
  d = base_case();
  d["analysis"] = {{"modal", {{"top_boundary", "hinged"}}}};
  expect_error(d, "analysis.modal.top_boundary", "valid values: pinned, clamped, free, continued");
}

TEST(CaseFile, StaticsFrictionModeAndSupports) {
  json d = base_case();
  d["analysis"] = {{"statics", {{"friction", true}}}};
  EXPECT_EQ(parse(d).analysis.statics.friction, model::StaticsFriction::kAuto);  // version 1 files
  d["analysis"]["statics"]["friction"] = false;
  EXPECT_EQ(parse(d).analysis.statics.friction, model::StaticsFriction::kNone);
  d["analysis"]["statics"] = {
      {"friction", "rotating"}, {"friction_factor", 0.35}, {"bit", "contact"}, {"top", "free"}};
  const model::StaticsSettings s = parse(d).analysis.statics;
  EXPECT_EQ(s.friction, model::StaticsFriction::kRotating);
  EXPECT_DOUBLE_EQ(s.friction_factor, 0.35);
  EXPECT_EQ(s.bit, model::StaticsBitSupport::kContact);
  EXPECT_EQ(s.top, model::StaticsTopSupport::kFree);
  EXPECT_LT(parse(base_case()).analysis.statics.friction_factor, 0.0);  // from the hole sections
  d["analysis"]["statics"] = {{"friction", "sliding"}};
  expect_error(d, "analysis.statics.friction",
               "valid values: none, auto, hoisting, lowering, rotating");
  d["analysis"]["statics"] = {{"friction_factor", 2.5}};
  expect_error(d, "analysis.statics.friction_factor", "0..2");
  d["analysis"]["statics"] = {{"bit", "clamped"}};
  expect_error(d, "analysis.statics.bit", "valid values: pinned, contact");
  d["analysis"]["statics"] = {{"top", "hanging"}};
  expect_error(d, "analysis.statics.top", "valid values: pinned, clamped, free");
}

TEST(CaseFile, UnknownUnitAndNonFiniteValues) {
  json d = base_case();
  d["bha"][1]["od"] = "6.75 furlong";
  expect_error(d, "bha[1].od", "unknown unit \"furlong\"");
  d = base_case();
  d["bha"][1]["od"] = "6.75 psi";
  expect_error(d, "bha[1].od", "is a unit of pressure");
  d = base_case();
  d["bha"][1]["od"] = "nan in";
  expect_error(d, "bha[1].od", "finite");
  d = base_case();
  d["survey"][1]["md"] = "inf ft";
  expect_error(d, "survey[1].md", "finite");
  // A JSON number too large for a double is a syntax error with line and column.
  try {
    parse_study_text("{\n  \"bhadyn\": 1e999\n}", empty_library(), ".", "big.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "big.json");
    EXPECT_NE(e.message().find("invalid JSON"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, ImpossibleValues) {
  json d = base_case();
  d["bha"][1]["id"] = 6.75;
  expect_error(d, "bha[1].id", "smaller than the OD");
  d = base_case();
  d["bha"][2]["id"] = 7.0;
  expect_error(d, "bha[2].id", "smaller than the OD");
  d = base_case();
  d["bha"][1]["blades"][0]["od"] = 8.75;  // hole is 8.5 in below 5000 ft
  expect_error(d, "bha[1].blades[0].od", "larger than the hole");
  d = base_case();
  d["bha"][2]["length"] = -30;
  expect_error(d, "bha[2].length", "must be positive");
  d = base_case();
  d["survey"][2]["md"] = 5000;
  expect_error(d, "survey[2].md", "does not increase");
  d = base_case();
  d["survey"][1]["inc"] = "190 deg";
  expect_error(d, "survey[1].inc", "outside 0..180");
  d = base_case();
  d["survey"][1]["inc"] = -1;
  expect_error(d, "survey[1].inc", "outside 0..180");
  d = base_case();
  d["bha"][2]["od"] = 9.0;
  expect_error(d, "bha[2].od", "larger than the hole");
  d = base_case();
  d["drill_string"]["sections"][0]["tool_joint"]["od"] = 4.5;
  expect_error(d, "drill_string.sections[0].tool_joint.od", "smaller than the body OD");
  d = base_case();
  d["analysis"] = {{"modal", {{"mode_count", 0}}}};
  expect_error(d, "analysis.modal.mode_count", "between 1 and");
  d = base_case();
  d["hole"][1]["to"] = 4000;
  expect_error(d, "hole[1].to", "below its top");
  d = base_case();
  d["bhadyn"] = 2;
  expect_error(d, "bhadyn", "unsupported case-file version 2");
  d = base_case();
  d["bha"][1]["material"] = {{"shear_modulus", "80 GPa"}, {"poisson", 0.3}};
  expect_error(d, "bha[1].material.poisson", "not both");
}

TEST(CaseFile, PoissonGivesTheShearModulus) {
  json d = base_case();
  d["bha"][1]["material"] = {{"youngs_modulus", "210 GPa"}, {"poisson", 0.3}};
  const model::Study s = parse(d);
  EXPECT_DOUBLE_EQ(s.bha.components[1].material.shear_modulus, 210e9 / 2.6);
}

// Every field set to a value other than its default, in both unit systems.
model::Study full_study(units::UnitSystem system) {
  json d = base_case();
  d["units"] = system == units::UnitSystem::kSi ? "si" : "oilfield";
  if (system == units::UnitSystem::kSi) {
    // Bare numbers are now mm / m: give the geometry with units.
    d["bha"][0]["od"] = "8.5 in";
    d["bha"][0]["id"] = "2 in";
    d["bha"][1]["od"] = "6.75 in";
    d["bha"][1]["id"] = "2.5 in";
    d["bha"][1]["length"] = "25 ft";
    d["bha"][1]["blades"][0] = {{"od", "8.375 in"}, {"length", "1 ft"}, {"position", "2.5 ft"}};
    d["bha"][2] = {
        {"type", "drill_collar"}, {"length", "90 ft"}, {"od", "6.5 in"}, {"id", "2.8125 in"}};
    d["drill_string"]["sections"][0] = {
        {"type", "drill_pipe"}, {"length", "9000 ft"}, {"od", "5 in"}, {"id", "4.276 in"}};
    d["survey"] = json::parse(R"([{"md": "0 ft", "inc": 0, "azi": 0},
      {"md": "5000 ft", "inc": 10, "azi": 45}, {"md": "10000 ft", "inc": 20, "azi": 50}])");
    d["hole"] = json::parse(R"([{"from": "0 ft", "to": "5000 ft", "diameter": "8.835 in"},
      {"from": "5000 ft", "to": "10000 ft", "diameter": "8.5 in"}])");
  }
  d["description"] = "every field";
  d["bha"][1]["weight"] = "100 lb/ft";
  d["bha"][1]["area"] = "25.1 in2";
  d["bha"][1]["second_moment"] = "95.3 in4";
  d["bha"][1]["material"] = {
      {"youngs_modulus", "200 GPa"}, {"shear_modulus", "77 GPa"}, {"density", "7800 kg/m3"}};
  d["bha"][1]["blades"][0]["eccentricity"] = "0.1 in";
  d["bha"][1]["blades"][0]["eccentric_angle"] = "30 deg";
  d["bha"][1]["bend"] = {{"angle", "1.5 deg"}, {"position", "6 ft"}, {"toolface", "10 deg"}};
  d["bha"][1]["motor"] = {{"rotor_lobes", 5},
                          {"rev_per_volume", "0.29 rev/gal"},
                          {"rotor_mass", "150 kg"},
                          {"rotor_eccentricity", "0.3 in"},
                          {"rotor_position", "12 ft"}};
  d["bha"][1]["sensors"] = {"3 ft", "20 ft"};
  d["bha"][1]["imbalance"] = {
      {{"mass_eccentricity", "0.5 kg.m"}, {"angle", "90 deg"}, {"position", "2 ft"}}};
  d["bha"][1]["source"] = "catalogue";
  d["bha"][0]["bit"] = {{"kind", "roller_cone"}, {"blades", 5}, {"cones", 3}};
  d["drill_string"]["extend_to_surface"] = false;
  d["drill_string"]["sections"][0]["tool_joint"] = {
      {"od", "6.625 in"}, {"id", "3.25 in"}, {"length", "1.5 ft"}, {"joint_length", "31 ft"}};
  d["hole"][0]["name"] = "casing";
  d["hole"][0]["cased"] = true;
  d["hole"][0]["friction"] = 0.2;
  d["fluid"] = {{"name", "OBM"},
                {"density", "1.3 g/cm3"},
                {"plastic_viscosity", "25 cP"},
                {"yield_point", "7 Pa"}};
  d["operating"] = {{"wob", "25 klbf"},
                    {"rpm", "80 rpm"},
                    {"torque", "5000 ft.lbf"},
                    {"flow_rate", "500 gpm"},
                    {"bit_depth", "9990 ft"}};
  d["ranges"] = json::parse(R"({"wob": {"from": "0 klbf", "to": "50 klbf", "steps": 25},
      "rpm": {"from": "30 rpm", "to": "200 rpm", "steps": 170},
      "flow_rate": {"from": "300 gpm", "to": "600 gpm", "steps": 6}})");
  d["analysis"] = json::parse(R"({
    "mesh": {"max_element_length_bha": "0.25 m", "max_element_length_pipe": "2 m"},
    "modal": {"mode_count": 12, "model_length": "100 m", "top_boundary": "clamped",
              "gravity_foundation": true, "added_mass": "unconfined", "bit_axial": "spring",
              "bit_axial_stiffness": "1e8 N/m", "bit_torsional_stiffness": "1000 N.m/rad",
              "avoid_band": 0.1},
    "lateral_map": {"mode_count": 4, "wob": {"from": "0 kN", "to": "200 kN", "steps": 30}},
    "natfreq": {"mode_count": 8, "surface": "hook", "hook_stiffness": "5e7 N/m",
                "hook_mass": "30000 kg", "top_drive_stiffness": "1e6 N.m/rad",
                "top_drive_inertia": "500 kg.m2", "bit": "spring",
                "bit_axial_stiffness": "2e8 N/m", "bit_torsional_stiffness": "3e4 N.m/rad",
                "lumped_masses": [{"distance_from_bit": "10 m", "mass": "2000 kg",
                                   "inertia": "50 kg.m2"}],
                "include_tool_joints": true},
    "snaking": {"mass": "pipe", "wob": {"from": "0 kN", "to": "100 kN", "steps": 10},
                "use_tool_joint_clearance": false},
    "statics": {"model_length": "150 m", "contact_stiffness": "1e7 N/m",
                "contact_smoothing": "0.2 mm", "friction": "lowering",
                "friction_factor": 0.28, "bit": "contact", "top": "clamped", "load_steps": 8,
                "max_iterations": 80, "force_tolerance": 1e-7,
                "displacement_tolerance": "1e-6 m"},
    "forced": {"rpm": {"from": "30 rpm", "to": "250 rpm", "steps": 100}, "loss_factor": 0.03,
               "mud_damping": 50, "contact_damping": 10, "bit_excitation_multiple": 3,
               "bit_force_amplitude": "5 kN", "endurance_limit": "200 MPa",
               "moment_threshold": "10000 N.m"},
    "time_domain": {"scheme": "hht", "hht_alpha": -0.1, "time_step": "0.0005 s",
                    "duration": "20 s", "output_interval": "0.01 s",
                    "contact_stiffness": "2e7 N/m", "friction_factor": 0.3}})");
  d["bha"] = {{"name", "motor BHA"}, {"components", d["bha"]}};
  return parse(d);
}

fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("bhadyn_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(CaseFile, LoadSaveLoadIsLossless) {
  const fs::path dir = temp_dir("roundtrip");
  for (const units::UnitSystem sys : {units::UnitSystem::kOilfield, units::UnitSystem::kSi}) {
    const model::Study original = full_study(sys);
    // Spot checks that the fields really are non-default (the round trip must carry them).
    EXPECT_EQ(original.bha.name, "motor BHA");
    EXPECT_EQ(original.analysis.time_domain.scheme, model::IntegratorScheme::kHht);
    EXPECT_EQ(original.bha.components[1].imbalances.size(), 1u);
    const fs::path file = dir / "case.json";
    save_study(original, file);
    const model::Study loaded = load_study(file, empty_library());
    EXPECT_TRUE(loaded == original) << read_file(file);
    // Saving again gives the same text (a stable format, friendly to version control).
    const std::string first = read_file(file);
    save_study(loaded, file);
    EXPECT_EQ(read_file(file), first);
    if (sys == units::UnitSystem::kOilfield) {
      EXPECT_NE(first.find("\"od\": \"6.75 in\""), std::string::npos) << first;
    } else {
      EXPECT_NE(first.find("\"od\": \"171.45 mm\""), std::string::npos) << first;
    }
  }
  fs::remove_all(dir);
}

TEST(CaseFile, RoundTripOfAnEditedStudyWithAwkwardNumbers) {
  model::Study s = full_study(units::UnitSystem::kOilfield);
  s.bha.components[2].length = 0.1 + 0.2;  // no short decimal in ft
  s.bha.components[2].od = 1.0 / 7.0 * 0.9;
  s.wellbore.survey[1].azimuth = 1.0;  // 57.29... deg
  s.operating.rotary_speed = 3.0;
  const fs::path dir = temp_dir("awkward");
  save_study(s, dir / "c.json");
  EXPECT_TRUE(load_study(dir / "c.json", empty_library()) == s);
  fs::remove_all(dir);
}

ToolLibrary test_library() {
  ToolLibrary lib;
  lib.add_document(R"({"bhadyn_library": 1, "units": "oilfield", "components": [
      {"id": "dc-6.5in", "type": "drill_collar", "name": "6 1/2 in DC", "length": 31,
       "od": 6.5, "bore": 2.8125, "weight": 91.0, "source": "API RP 7G"},
      {"id": "motor-6.75", "type": "mud_motor", "name": "6 3/4 in motor", "length": 25,
       "od": 6.75, "bore": 2.5, "bend": {"angle": "1.5 deg", "position": 6},
       "blades": [{"od": 8.25, "length": 1, "position": 2.5}]}]})",
                   "lib.json");
  return lib;
}

TEST(CaseFile, LibraryReferenceAndOverride) {
  const ToolLibrary lib = test_library();
  json d = base_case();
  d["bha"][2] = {{"ref", "dc-6.5in"}, {"length", 90}};
  d["bha"][1] = {{"ref", "motor-6.75"}, {"name", "my motor"}, {"bend", nullptr}};
  const model::Study s = parse(d, lib);
  const model::Component& dc = s.bha.components[2];
  EXPECT_EQ(dc.library_id, "dc-6.5in");
  EXPECT_EQ(dc.type, model::ComponentType::kDrillCollar);
  EXPECT_EQ(dc.name, "6 1/2 in DC");         // from the library
  EXPECT_DOUBLE_EQ(dc.length, 90 * 0.3048);  // overridden
  EXPECT_DOUBLE_EQ(dc.od, 6.5 * 0.0254);     // from the library
  EXPECT_DOUBLE_EQ(dc.id, 2.8125 * 0.0254);
  EXPECT_DOUBLE_EQ(*dc.mass_per_length, 91.0 * 0.45359237 / 0.3048);
  EXPECT_EQ(dc.source, "API RP 7G");
  const model::Component& motor = s.bha.components[1];
  EXPECT_EQ(motor.name, "my motor");
  EXPECT_FALSE(motor.bend.has_value());  // null removes the library's bend
  ASSERT_EQ(motor.blades.size(), 1u);

  // Round trip keeps the reference and the overrides, including the removed bend.
  const fs::path dir = temp_dir("libref");
  save_study(s, dir / "c.json");
  EXPECT_TRUE(load_study(dir / "c.json", lib) == s);
  fs::remove_all(dir);

  d["bha"][2]["ref"] = "dc-9in";
  expect_error(d, "bha[2].ref", "unknown tool-library id \"dc-9in\"", lib);
}

TEST(CaseFile, SurveyFromCsvFileNextToTheCase) {
  const fs::path dir = temp_dir("csv");
  write_file_atomic(dir / "well.csv",
                    "MD (ft),Inc (deg),Azi (deg)\n0,0,0\n5000,10,45\n10000,20,50\n");
  json d = base_case();
  d["survey"] = {{"file", "well.csv"}};
  write_file_atomic(dir / "case.json", d.dump());
  const model::Study s = load_study(dir / "case.json", empty_library());
  EXPECT_TRUE(s.wellbore.survey == parse(base_case()).wellbore.survey);
  d["survey"] = {{"file", "missing.csv"}};
  try {
    parse_study(d, empty_library(), dir, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "survey.file");
  }
  fs::remove_all(dir);
}

std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CaseFile, FailedSaveLeavesTheExistingFileIntact) {
  const fs::path dir = temp_dir("atomic");
  const model::Study s = parse(base_case());
  const fs::path file = dir / "case.json";
  save_study(s, file);
  const std::string before = read_file(file);
  model::Study edited = s;
  edited.name = "edited";

  // 1. The target is a non-empty folder: the temporary file is written but cannot replace it.
  fs::create_directories(dir / "folder.json" / "inside");
  EXPECT_THROW(save_study(edited, dir / "folder.json"), InputError);
  EXPECT_TRUE(fs::is_directory(dir / "folder.json" / "inside"));
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"case.json", "folder.json"}));

  // 2. A path whose temporary file cannot be created (its "folder" is the existing case file).
  EXPECT_THROW(save_study(edited, file / "nested.json"), InputError);
  EXPECT_EQ(read_file(file), before);
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"case.json", "folder.json"}));

  // 3. A read-only folder: the temporary file cannot be created (skipped as root, who may write).
  if (::geteuid() != 0) {
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    try {
      save_study(edited, file);
      ADD_FAILURE() << "saved into a read-only folder";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string());
    }
    fs::permissions(dir, fs::perms::owner_all);
    EXPECT_EQ(read_file(file), before);
    EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"case.json", "folder.json"}));
  }

  // And a successful save replaces the content.
  save_study(edited, file);
  EXPECT_EQ(load_study(file, empty_library()).name, "edited");
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"case.json", "folder.json"}));
  fs::remove_all(dir);
}

TEST(CaseFile, JsonSyntaxErrorsGiveLineAndColumn) {
  try {
    parse_study_text("{\n  \"bhadyn\": 1,\n  \"bha\": [,]\n}", empty_library(), ".", "x.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "x.json");
    EXPECT_NE(e.message().find("line 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bhadyn::io
