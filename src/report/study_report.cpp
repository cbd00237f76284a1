#include "bhadyn/report/study_report.hpp"

#include <sstream>

#include "bhadyn/model/bha.hpp"
#include "bhadyn/model/section.hpp"

namespace bhadyn::report {

namespace {
using D = units::Dimension;
using F = units::Flavour;
}  // namespace

Table bha_table(const model::Study& study) {
  Table t("BHA and drill string, bit first");
  t.add_column(count_column("#", "number"))
      .add_column({"Type", "type", D::kDimensionless, F::kDefault, 4, "", false})
      .add_column({"Name", "name", D::kDimensionless, F::kDefault, 4, "", false})
      .add_column({"Bottom from bit", "bottom_from_bit_m", D::kLength, F::kDefault, 5, "", false})
      .add_column({"Length", "length_m", D::kLength, F::kDefault, 5, "", false})
      .add_column({"OD", "od_m", D::kLength, F::kDiameter, 5, "", false})
      .add_column({"ID", "id_m", D::kLength, F::kDiameter, 5, "", false})
      .add_column({"Max OD", "max_od_m", D::kLength, F::kDiameter, 5, "", false})
      .add_column(
          {"Weight", "mass_per_length_kg_per_m", D::kMassPerLength, F::kDefault, 4, "", false})
      .add_column({"Cum. buoyed weight", "cumulative_buoyed_weight_n", D::kForce, F::kDefault, 4,
                   "", false});
  const model::StringLayout layout =
      model::layout_string(study.bha, study.drill_string, model::bit_depth(study));
  double cumulative = 0.0;
  int pipe_number = 0;
  for (const model::PlacedComponent& p : layout.placed) {
    const model::Component& c = *p.component;
    const model::SectionProperties s = model::section_properties(c, study.fluid.density);
    cumulative += s.buoyed_weight * c.length;
    const std::string number =
        p.in_bha ? std::to_string(p.index + 1) : "DS" + std::to_string(++pipe_number);
    t.add_row({number, std::string(model::component_type_name(c.type)), c.name, p.bottom, c.length,
               c.od, c.id, c.max_od(), s.mass_per_length, cumulative});
  }
  return t;
}

Table hole_table(const model::Study& study) {
  Table t("Hole sections");
  t.add_column({"Name", "name", D::kDimensionless, F::kDefault, 4, "", false})
      .add_column({"From MD", "md_top_m", D::kLength, F::kDepth, 6, "", false})
      .add_column({"To MD", "md_bottom_m", D::kLength, F::kDepth, 6, "", false})
      .add_column({"Diameter", "diameter_m", D::kLength, F::kDiameter, 5, "", false})
      .add_column({"Cased", "cased", D::kDimensionless, F::kDefault, 4, "", false})
      .add_column({"Friction", "friction_factor", D::kDimensionless, F::kDefault, 3, "", false});
  for (const model::HoleSection& h : study.wellbore.hole_sections) {
    t.add_row({h.name, h.md_top, h.md_bottom, h.diameter, std::string(h.cased ? "yes" : "no"),
               h.friction_factor});
  }
  return t;
}

Table survey_table(const model::Trajectory& trajectory) {
  Table t("Survey, minimum curvature");
  t.add_column({"MD", "md_m", D::kLength, F::kDepth, 7, "", false})
      .add_column({"Inc", "inc_rad", D::kAngle, F::kDefault, 5, "", false})
      .add_column({"Azi", "azi_rad", D::kAngle, F::kDefault, 5, "", false})
      .add_column({"TVD", "tvd_m", D::kLength, F::kDepth, 7, "", false})
      .add_column({"North", "north_m", D::kLength, F::kDepth, 6, "", false})
      .add_column({"East", "east_m", D::kLength, F::kDepth, 6, "", false})
      .add_column({"DLS", "dls_rad_per_m", D::kCurvature, F::kDefault, 4, "", false});
  for (const model::TrajectoryStation& s : trajectory.stations()) {
    t.add_row({s.station.md, s.station.inclination, s.station.azimuth, s.position.z(),
               s.position.x(), s.position.y(), s.dls});
  }
  return t;
}

nlohmann::json survey_json(const model::Trajectory& trajectory) {
  nlohmann::json stations = nlohmann::json::array();
  for (const model::TrajectoryStation& s : trajectory.stations()) {
    nlohmann::json row;
    row["md_m"] = s.station.md;
    row["inc_deg"] = s.station.inclination / units::kDegree;
    row["azi_deg"] = s.station.azimuth / units::kDegree;
    row["tvd_m"] = s.position.z();
    row["north_m"] = s.position.x();
    row["east_m"] = s.position.y();
    row["dls_deg_per_30m"] = s.dls / units::kDegreePer30Meters;
    stations.push_back(std::move(row));
  }
  return {{"stations", stations}};
}

TrajectorySummary trajectory_summary(const model::Study& study) {
  TrajectorySummary out;
  const model::Trajectory trajectory(study.wellbore.survey);
  out.station_count = static_cast<int>(trajectory.stations().size());
  out.md_begin = trajectory.md_begin();
  out.md_end = trajectory.md_end();
  out.bit_depth = model::bit_depth(study);
  const model::TrajectoryPoint bit = trajectory.at(out.bit_depth);
  out.tvd_at_bit = bit.position.z();
  out.inclination_at_bit = bit.inclination;
  for (const model::TrajectoryStation& s : trajectory.stations()) {
    if (s.dls > out.max_dls) {
      out.max_dls = s.dls;
      out.max_dls_md = s.station.md;
    }
  }
  return out;
}

std::string to_text(const TrajectorySummary& s, units::UnitSystem system) {
  std::ostringstream os;
  os << "Trajectory (minimum curvature)\n"
     << "  stations:           " << s.station_count << ", MD "
     << format_quantity(s.md_begin, D::kLength, system, F::kDepth) << " to "
     << format_quantity(s.md_end, D::kLength, system, F::kDepth) << "\n"
     << "  bit depth (MD):     " << format_quantity(s.bit_depth, D::kLength, system, F::kDepth)
     << "\n"
     << "  TVD at bit:         " << format_quantity(s.tvd_at_bit, D::kLength, system, F::kDepth)
     << "\n"
     << "  inclination at bit: " << format_quantity(s.inclination_at_bit, D::kAngle, system) << "\n"
     << "  max DLS:            " << format_quantity(s.max_dls, D::kCurvature, system);
  if (s.max_dls > 0.0) {
    os << " (interval ending at MD " << format_quantity(s.max_dls_md, D::kLength, system, F::kDepth)
       << ")";
  }
  os << "\n";
  return os.str();
}

nlohmann::json to_json(const TrajectorySummary& s) {
  return {{"station_count", s.station_count},
          {"md_begin_m", s.md_begin},
          {"md_end_m", s.md_end},
          {"bit_depth_m", s.bit_depth},
          {"tvd_at_bit_m", s.tvd_at_bit},
          {"inclination_at_bit_deg", s.inclination_at_bit / units::kDegree},
          {"max_dls_deg_per_30m", s.max_dls / units::kDegreePer30Meters},
          {"max_dls_md_m", s.max_dls_md}};
}

}  // namespace bhadyn::report
