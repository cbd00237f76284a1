// `bhadyn import witsml FILE... -o CASE` end to end: the tests write the WITSML files, import
// them, and the written case passes `check` and runs `critical-speeds` unchanged.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "witsml/witsml_writer.hpp"

namespace bhadyn::witsml {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
namespace t = testing;

struct CommandRun {
  int rc = -1;
  std::string out;  // stdout and stderr
};

CommandRun run(const std::string& args) {
  const std::string cmd = "BHADYN_TOOL_LIBRARY=" + std::string(BHADYN_SOURCE_DIR) +
                          "/tool_library " + std::string(BHADYN_BINARY) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  CommandRun r;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get()) != nullptr)
    r.out += buf.data();
  r.rc = pipe ? WEXITSTATUS(pclose(pipe.release())) : -1;
  return r;
}

class WitsmlCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bhadyn_witsml_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // BHADYN_KEEP_TEST_FILES=1 keeps the written files for a look.
  void TearDown() override {
    if (std::getenv("BHADYN_KEEP_TEST_FILES") == nullptr) fs::remove_all(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string files(const std::vector<t::Tubular>& bha) {
    return write("traj.xml",
                 t::trajectory_xml(t::reference_stations(), "", "<vendorExt>x</vendorExt>")) +
           " " + write("bha.xml", t::tubular_xml(bha)) + " " +
           write("geo.xml", t::wb_geometry_xml()) + " " + write("run.xml", t::bha_run_xml());
  }
  fs::path dir_;
};

TEST_F(WitsmlCli, ImportedCaseChecksAndRunsCriticalSpeeds) {
  const std::string out = (dir_ / "case.json").string();
  const CommandRun imp = run("import witsml " + files(t::reference_bha()) + " -o " + out);
  ASSERT_EQ(imp.rc, 0) << imp.out;
  EXPECT_THAT(imp.out, HasSubstr("-> library bit-pdc-8.5in-6b"));
  EXPECT_THAT(imp.out, HasSubstr("trajectory: 301 survey stations"));
  EXPECT_THAT(imp.out, HasSubstr("trajectory/trajectoryStation[*]/vendorExt\n"));
  EXPECT_THAT(imp.out, HasSubstr("tubular/tubularComponent[*]/connection (20x)"));
  EXPECT_THAT(imp.out, HasSubstr("19 BHA components, 1 drill-string sections, 301 survey stations, "
                                 "2 hole sections"));
  const CommandRun check = run("check " + out);
  ASSERT_EQ(check.rc, 0) << check.out;
  EXPECT_THAT(check.out, HasSubstr("OK: the case is valid."));
  const CommandRun cs = run("critical-speeds " + out + " --json -");
  ASSERT_EQ(cs.rc, 0) << cs.out;
  EXPECT_THAT(cs.out, HasSubstr("\"status\""));
}

TEST_F(WitsmlCli, PipeOnlyStringWarnsAndStillWritesAValidCase) {
  const std::string out = (dir_ / "pipe.json").string();
  const CommandRun imp =
      run("import witsml " +
          files({{"drill collar", 6.75, 2.8125, 300.0}, {"drill pipe", 5.0, 4.276, 8000.0}}) +
          " -o " + out);
  ASSERT_EQ(imp.rc, 0) << imp.out;
  EXPECT_THAT(imp.out, HasSubstr("warning: the tubular has no bit"));
  EXPECT_EQ(run("check " + out).rc, 0);
}

TEST_F(WitsmlCli, BadUomExitsTwoNamingFileAndPathAndLeavesNoCase) {
  std::string bha = t::tubular_xml(t::reference_bha());
  bha.replace(bha.find("uom=\"in\""), 8, "uom=\"inches\"");
  const std::string bad = write("bad.xml", bha);
  const std::string out = (dir_ / "bad.json").string();
  const CommandRun imp = run("import witsml " + bad + " -o " + out);
  EXPECT_EQ(imp.rc, 2) << imp.out;
  EXPECT_THAT(imp.out, HasSubstr(bad + ": tubular/tubularComponent[1]/od: unknown uom \"inches\""));
  EXPECT_THAT(imp.out, HasSubstr("expected one of"));
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace bhadyn::witsml
