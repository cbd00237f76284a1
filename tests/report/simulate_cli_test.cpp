// `bhadyn simulate` run as a process on the shipped rotary pendulum example: the HDF5 file of a
// completed run read back through the HDF5 C API (datasets, shapes, units, rows = CSV rows), and
// Ctrl-C (SIGINT) during a long run: exit code 130, status "interrupted", outputs valid and
// complete up to the last sample.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(BHADYN_SOURCE_DIR) + "/examples/rotary-pendulum-12in.json";

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("bhadyn_simcli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Starts `bhadyn simulate ARGS` with stdout to `out` and stderr to `err`; returns the pid.
pid_t start(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("BHADYN_TOOL_LIBRARY", (std::string(BHADYN_SOURCE_DIR) + "/tool_library").c_str(), 1);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(BHADYN_BINARY), const_cast<char*>("simulate")};
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(BHADYN_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int count_lines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    ++n;
  return n;
}

hsize_t rows(hid_t file, const std::string& path, int expected_rank) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << path;
  if (ds < 0) return 0;
  const hid_t space = H5Dget_space(ds);
  EXPECT_EQ(H5Sget_simple_extent_ndims(space), expected_rank) << path;
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  H5Dclose(ds);
  return dims[0];
}

std::string status_attribute(hid_t file) {
  const hid_t attr = H5Aopen_by_name(file, "/", "status", H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0) return "(none)";
  const hid_t type = H5Aget_type(attr);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attr, type, value.data());
  H5Tclose(type);
  H5Aclose(attr);
  return std::string(value.c_str());
}

// The files of one run agree: the HDF5 opens, every sensor channel and the state have one row
// per sample, and each sensor CSV has that many rows under its header.
void expect_consistent_outputs(const fs::path& dir, const nlohmann::json& summary,
                               const std::string& status) {
  const hid_t f = H5Fopen((dir / "simulation.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << "simulation.h5 does not open";
  EXPECT_EQ(status_attribute(f), status);
  const hsize_t samples = rows(f, "/time", 1);
  EXPECT_EQ(samples, summary["samples"].get<hsize_t>());
  EXPECT_GE(samples, 2u);
  EXPECT_EQ(rows(f, "/state/u", 2), samples);
  EXPECT_EQ(rows(f, "/state/v", 2), samples);
  EXPECT_EQ(rows(f, "/state/spin", 2), samples);
  ASSERT_TRUE(summary["sensors"].is_object());
  for (const auto& [name, sensor] : summary["sensors"].items()) {
    for (const char* channel :
         {"displacement_hs", "bending_moment", "torque", "axial_force", "contact_force", "rpm"}) {
      EXPECT_EQ(rows(f, "/sensors/" + name + "/" + channel, 1), samples) << name << channel;
    }
    EXPECT_EQ(count_lines(dir / ("sensor_" + name + ".csv")), static_cast<int>(samples) + 1)
        << name;
  }
  H5Fclose(f);
}

TEST(SimulateCli, ACompletedRunWritesTheDocumentedHdf5Layout) {
  const fs::path dir = temp_dir("complete");
  const pid_t pid = start({kCase, "--model-length", "30 m", "--duration", "0.3 s",
                           "--output-interval", "10 ms", "--out", dir.string(), "--json", "-"},
                          dir / "stdout.json", dir / "stderr.txt");
  ASSERT_EQ(wait_exit(pid), 0) << read_text(dir / "stderr.txt");
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "stdout.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["samples"], 31);  // t = 0 and every 10 ms to 0.3 s
  expect_consistent_outputs(dir, j, "completed");
  fs::remove_all(dir);
}

TEST(SimulateCli, CtrlCStopsCleanlyWithValidOutputs) {
  const fs::path dir = temp_dir("sigint");
  const pid_t pid = start({kCase, "--duration", "600 s", "--output-interval", "5 ms", "--out",
                           dir.string(), "--json", "-"},
                          dir / "stdout.json", dir / "stderr.txt");
  // Wait until the time integration runs (its first progress line), then press Ctrl-C.
  const auto t0 = std::chrono::steady_clock::now();
  while (read_text(dir / "stderr.txt").find("simulate: t = ") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60))
        << "no progress line: " << read_text(dir / "stderr.txt");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  const int rc = wait_exit(pid);
  const std::string err = read_text(dir / "stderr.txt");
  ASSERT_EQ(rc, 130) << err;
  EXPECT_NE(err.find("simulate: interrupted at t = "), std::string::npos) << err;
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "stdout.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_GT(j["simulated_time_s"].get<double>(), 0.0);
  EXPECT_LT(j["simulated_time_s"].get<double>(), 600.0);
  expect_consistent_outputs(dir, j, "interrupted");
  // No temporaries are left in the output folder.
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

}  // namespace
