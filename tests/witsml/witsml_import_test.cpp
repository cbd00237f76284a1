// WITSML 1.4.1.1 import: files the tests write themselves (witsml_writer.hpp), read back into a
// case. Numbers: unit definitions of NIST SP 811 (docs/validation.md, "WITSML import").

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/survey_csv.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/witsml/witsml_import.hpp"
#include "witsml/witsml_writer.hpp"

namespace bhadyn::witsml {
namespace {

using ::testing::HasSubstr;
namespace t = testing;

InputError read_error(const std::string& xml) {
  WitsmlData data;
  try {
    read_witsml_document(xml, "well.xml", data);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "");
}

// The same stations through the survey CSV reader and through WITSML give the same stations and
// the same minimum-curvature positions.
TEST(WitsmlTrajectory, MinimumCurvatureEqualsTheCsvPath) {
  const std::vector<t::Station> stations = t::reference_stations();
  ASSERT_EQ(stations.size(), 301u);
  std::string csv = "MD (ft),Inc (deg),Azi (deg)\n";
  for (const t::Station& s : stations) {
    csv += t::num(s.md_ft) + "," + t::num(s.inc_deg) + "," + t::num(s.azi_deg) + "\n";
  }
  const std::vector<model::SurveyStation> from_csv =
      io::parse_survey_csv(csv, "survey.csv", units::UnitSystem::kOilfield);
  WitsmlData data;
  read_witsml_document(t::trajectory_xml(stations), "traj.xml", data);
  ASSERT_EQ(data.survey.size(), from_csv.size());
  const model::Trajectory a(from_csv);
  const model::Trajectory b(data.survey);
  for (std::size_t i = 0; i < from_csv.size(); ++i) {
    EXPECT_NEAR(data.survey[i].md, from_csv[i].md, 1e-12 * (1.0 + from_csv[i].md)) << i;
    EXPECT_NEAR(data.survey[i].inclination, from_csv[i].inclination, 1e-15) << i;
    EXPECT_NEAR(data.survey[i].azimuth, from_csv[i].azimuth, 1e-15) << i;
    // [m] rounding of the m <-> ft and rad <-> deg conversions only: far below a millimetre.
    EXPECT_LT((a.stations()[i].position - b.stations()[i].position).norm(), 1e-9) << i;
  }
  EXPECT_GT(b.stations().back().position.z(), 1000.0);  // a real deviated well, not all zero
}

TEST(WitsmlTrajectory, PrefixedNamespaceReadsTheSame) {
  const std::vector<t::Station> stations = t::reference_stations();
  WitsmlData plain;
  WitsmlData prefixed;
  read_witsml_document(t::trajectory_xml(stations), "a.xml", plain);
  read_witsml_document(t::trajectory_xml(stations, "witsml:"), "b.xml", prefixed);
  EXPECT_EQ(plain.survey, prefixed.survey);
}

// Each uom spelling against its SI value from the unit's definition.
struct UomCase {
  const char* xml_element;  // a tubularComponent child or a drillingParams child
  const char* uom;
  double si;  // SI value of 1 uom
};

double tubular_value(const std::string& element, const std::string& uom) {
  const std::string measure = t::measure(element, 1.0, uom);
  std::string x =
      "<tubulars><tubular><tubularComponent><typeTubularComp>drill collar"
      "</typeTubularComp><sequence>1</sequence>";
  x += element == "od" ? measure : "<od uom=\"m\">2</od>";
  x += element == "id" ? measure : "<id uom=\"m\">0</id>";
  x += element == "len" ? measure : "<len uom=\"m\">9</len>";
  if (element == "wtPerLen") x += measure;
  x += "</tubularComponent></tubular></tubulars>";
  WitsmlData data;
  read_witsml_document(x, "u.xml", data);
  const TubularItem& c = data.tubular.at(0);
  if (element == "od") return c.od;
  if (element == "id") return c.id;
  if (element == "len") return c.length;
  return c.mass_per_length.value();
}

TEST(WitsmlUom, EachLengthAndMassPerLengthSpelling) {
  const std::vector<UomCase> cases = {
      {"len", "m", 1.0},   {"len", "ft", 0.3048},     {"od", "in", 0.0254},
      {"id", "mm", 0.001}, {"wtPerLen", "kg/m", 1.0}, {"wtPerLen", "lbm/ft", 0.45359237 / 0.3048},
  };
  for (const UomCase& c : cases) {
    EXPECT_NEAR(tubular_value(c.xml_element, c.uom), c.si, 1e-15 * c.si) << c.uom;
  }
}

TEST(WitsmlUom, AnglesForcesSpeedsAndFlow) {
  std::vector<t::Station> one = {{0, 0, 0}, {100, 1, 1}};
  WitsmlData traj;
  read_witsml_document(t::trajectory_xml(one), "t.xml", traj);
  EXPECT_NEAR(traj.survey[1].inclination, 3.14159265358979323846 / 180.0, 1e-17);  // 1 dega
  EXPECT_NEAR(traj.survey[1].md, 100 * 0.3048, 1e-13);  // station 1 in m: 30.48 m
  WitsmlData run;
  read_witsml_document(t::bha_run_xml(), "r.xml", run);
  ASSERT_EQ(run.runs.size(), 1u);
  const OperatingItem& op = run.runs[0];
  EXPECT_NEAR(*op.rpm_min, 60 * 2 * 3.14159265358979323846 / 60, 1e-14);  // rad/s
  EXPECT_NEAR(*op.wob_max, 30 * 4448.2216152605, 1e-9);                   // N, 1 lbf exact
  EXPECT_NEAR(*op.flow_min, 400 * 3.785411784e-3 / 60, 1e-15);            // m3/s, 1 galUS exact
}

TEST(WitsmlUom, RadianInclinationEqualsDegrees) {
  std::vector<t::Station> s = {{0, 0, 0}, {30, 2, 10}, {60, 4, 10}, {90, 6, 10}};
  WitsmlData data;
  read_witsml_document(t::trajectory_xml(s), "t.xml", data);  // station 3 in rad, others dega
  EXPECT_NEAR(data.survey[3].inclination, 6 * 3.14159265358979323846 / 180.0, 1e-16);
  EXPECT_NEAR(data.survey[2].inclination, 4 * 3.14159265358979323846 / 180.0, 1e-16);
}

TEST(WitsmlErrors, UnknownUomNamesTheElementPath) {
  std::string x = t::trajectory_xml(t::reference_stations());
  const std::string station12 = "<trajectoryStation uid=\"s11\">";
  const std::size_t at = x.find("uom=\"dega\"", x.find(station12));
  x.replace(at, 10, "uom=\"grad\"");
  const InputError e = read_error(x);
  EXPECT_EQ(e.field(), "trajectory/trajectoryStation[12]/incl");
  EXPECT_EQ(e.file(), "well.xml");
  EXPECT_THAT(e.message(), HasSubstr("unknown uom \"grad\""));
  EXPECT_THAT(e.message(), HasSubstr("dega"));  // what was expected
}

TEST(WitsmlErrors, UomOfTheWrongDimensionIsRejected) {
  const InputError e = read_error(
      "<trajectorys><trajectory><trajectoryStation><md uom=\"dega\">1</md></trajectoryStation>"
      "</trajectory></trajectorys>");
  EXPECT_EQ(e.field(), "trajectory/trajectoryStation[1]/md");
  EXPECT_THAT(e.message(), HasSubstr("ft"));
}

TEST(WitsmlErrors, MissingUomBadNumberMissingElement) {
  const std::string pre = "<trajectorys><trajectory><trajectoryStation>";
  const std::string post = "</trajectoryStation></trajectory></trajectorys>";
  InputError e = read_error(pre + "<md>100</md>" + post);
  EXPECT_EQ(e.field(), "trajectory/trajectoryStation[1]/md");
  EXPECT_THAT(e.message(), HasSubstr("missing uom"));
  e = read_error(pre + "<md uom=\"ft\">1o0</md>" + post);
  EXPECT_THAT(e.message(), HasSubstr("expected a number, got \"1o0\""));
  e = read_error(pre + "<md uom=\"ft\">100</md><azi uom=\"dega\">3</azi>" + post);
  EXPECT_EQ(e.field(), "trajectory/trajectoryStation[1]/incl");
  EXPECT_THAT(e.message(), HasSubstr("missing"));
}

TEST(WitsmlErrors, InclinationOutsideZeroTo180) {
  const InputError e = read_error(
      "<trajectorys><trajectory><trajectoryStation><md uom=\"m\">1</md><incl uom=\"dega\">181"
      "</incl><azi uom=\"dega\">0</azi></trajectoryStation></trajectory></trajectorys>");
  EXPECT_EQ(e.field(), "trajectory/trajectoryStation[1]/incl");
  EXPECT_THAT(e.message(), HasSubstr("between 0 and 180"));
}

// Found by fuzz_witsml (tests/data/fuzz/witsml/found_invalid_utf8_name): a byte that is not
// UTF-8 in a name reached the JSON writer of the case and threw there (exit 1, not 2).
TEST(WitsmlErrors, TextThatIsNotUtf8IsAnInputError) {
  const InputError e = read_error(
      "<tubulars><tubular><name>8 \x97 BHA</name><tubularComponent><typeTubularComp>bit"
      "</typeTubularComp><sequence>1</sequence><od uom=\"in\">8.5</od><len uom=\"ft\">1</len>"
      "</tubularComponent></tubular></tubulars>");
  EXPECT_EQ(e.field(), "tubular/name");
  EXPECT_THAT(e.message(), HasSubstr("expected UTF-8 text"));
}

TEST(WitsmlErrors, NotXmlAndNotWitsml) {
  EXPECT_THAT(read_error("<trajectorys><trajectory>").message(), HasSubstr("not well-formed"));
  const InputError e = read_error("<wells><well/></wells>");
  EXPECT_EQ(e.field(), "wells");
  EXPECT_THAT(e.message(), HasSubstr("trajectorys, tubulars"));
}

TEST(WitsmlSkipped, UnusedElementsAreListedNotErrors) {
  WitsmlData data;
  read_witsml_document(
      t::trajectory_xml(t::reference_stations(), "",
                        "<corUsed><gravAxialAccelCor uom=\"m/s2\">0</gravAxialAccelCor></corUsed>"
                        "<vendorExt>x</vendorExt>"),
      "t.xml", data);
  read_witsml_document(t::tubular_xml(t::reference_bha(), "<customData><a>1</a></customData>"),
                       "b.xml", data);
  EXPECT_THAT(data.skipped, ::testing::Contains("trajectory/trajectoryStation[6]/corUsed"));
  EXPECT_THAT(data.skipped, ::testing::Contains("trajectory/trajectoryStation[6]/vendorExt"));
  EXPECT_THAT(data.skipped, ::testing::Contains("tubular/tubularComponent[1]/customData"));
  EXPECT_THAT(data.skipped, ::testing::Contains("tubular/tubularComponent[1]/connection"));
}

io::ToolLibrary source_library() {
  return io::ToolLibrary::load_directory(std::string(BHADYN_SOURCE_DIR) + "/tool_library");
}

WitsmlData reference_data(const std::vector<t::Tubular>& bha) {
  WitsmlData data;
  read_witsml_document(t::trajectory_xml(t::reference_stations()), "t.xml", data);
  read_witsml_document(t::tubular_xml(bha), "b.xml", data);
  read_witsml_document(t::wb_geometry_xml(), "g.xml", data);
  read_witsml_document(t::bha_run_xml(), "r.xml", data);
  return data;
}

TEST(WitsmlCase, TwentyComponentBhaBitFirstWithLibraryMatches) {
  ASSERT_EQ(t::reference_bha().size(), 20u);
  WitsmlData data = reference_data(t::reference_bha());
  const model::Study study = build_study(data, source_library());
  EXPECT_NO_THROW(model::validate(study));
  ASSERT_EQ(study.bha.components.size(), 19u);
  ASSERT_EQ(study.drill_string.sections.size(), 1u);
  EXPECT_EQ(study.bha.components[0].type, model::ComponentType::kBit);
  EXPECT_EQ(study.bha.components[0].library_id, "bit-pdc-8.5in-6b");
  EXPECT_EQ(study.bha.components[1].library_id, "stab-ib-8.5in-6.75in-nb");      // 5.5 ft
  EXPECT_EQ(study.bha.components[5].library_id, "stab-ib-8.5in-6.75in-string");  // 6 ft
  EXPECT_EQ(study.bha.components[3].library_id, "nmdc-6.75in-2.8125in");         // 101 lbm/ft
  EXPECT_EQ(study.bha.components[6].library_id, "dc-6.75in-2.8125in");
  EXPECT_EQ(study.bha.components[14].library_id, "jar-6.5in");
  EXPECT_EQ(study.drill_string.sections[0].library_id, "dp-5in-19.5");
  EXPECT_TRUE(study.drill_string.sections[0].tool_joint.has_value());  // from the catalogue
  // Measured values win over the catalogue: the MWD's 95 lbm/ft given in kg/m.
  EXPECT_NEAR(*study.bha.components[4].mass_per_length, 95 * 0.45359237 / 0.3048, 1e-9);
  EXPECT_NEAR(study.bha.components[6].length, 31 * 0.3048, 1e-12);  // given in m
  ASSERT_EQ(study.wellbore.hole_sections.size(), 2u);
  EXPECT_TRUE(study.wellbore.hole_sections[0].cased);
  EXPECT_NEAR(study.wellbore.hole_sections[1].diameter, 8.5 * 0.0254, 1e-12);
  EXPECT_NEAR(study.operating.rotary_speed, 110 * 2 * 3.14159265358979323846 / 60, 1e-12);
  EXPECT_NEAR(study.operating.bit_depth, 9000 * 0.3048, 1e-9);
  EXPECT_TRUE(data.warnings.empty()) << data.warnings.front();
}

// The fuzz seeds (tests/data/witsml): prefixed namespace, blades placed by distBladeBot, a
// rejected station left out, mixed force and flow units in bhaRun.
TEST(WitsmlCase, SeedFilesImportWithTheFileBladeDataAndWithoutRejectedStations) {
  WitsmlData data;
  for (const char* f : {"trajectory.xml", "tubular.xml", "wbgeometry.xml", "bharun.xml"}) {
    const std::string path = std::string(BHADYN_SOURCE_DIR) + "/tests/data/witsml/" + f;
    read_witsml_document(io::read_file(path), path, data);
  }
  const model::Study study = build_study(data, source_library());
  EXPECT_NO_THROW(model::validate(study));
  EXPECT_EQ(study.wellbore.survey.size(), 5u);
  EXPECT_THAT(data.skipped,
              ::testing::Contains("trajectory/trajectoryStation[5] (statusTrajStation rejected)"));
  const model::Component& stab = study.bha.components.at(1);
  ASSERT_EQ(stab.blades.size(), 1u);
  EXPECT_NEAR(stab.blades[0].position, (2.0 + 0.75) * 0.3048, 1e-12);  // distBladeBot + len/2
  EXPECT_NEAR(stab.blades[0].length, 1.5 * 0.3048, 1e-12);
  EXPECT_NEAR(stab.od, 6.75 * 0.0254, 1e-12);                       // 171.45 mm
  EXPECT_NEAR(study.ranges.wob.from, 50e3, 1e-9);                   // 50 kN
  EXPECT_NEAR(study.ranges.flow_rate.to, 1900 * 1e-3 / 60, 1e-15);  // L/min
}

TEST(WitsmlCase, PipeOnlyTubularImportsWithAWarning) {
  WitsmlData data =
      reference_data({{"drill collar", 6.75, 2.8125, 300.0}, {"drill pipe", 5.0, 4.276, 8000.0}});
  const model::Study study = build_study(data, source_library());
  EXPECT_NO_THROW(model::validate(study));
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_THAT(data.warnings[0], HasSubstr("no bit"));
}

TEST(WitsmlCase, RepeatedSequenceIsAnError) {
  WitsmlData data = reference_data(t::reference_bha());
  data.tubular[3].sequence = 3;
  try {
    build_study(data, source_library());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tubular/tubularComponent[4]/sequence");
  }
}

}  // namespace
}  // namespace bhadyn::witsml
