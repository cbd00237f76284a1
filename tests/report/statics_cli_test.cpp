// `bhadyn statics` run as a process on the shipped rotary pendulum example at 150 klbf WOB, past
// the buckling load of 11 of its 12 sections (issue 13 item 10: it used to stop at load factor
// 0.02 after 68 step cuts): it converges, exits 0 and says "ok", and the axial equilibrium holds
// against the example as shipped (30 klbf): the case models no friction, so the wall forces are
// normal to the hole axis, the weight is unchanged, and the hook load falls by the added 120 klbf
// (axial force balance of the string; achieved 4e-7, asserted 1e-4).

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/units.hpp"
#include "support/run_bhadyn.hpp"

namespace bhadyn {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(BHADYN_SOURCE_DIR) + "/examples/rotary-pendulum-12in.json";
const std::string kLibrary = std::string(BHADYN_SOURCE_DIR) + "/tool_library";

constexpr auto run = test_support::run_bhadyn;  // stdout of `bhadyn ARGS`

TEST(StaticsCli, RotaryExampleAt150KlbfConvergesAndKeepsAxialEquilibrium) {
  ::setenv("BHADYN_TOOL_LIBRARY", kLibrary.c_str(), 1);
  model::Study s = io::load_study(kCase);
  const double shipped_wob = s.operating.wob;
  ASSERT_NEAR(shipped_wob, 30.0 * units::kKilopoundForce, 1e-6);
  s.operating.wob = 150.0 * units::kKilopoundForce;
  const fs::path dir =
      fs::temp_directory_path() / ("bhadyn_statics150_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path heavy = dir / "rotary-150klbf.json";
  io::save_study(s, heavy);

  int rc = -1;
  const std::string text = run("statics " + heavy.string(), rc);
  EXPECT_EQ(rc, 0) << text.substr(0, 400);
  EXPECT_EQ(text.rfind("statics: ok", 0), 0u) << text.substr(0, 400);

  const nlohmann::json j =
      nlohmann::json::parse(run("statics " + heavy.string() + " --json -", rc));
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(j["status"], "ok") << j["message"];
  const nlohmann::json j0 = nlohmann::json::parse(run("statics " + kCase + " --json -", rc));
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(j0["status"], "ok");
  const double drop = j0["hook_load_n"].get<double>() - j["hook_load_n"].get<double>();
  const double added = s.operating.wob - shipped_wob;
  std::printf("hook load %.1f N -> %.1f N, drop %.1f N for %.1f N more WOB\n",
              j0["hook_load_n"].get<double>(), j["hook_load_n"].get<double>(), drop, added);
  EXPECT_NEAR(drop, added, 1e-4 * added);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bhadyn
