#include "bhadyn/report/sweep_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "bhadyn/io/hdf5_file.hpp"

namespace bhadyn::report {

namespace {

using D = units::Dimension;

// "motor section" -> "motor_section": a JSON key / HDF5 name from a section name.
std::string key_of(const std::string& name) {
  std::string k;
  for (char c : name)
    k += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return k;
}

Column column(std::string title, std::string key, D dimension = D::kDimensionless,
              int precision = 4, std::string unit = "") {
  return {std::move(title), std::move(key),  dimension, units::Flavour::kDefault,
          precision,        std::move(unit), false};
}

Table empty_table(const model::DesignSweep& sweep, std::string title) {
  Table t(std::move(title));
  t.add_column(count_column("Rank", "rank"));
  t.add_column(column("Variant", "variant"));
  t.add_column(column("Status", "status"));
  const auto ran = [&](const char* a) {
    return std::find(sweep.analyses.begin(), sweep.analyses.end(), a) != sweep.analyses.end();
  };
  t.add_column(column("Operating speed", "operating_speed_rad_s", D::kAngularVelocity));
  if (ran("critical-speeds")) {
    t.add_column(
        column("Nearest critical speed", "nearest_critical_speed_rad_s", D::kAngularVelocity));
    t.add_column(column("Margin", "critical_speed_margin", D::kDimensionless, 3, "%"));
  }
  if (ran("forced")) {
    t.add_column(column("Peak dynamic moment", "peak_dynamic_moment_n_m", D::kMoment));
    t.add_column(column("At speed", "peak_moment_speed_rad_s", D::kAngularVelocity));
    for (const std::string& s : sweep.section_names) {
      t.add_column(column("Peak moment " + s, "peak_moment_" + key_of(s) + "_n_m", D::kMoment));
    }
  }
  if (ran("statics")) {
    t.add_column(column("Max side force", "max_side_force_n", D::kForce));
    t.add_column(column("Bit side force", "bit_side_force_n", D::kForce));
    t.add_column(column("Bit tilt", "bit_tilt_rad", D::kAngle));
  }
  t.add_column(column("Time", "seconds", D::kTime, 3));
  return t;
}

void add_outcome(Table& t, const model::DesignSweep& sweep, const model::DesignOutcome& o) {
  const auto ran = [&](const char* a) {
    return std::find(sweep.analyses.begin(), sweep.analyses.end(), a) != sweep.analyses.end();
  };
  std::vector<Cell> row = {o.rank > 0 ? static_cast<double>(o.rank) : std::nan(""), o.variant,
                           std::string(model::design_status_name(o.status)), o.operating_rpm};
  if (ran("critical-speeds")) {
    row.emplace_back(o.nearest_critical_speed);
    row.emplace_back(o.critical_speed_margin);
  }
  if (ran("forced")) {
    row.emplace_back(o.peak_dynamic_moment);
    row.emplace_back(o.peak_moment_speed);
    for (double m : o.section_peak_moment)
      row.emplace_back(m);
  }
  if (ran("statics")) {
    row.emplace_back(o.max_side_force);
    row.emplace_back(o.bit_side_force);
    row.emplace_back(o.bit_tilt);
  }
  row.emplace_back(o.seconds);
  t.add_row(std::move(row));
}

}  // namespace

Table sweep_table(const model::DesignSweep& sweep) {
  Table t = empty_table(sweep, "Design sweep: " + sweep.name);
  for (const model::DesignOutcome& o : sweep.outcomes)
    add_outcome(t, sweep, o);
  return t;
}

Table sweep_ranking_table(const model::DesignSweep& sweep) {
  Table t = empty_table(sweep, "Ranking by " + sweep.rank_by);
  for (int i : sweep.ranking)
    add_outcome(t, sweep, sweep.outcomes[i]);
  return t;
}

nlohmann::json sweep_json(const model::DesignSweep& sweep) {
  nlohmann::json j;
  j["study"] = sweep.name;
  j["analyses"] = sweep.analyses;
  j["rank_by"] = sweep.rank_by;
  j["threads"] = sweep.threads;
  j["ranks"] = sweep.ranks;
  j["cancelled"] = sweep.cancelled;
  j["lost_ranks"] = sweep.lost_ranks;
  j["seconds"] = sweep.seconds;
  j["failed"] = sweep.failed();
  j["sections"] = sweep.section_names;
  j["ranking"] = nlohmann::json::array();
  for (int i : sweep.ranking)
    j["ranking"].push_back(sweep.outcomes[i].variant);
  nlohmann::json rows = sweep_table(sweep).to_json();
  for (std::size_t i = 0; i < sweep.outcomes.size(); ++i) {
    const model::DesignOutcome& o = sweep.outcomes[i];
    rows[i]["field"] = o.field;
    rows[i]["message"] = o.message;
    rows[i]["nearest_critical"] = o.nearest_critical_label;
    rows[i]["operating_in_band"] = o.operating_in_band;
  }
  j["variants"] = rows;
  return j;
}

std::string sweep_text(const model::DesignSweep& sweep, units::UnitSystem system) {
  std::ostringstream os;
  os << sweep_ranking_table(sweep).to_text(system);
  const int failed = sweep.failed();
  os << "\n"
     << sweep.outcomes.size() << " variants, " << sweep.ranking.size() << " ranked by "
     << sweep.rank_by << ", " << failed << " failed; " << format_number(sweep.seconds, 3)
     << " s on " << sweep.threads << " thread" << (sweep.threads == 1 ? "" : "s");
  if (sweep.ranks > 1) os << " on each of " << sweep.ranks << " MPI ranks";
  os << "\n";
  for (const model::DesignOutcome& o : sweep.outcomes) {
    if (o.status == model::DesignStatus::kOk) continue;
    os << "  " << o.variant;
    if (sweep.ranks > 1) os << " (rank " << o.mpi_rank << ")";
    os << ": " << model::design_status_name(o.status) << ": "
       << (o.field.empty() ? "" : o.field + ": ") << o.message << "\n";
  }
  return os.str();
}

void write_sweep_hdf5(const model::DesignSweep& sweep, const std::filesystem::path& path) {
  const Table t = sweep_table(sweep);
  io::Hdf5Writer h5(path);
  h5.create_group("/variants");
  std::string names, statuses;
  for (const model::DesignOutcome& o : sweep.outcomes) {
    names += o.variant + "\n";
    statuses += std::string(model::design_status_name(o.status)) + "\n";
  }
  h5.attribute("/variants", "names", names);
  h5.attribute("/variants", "statuses", statuses);
  h5.attribute("/variants", "rank_by", sweep.rank_by);
  for (std::size_t c = 0; c < t.columns().size(); ++c) {
    if (t.rows().empty() || !std::holds_alternative<double>(t.rows()[0][c])) continue;
    const int s = h5.create_series("/variants/" + t.columns()[c].json_key, 0);
    for (const std::vector<Cell>& row : t.rows())
      h5.append(s, std::get<double>(row[c]));
  }
  h5.commit();
}

}  // namespace bhadyn::report
