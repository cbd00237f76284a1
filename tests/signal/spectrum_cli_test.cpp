// `bhadyn spectrum` run as a process (docs/validation.md, "Spectrum"): a synthetic record whose
// tones sit at the case's own first lateral and first torsional frequencies (taken from
// `critical-speeds --json`) reports those modes as nearest, less than one bin away; bad files
// give exit code 2 and a message naming the file, the line and the column.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kCase = BHADYN_SOURCE_DIR "/examples/rotary-pendulum-12in.json";

// stdout (and stderr with `with_stderr`) of `bhadyn ARGS`; rc = exit code.
std::string run(const std::string& args, int& rc, bool with_stderr = false) {
  const std::string cmd = "BHADYN_TOOL_LIBRARY=" BHADYN_SOURCE_DIR "/tool_library " +
                          std::string(BHADYN_BINARY) + " " + args +
                          (with_stderr ? " 2>&1" : " 2>/dev/null");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get()) != nullptr)
    out += buf.data();
  rc = pipe ? WEXITSTATUS(pclose(pipe.release())) : -1;
  return out;
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("bhadyn_spectrum_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

struct CaseModes {
  double lateral_hz = 0.0;  // first lateral mode (one of a degenerate pair)
  int lateral_mode = 0;
  double torsional_hz = 0.0;  // first torsional mode
  int torsional_mode = 0;
};

CaseModes case_modes() {
  int rc = -1;
  const nlohmann::json j = nlohmann::json::parse(run("critical-speeds " + kCase + " --json -", rc));
  EXPECT_EQ(rc, 0);
  CaseModes m;
  for (const auto& mode : j.at("modes")) {
    const std::string kind = mode.at("kind");
    if (kind == "lateral" && m.lateral_mode == 0) {
      m.lateral_mode = mode.at("index");
      m.lateral_hz = mode.at("frequency_hz");
    }
    if (kind == "torsional" && m.torsional_mode == 0) {
      m.torsional_mode = mode.at("index");
      m.torsional_hz = mode.at("frequency_hz");
    }
  }
  return m;
}

TEST(SpectrumCli, PeaksAtTheCasesOwnModesAreMatchedWithinOneBin) {
  const CaseModes modes = case_modes();
  ASSERT_GT(modes.lateral_mode, 0);
  ASSERT_GT(modes.torsional_mode, 0);
  // Sampled at 8x the higher frequency (rounded to 1 Hz), 120 s, 8 s segments.
  const double fs = std::ceil(8.0 * std::max(modes.lateral_hz, modes.torsional_hz));
  const fs::path csv = temp_dir() / "at_modes.csv";
  {
    std::ofstream out(csv);
    out.precision(10);  // time stamps exact to well within the 1 % clock tolerance
    out << "# synthetic: tones at the case's first lateral and torsional frequencies\n";
    out << "time [s], bending_moment [ft.lbf], torque [ft.lbf]\n";
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 50.0);
    const int n = static_cast<int>(120.0 * fs);
    for (int i = 0; i < n; ++i) {
      const double t = i / fs;
      out << t << ", "
          << 20000.0 + 3000.0 * std::sin(2 * std::numbers::pi * modes.lateral_hz * t) + noise(rng)
          << ", "
          << 8000.0 + 1000.0 * std::sin(2 * std::numbers::pi * modes.torsional_hz * t) + noise(rng)
          << "\n";
    }
  }
  int rc = -1;
  const std::string out =
      run("spectrum " + csv.string() + " --case " + kCase + " --segment \"8 s\" --json -", rc);
  ASSERT_EQ(rc, 0) << out.substr(0, 500);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_NEAR(j.at("welch").at("resolution_hz").get<double>(), 0.125,
              1e-9);  // clock from printed stamps
  struct Expect {
    const char* channel;
    int mode;
    const char* kind;
  };
  const Expect expected[] = {{"bending_moment", modes.lateral_mode, "lateral"},
                             {"torque", modes.torsional_mode, "torsional"}};
  ASSERT_EQ(j.at("channels").size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const nlohmann::json& ch = j.at("channels")[c];
    EXPECT_EQ(ch.at("name"), expected[c].channel);
    ASSERT_EQ(ch.at("peaks").size(), 1u) << ch.at("peaks").dump();
    const nlohmann::json& p = ch.at("peaks")[0];
    ASSERT_FALSE(p.at("nearest_mode").is_null());
    EXPECT_EQ(p.at("nearest_mode").at("mode"), expected[c].mode) << expected[c].channel;
    EXPECT_EQ(p.at("nearest_mode").at("kind"), expected[c].kind) << expected[c].channel;
    EXPECT_LT(std::abs(p.at("nearest_mode").at("difference_bins").get<double>()), 1.0);
    // Band power A^2/2 in the file's unit: 3000^2/2 and 1000^2/2 ft.lbf^2 within 3 %.
    const double amplitude = c == 0 ? 3000.0 : 1000.0;
    EXPECT_NEAR(p.at("band_power").get<double>() / (0.5 * amplitude * amplitude), 1.0, 0.03);
  }
  // Text output names the mode; the PNG is written.
  const fs::path png = temp_dir() / "spectrum.png";
  const std::string text = run("spectrum " + csv.string() + " --case " + kCase +
                                   " --channel bending_moment --png " + png.string(),
                               rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(text.find(std::to_string(modes.lateral_mode) + " lateral"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(png));
}

struct BadData {
  const char* what;
  std::string text;
  std::string expected;  // part of stderr
};

TEST(SpectrumCli, BadDataFilesExitTwoNamingFileRowAndColumn) {
  const fs::path dir = temp_dir();
  std::string uniform = "time [s], x [g]\n";
  for (int i = 0; i < 100; ++i)
    uniform += std::to_string(0.01 * i) + ", " + std::to_string(std::sin(i)) + "\n";
  std::string gap = "time [s], x [g]\n";
  for (int i = 0; i < 100; ++i)
    gap += std::to_string(0.01 * (i < 50 ? i : i + 1)) + ", 1\n";
  const BadData cases[] = {
      {"missing unit", "time [s], x\n0, 1\n0.1, 2\n", "line 1, column x: no unit"},
      {"unknown unit", "time [s], x [gee]\n0, 1\n", "line 1, column x [gee]: unknown unit"},
      {"non-uniform", gap, "line 52, column time [s]: non-uniform sampling"},
      {"NaN", "time [s], x [g]\n0, 1\n0.1, NaN\n", "line 3, column x [g]: \"NaN\" is not a finite"},
      {"too short", uniform, "option --segment: the record holds 100 samples"},
  };
  for (const BadData& c : cases) {
    const fs::path f = dir / "bad.csv";
    std::ofstream(f) << c.text;
    int rc = -1;
    const std::string err = run("spectrum " + f.string() + " --segment 200", rc, true);
    EXPECT_EQ(rc, 2) << c.what << ": " << err;
    EXPECT_NE(err.find(f.string()), std::string::npos) << c.what << ": " << err;
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.what << ": " << err;
  }
  int rc = -1;
  std::ofstream(dir / "ok.csv") << uniform;
  const std::string err = run("spectrum " + (dir / "ok.csv").string() + " --channel y", rc, true);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(err.find("option --channel: no channel \"y\""), std::string::npos) << err;
}

}  // namespace
