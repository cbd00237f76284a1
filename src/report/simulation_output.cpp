#include "bhadyn/report/simulation_output.hpp"

#include <cstdio>
#include <sstream>

#include "bhadyn/fem/dof.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

namespace {

// Shortest text that reads back the same double (CSV cells).
void append_number(std::string& out, double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.10g", v);
  out.append(buf, static_cast<std::size_t>(n));
}

std::string csv_header() {
  std::string h = "time [s]";
  for (const td::SensorChannelInfo& c : td::sensor_channels()) {
    h += std::string(",") + c.name + " [" + c.unit + "]";
  }
  return h + "\n";
}

}  // namespace

std::string simulation_status(const td::SimulationResult& result) {
  if (result.cancelled) return "interrupted";
  return result.report.ok() ? "completed" : "failed";
}

SimulationWriter::SimulationWriter(const std::filesystem::path& dir, const std::string& case_name,
                                   const td::SensorRecorder& sensors, const fem::Mesh& mesh) {
  std::filesystem::create_directories(dir);
  for (const model::Sensor& s : sensors.sensors()) {
    csv_.push_back(std::make_unique<io::AtomicTextFile>(dir / ("sensor_" + s.name + ".csv")));
    csv_.back()->write(csv_header());
  }
  hdf5_ = std::make_unique<io::Hdf5Writer>(dir / "simulation.h5");
  io::Hdf5Writer& h = *hdf5_;
  h.attribute("/", "case", case_name);
  h.attribute("/", "producer", "bhadyn simulate");
  h.attribute("/", "units", "SI (rpm channels in rpm); each dataset carries its unit");
  time_series_ = h.create_series("/time", 0);
  h.attribute("/time", "unit", "s");
  h.create_group("/mesh");
  const int nodes = mesh.node_count();
  const int mesh_series = h.create_series("/mesh/distance_from_bit", 0);
  for (const fem::Node& n : mesh.nodes)
    h.append(mesh_series, n.distance_from_bit);
  h.attribute("/mesh/distance_from_bit", "unit", "m");
  h.create_group("/state");
  const std::string dof_layout =
      "6 per node, bit first: u1 (high side), u2 (right side), u3 (axial), th1, th2, th3 (twist "
      "relative to the top drive) in the nodal hole frames";
  u_series_ = h.create_series("/state/u", fem::kDofPerNode * nodes);
  h.attribute("/state/u", "unit", "m, rad");
  h.attribute("/state/u", "layout", dof_layout);
  v_series_ = h.create_series("/state/v", fem::kDofPerNode * nodes);
  h.attribute("/state/v", "unit", "m/s, rad/s");
  h.attribute("/state/v", "layout", dof_layout);
  spin_series_ = h.create_series("/state/spin", nodes);
  h.attribute("/state/spin", "unit", "rad");
  h.attribute("/state/spin", "layout", "accumulated spin angle psi per node, bit first");
  h.create_group("/sensors");
  for (const model::Sensor& s : sensors.sensors()) {
    const std::string group = "/sensors/" + s.name;
    h.create_group(group);
    h.attribute(group, "distance_from_bit", s.distance_from_bit);
    h.attribute(group, "distance_from_bit_unit", "m");
    std::array<int, td::kSensorChannelCount> ids{};
    for (int c = 0; c < td::kSensorChannelCount; ++c) {
      const td::SensorChannelInfo& info = td::sensor_channels()[c];
      const std::string path = group + "/" + info.name;
      ids[c] = h.create_series(path, 0);
      h.attribute(path, "unit", info.unit);
    }
    sensor_series_.push_back(ids);
  }
}

void SimulationWriter::write(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& spin, const td::SensorRecorder& recorder) {
  io::Hdf5Writer& h = *hdf5_;
  h.append(time_series_, time);
  h.append(u_series_, u.data());
  h.append(v_series_, v.data());
  h.append(spin_series_, spin.data());
  std::string row;
  for (std::size_t i = 0; i < csv_.size(); ++i) {
    const td::SensorValues& values = recorder.last()[i];
    row.clear();
    append_number(row, time);
    for (int c = 0; c < td::kSensorChannelCount; ++c) {
      h.append(sensor_series_[i][c], values[c]);
      row += ',';
      append_number(row, values[c]);
    }
    row += '\n';
    csv_[i]->write(row);
  }
  ++samples_;
}

void SimulationWriter::finish(const std::string& status, const std::string& message) {
  hdf5_->attribute("/", "status", status);
  hdf5_->attribute("/", "message", message);
  hdf5_->attribute("/", "samples", static_cast<double>(samples_));
  hdf5_->commit();
  for (auto& f : csv_)
    f->commit();
}

