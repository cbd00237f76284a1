// Outputs of `bhadyn simulate` (docs/file-format.md, "Simulation outputs"): the writer's CSV and
// HDF5 files read back (HDF5 through its C API), the atomic finish, and the JSON summary's rules.
#include "bhadyn/report/simulation_output.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/pro/statics.hpp"
#include "support/reference_components.hpp"

namespace bhadyn::report {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("bhadyn_simout_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// 20 m of 8 in collar in a vertical hole: a small static model to hang the sensors on.
pro::StaticsResult small_statics() {
  model::Study s = test_support::vertical_collar_study(20.0, 40e3);
  s.name = "writer test";
  pro::StaticsOptions o = pro::StaticsOptions::from_study(s);
  o.model_length = 20.0;
  pro::StaticsResult r = pro::analyse_statics(s, o);
  EXPECT_TRUE(r.report.ok()) << r.report.message;
  return r;
}

int count_lines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    ++n;
  return n;
}

std::vector<double> read_dataset(hid_t file, const std::string& path, std::vector<hsize_t>& dims) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << path;
  if (ds < 0) return {};
  const hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  dims.assign(static_cast<std::size_t>(rank), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t total = 1;
  for (hsize_t d : dims)
    total *= d;
  std::vector<double> out(total);
  H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t attr = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << object << " " << name;
  if (attr < 0) return {};
  const hid_t type = H5Aget_type(attr);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(attr, type, value.data());
  H5Tclose(type);
  H5Aclose(attr);
  return std::string(value.c_str());
}

TEST(SimulationWriter, CsvAndHdf5HoldEverySampleWithUnits) {
  const pro::StaticsResult r = small_statics();
  const fs::path dir = temp_dir("files");
  td::SensorRecorder rec(r.model, {{"near_bit", 1.0}, {"top", 20.0}});
  const int n = r.model.dof_count();
  const int nodes = r.model.mesh().node_count();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  {
    SimulationWriter w(dir, "writer test", rec, r.model.mesh());
    // 300 samples: more than one 256-row HDF5 chunk.
    for (int k = 0; k < 300; ++k) {
      const double t = 0.01 * k;
      v(fem::global_dof(nodes / 2, fem::Dof::kU1)) = t;  // a marker to read back
      rec.record(t, r.state, v, a, 12.0);
      const Eigen::VectorXd spin = Eigen::VectorXd::Constant(nodes, 12.0 * t);
      w.write(t, r.state, v, spin, rec);
    }
    // Nothing is visible before finish(): the files are temporaries.
    EXPECT_FALSE(fs::exists(dir / "simulation.h5"));
    EXPECT_FALSE(fs::exists(dir / "sensor_top.csv"));
    w.finish("completed", "reached t = 2.99 s");
    EXPECT_EQ(w.samples(), 300);
  }
  // CSV: header with units, one row per sample.
  std::ifstream csv(dir / "sensor_top.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time [s],displacement_hs [m],displacement_rs [m],radial_offset [m]", 0),
            0u)
      << header;
  EXPECT_NE(header.find("bending_moment [N.m],torque [N.m],axial_force [N]"), std::string::npos);
  EXPECT_NE(header.find(",rpm [rpm]"), std::string::npos) << header;
  EXPECT_EQ(count_lines(dir / "sensor_top.csv"), 301);
  EXPECT_EQ(count_lines(dir / "sensor_near_bit.csv"), 301);
  // HDF5: the documented layout.
  const hid_t f = H5Fopen((dir / "simulation.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_string_attribute(f, "/", "case"), "writer test");
  EXPECT_EQ(read_string_attribute(f, "/", "status"), "completed");
  EXPECT_EQ(read_string_attribute(f, "/time", "unit"), "s");
  EXPECT_EQ(read_string_attribute(f, "/sensors/top/bending_moment", "unit"), "N.m");
  EXPECT_EQ(read_string_attribute(f, "/sensors/top/rpm", "unit"), "rpm");
  std::vector<hsize_t> dims;
  const std::vector<double> time = read_dataset(f, "/time", dims);
  ASSERT_EQ(dims, std::vector<hsize_t>{300});
  EXPECT_DOUBLE_EQ(time[299], 2.99);
  const std::vector<double> u = read_dataset(f, "/state/u", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{300, static_cast<hsize_t>(n)}));
  for (int i = 0; i < n; ++i)
    EXPECT_EQ(u[299 * static_cast<std::size_t>(n) + i], r.state(i));
  const std::vector<double> vel = read_dataset(f, "/state/v", dims);
  EXPECT_DOUBLE_EQ(
      vel[257 * static_cast<std::size_t>(n) + fem::global_dof(nodes / 2, fem::Dof::kU1)], 2.57);
  const std::vector<double> spin = read_dataset(f, "/state/spin", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{300, static_cast<hsize_t>(nodes)}));
  EXPECT_DOUBLE_EQ(spin[10 * static_cast<std::size_t>(nodes)], 1.2);
  const std::vector<double> rpm = read_dataset(f, "/sensors/top/rpm", dims);
  ASSERT_EQ(dims, std::vector<hsize_t>{300});
  EXPECT_NEAR(rpm[5], 12.0 / units::kRpm, 1e-9);  // the top-drive speed: the top is not twisted
  const std::vector<double> tension = read_dataset(f, "/sensors/near_bit/axial_force", dims);
  EXPECT_NEAR(tension[0], rec.last()[0][static_cast<int>(td::SensorChannel::kAxialForce)], 1e-9);
  const std::vector<double> s = read_dataset(f, "/mesh/distance_from_bit", dims);
  ASSERT_EQ(dims, std::vector<hsize_t>{static_cast<hsize_t>(nodes)});
  EXPECT_DOUBLE_EQ(s.back(), 20.0);
  H5Fclose(f);
  fs::remove_all(dir);
}

TEST(SimulationWriter, AWriterDestroyedWithoutFinishLeavesNoFile) {
  const pro::StaticsResult r = small_statics();
  const fs::path dir = temp_dir("abandon");
  td::SensorRecorder rec(r.model, {{"near_bit", 1.0}});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.model.dof_count());
  {
    SimulationWriter w(dir, "abandoned", rec, r.model.mesh());
    rec.record(0.0, r.state, zero, zero);
    w.write(0.0, r.state, zero, Eigen::VectorXd::Zero(r.model.mesh().node_count()), rec);
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "temporaries left behind";
  fs::remove_all(dir);
}

TEST(SimulationJson, AFailedRunGivesItsReportAndNoNumbers) {
  model::Study study;
  study.name = "failing";
  td::SimulationResult failed;
  failed.report.status = SolveStatus::kNotConverged;
  failed.report.message = "Newton did not converge at t = 1.25 s";
  failed.report.last_residual = 3.5e4;
  failed.statistics.real_time_factor = 2.0;
  const nlohmann::ordered_json j =
      simulation_json(study, td::SimulationOptions{}, failed, nullptr, nullptr);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["message"], "Newton did not converge at t = 1.25 s");
  EXPECT_EQ(j["last_residual_n"], 3.5e4);
  EXPECT_FALSE(j.contains("real_time_factor")) << j.dump(2);
  EXPECT_FALSE(j.contains("sensors")) << j.dump(2);
  td::SimulationResult stopped;
  stopped.cancelled = true;
  EXPECT_EQ(simulation_json(study, td::SimulationOptions{}, stopped, nullptr, nullptr)["status"],
            "interrupted");
}

}  // namespace
}  // namespace bhadyn::report
