#pragma once
// Outputs of `bhadyn simulate` (layout in docs/file-format.md, "Simulation outputs"):
//  - one CSV per sensor, sensor_NAME.csv: a column per channel, header "time [s],channel
//  [unit]...",
//    one row per output sample;
//  - simulation.h5: /time, /state/u, /state/v, /state/spin, /mesh/distance_from_bit,
//    /sensors/NAME/CHANNEL, attributes with the units, the case name and the run's status;
//  - the JSON summary: run statistics and per sensor the channels' min, max, mean and RMS.
// Files are written to temporaries and renamed into place by finish() (complete or interrupted
// runs); a writer destroyed without finish() (a failed run) leaves no output file behind.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bhadyn/fem/mesh.hpp"
#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/hdf5_file.hpp"
#include "bhadyn/model/study.hpp"
#include "bhadyn/td/sensor_recorder.hpp"
#include "bhadyn/td/simulation.hpp"

namespace bhadyn::report {

// "completed", "interrupted" or "failed".
std::string simulation_status(const td::SimulationResult& result);

class SimulationWriter {
 public:
  // Creates `dir` and the (temporary) files for the recorder's sensors and the mesh's DOFs.
  SimulationWriter(const std::filesystem::path& dir, const std::string& case_name,
                   const td::SensorRecorder& sensors, const fem::Mesh& mesh);
  // One output sample, after recorder.record() of the same time: full u [m, rad], v [m/s, rad/s]
  // (th3 = twist), spin [rad] the accumulated spin angle per node.
  void write(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
             const Eigen::VectorXd& spin, const td::SensorRecorder& recorder);
  // Status attribute, then every file renamed into place.
  void finish(const std::string& status, const std::string& message);
  long samples() const { return samples_; }
  const std::filesystem::path& hdf5_path() const { return hdf5_->path(); }
  std::vector<std::filesystem::path> csv_paths() const;

 private:
  std::vector<std::unique_ptr<io::AtomicTextFile>> csv_;
  std::unique_ptr<io::Hdf5Writer> hdf5_;
  int time_series_ = -1;
  int u_series_ = -1;
  int v_series_ = -1;
  int spin_series_ = -1;
  std::vector<std::array<int, td::kSensorChannelCount>> sensor_series_;
  long samples_ = 0;
};

// The summary of a run. Failed runs carry status, message and last residual only (never numbers
// that look valid); recorder may be nullptr (the run failed before the first sample).
nlohmann::ordered_json simulation_json(const model::Study& study,
                                       const td::SimulationOptions& options,
                                       const td::SimulationResult& result,
                                       const td::SensorRecorder* recorder,
                                       const SimulationWriter* writer);

// Plain-text summary: one line of run statistics and a table of the sensors' statistics.
std::string simulation_text(const td::SimulationResult& result, const td::SensorRecorder& recorder);

}  // namespace bhadyn::report