std::vector<std::filesystem::path> SimulationWriter::csv_paths() const {
  std::vector<std::filesystem::path> out;
  for (const auto& f : csv_)
    out.push_back(f->path());
  return out;
}

nlohmann::ordered_json simulation_json(const model::Study& study,
                                       const td::SimulationOptions& options,
                                       const td::SimulationResult& result,
                                       const td::SensorRecorder* recorder,
                                       const SimulationWriter* writer) {
  nlohmann::ordered_json j;
  j["status"] = simulation_status(result);
  j["message"] = result.report.message;
  j["case"] = study.name;
  if (!result.report.ok() && !result.cancelled) {
    j["solver_status"] = status_name(result.report.status);
    j["last_residual_n"] = result.report.last_residual;
    return j;  // never numbers that look valid
  }
  const td::SimulationStatistics& s = result.statistics;
  const td::IntegratorStatistics& it = s.integrator;
  const double steps = static_cast<double>(std::max<long>(it.accepted_steps, 1));
  j["duration_s"] = options.duration;
  j["simulated_time_s"] = s.simulated_time;
  j["wall_s"] = s.wall_seconds;
  j["statics_s"] = s.statics_seconds;
  j["real_time_factor"] = s.real_time_factor;
  j["steps"] = it.accepted_steps;
  j["rejected_steps"] = it.rejected_steps;
  j["newton_iterations"] = it.newton_iterations;
  j["factorizations"] = it.factorizations;
  j["newton_iterations_per_step"] = static_cast<double>(it.newton_iterations) / steps;
  j["factorizations_per_step"] = static_cast<double>(it.factorizations) / steps;
  j["max_step_s"] = s.max_step;
  j["contact_time_s"] = s.contact_time;
  j["dof_count"] = s.dof_count;
  j["samples"] = s.samples;
  if (writer != nullptr) {
    j["outputs"]["hdf5"] = writer->hdf5_path().string();
    j["outputs"]["csv"] = nlohmann::ordered_json::array();
    for (const auto& p : writer->csv_paths())
      j["outputs"]["csv"].push_back(p.string());
  }
  nlohmann::ordered_json sensors = nlohmann::ordered_json::object();
  if (recorder != nullptr) {
    for (std::size_t i = 0; i < recorder->sensors().size(); ++i) {
      const model::Sensor& sensor = recorder->sensors()[i];
      nlohmann::ordered_json e;
      e["distance_from_bit_m"] = sensor.distance_from_bit;
      for (int c = 0; c < td::kSensorChannelCount; ++c) {
        const td::SensorChannelInfo& info = td::sensor_channels()[c];
        const td::ChannelStatistics& st = recorder->statistics()[i][c];
        e[info.name] = {{"unit", info.unit}, {"min", st.min}, {"max", st.max},
                        {"mean", st.mean},   {"rms", st.rms}, {"last", recorder->last()[i][c]}};
      }
      sensors[sensor.name] = e;
    }
  }
  j["sensors"] = sensors;
  return j;
}

std::string simulation_text(const td::SimulationResult& result,
                            const td::SensorRecorder& recorder) {
  const td::SimulationStatistics& s = result.statistics;
  const td::IntegratorStatistics& it = s.integrator;
  const double steps = static_cast<double>(std::max<long>(it.accepted_steps, 1));
  std::ostringstream os;
  os.precision(4);
  os << "simulate: " << simulation_status(result) << ", " << s.simulated_time << " s simulated in "
     << s.wall_seconds << " s (real-time factor " << s.real_time_factor << "), "
     << it.accepted_steps << " steps, " << it.rejected_steps << " rejected, "
     << static_cast<double>(it.newton_iterations) / steps << " Newton iterations and "
     << static_cast<double>(it.factorizations) / steps << " factorisations per step\n\n";
  os << "sensor              channel            unit      min          max          mean"
        "         rms\n";
  for (std::size_t i = 0; i < recorder.sensors().size(); ++i) {
    for (int c = 0; c < td::kSensorChannelCount; ++c) {
      const td::SensorChannelInfo& info = td::sensor_channels()[c];
      const td::ChannelStatistics& st = recorder.statistics()[i][c];
      char line[200];
      std::snprintf(line, sizeof line, "%-19s %-18s %-9s %-12.5g %-12.5g %-12.5g %-12.5g\n",
                    c == 0 ? recorder.sensors()[i].name.c_str() : "", info.name, info.unit, st.min,
                    st.max, st.mean, st.rms);
      os << line;
    }
  }
  return os.str();
}

}  // namespace bhadyn::report
