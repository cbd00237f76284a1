#include "bhadyn/report/torque_drag_report.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "bhadyn/model/status.hpp"

namespace bhadyn::report {

namespace {

using units::Dimension;
using units::Flavour;

Column col(std::string title, std::string key, Dimension d, Flavour f = Flavour::kDefault) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  c.dimension = d;
  c.flavour = f;
  return c;
}

Column text_col(std::string title, std::string key) {
  Column c;
  c.title = std::move(title);
  c.json_key = std::move(key);
  return c;
}

const char* friction_key(pro::FrictionMode f) {
  switch (f) {
    case pro::FrictionMode::kNone:
      return "none";
    case pro::FrictionMode::kHoisting:
      return "hoisting";
    case pro::FrictionMode::kLowering:
      return "lowering";
    case pro::FrictionMode::kRotating:
      return "rotating";
  }
  return "?";
}

std::string snake(std::string s) {
  for (char& c : s) {
    if (c == ' ' || c == '-') c = '_';
  }
  return s;
}

}  // namespace

Table torque_drag_table(const pro::TorqueDragResult& r) {
  Table t("Torque and drag at the model top (stiff string, wall friction of each hole section)");
  t.add_column(text_col("Operation", "operation"))
      .add_column(col("WOB", "wob_n", Dimension::kForce))
      .add_column(col("Hook load", "hook_load_n", Dimension::kForce))
      .add_column(col("Surface torque", "surface_torque_nm", Dimension::kMoment))
      .add_column(col("Max wall force", "max_wall_force_n", Dimension::kForce))
      .add_column(col("at MD", "max_wall_force_md_m", Dimension::kLength, Flavour::kDepth))
      .add_column(count_column("Contact nodes", "contact_nodes"))
      .add_column(count_column("Newton it.", "newton_iterations"))
      .add_column(text_col("Status", "status"));
  for (const pro::TorqueDragOperation& o : r.operations) {
    const std::string name = pro::operation_name(o.operation);
    if (!o.report.ok()) {
      t.add_row({name, o.wob, std::string("-"), std::string("-"), std::string("-"),
                 std::string("-"), std::string("-"), static_cast<double>(o.newton_iterations),
                 std::string(status_name(o.report.status))});
      continue;
    }
    t.add_row({name, o.wob, o.hook_load, o.surface_torque, o.max_contact_force, o.max_contact_md,
               static_cast<double>(o.contact_nodes), static_cast<double>(o.newton_iterations),
               std::string(status_name(o.report.status))});
  }
  return t;
}

std::string torque_drag_summary(const pro::TorqueDragResult& r, units::UnitSystem system) {
  std::ostringstream os;
  const auto force = [system](double n) {
    return format_quantity(n, Dimension::kForce, system, Flavour::kDefault, 4);
  };
  const auto depth = [system](double m) {
    return format_quantity(m, Dimension::kLength, system, Flavour::kDepth, 5);
  };
  os << "torque and drag: " << status_name(r.report.status);
  if (!r.report.ok()) {
    os << ": " << r.report.message;
    return os.str();
  }
  os << ", loads at "
     << (r.model_top_md <= 0.5 ? std::string("surface")
                               : "the model top, MD " + depth(r.model_top_md))
     << ", bit at MD " << depth(r.bit_md);
  const pro::TorqueDragOperation* rot = r.find(pro::DrillingOperation::kRotatingOffBottom);
  const pro::TorqueDragOperation* up = r.find(pro::DrillingOperation::kPickUp);
  const pro::TorqueDragOperation* down = r.find(pro::DrillingOperation::kSlackOff);
  const pro::TorqueDragOperation* drill = r.find(pro::DrillingOperation::kRotatingOnBottom);
  if (rot && up && down && drill) {
    os << "\nRotating weight " << force(rot->hook_load) << "; pick-up " << force(up->hook_load)
       << " (drag " << force(up->hook_load - rot->hook_load) << "); slack-off "
       << force(down->hook_load) << " (drag " << force(rot->hook_load - down->hook_load)
       << ").\nSurface torque off bottom "
       << format_quantity(rot->surface_torque, Dimension::kMoment, system, Flavour::kDefault, 4)
       << ", drilling at WOB " << force(drill->wob) << ": "
       << format_quantity(drill->surface_torque, Dimension::kMoment, system, Flavour::kDefault, 4)
       << "; hook load drilling " << force(drill->hook_load) << ".";
  }
  return os.str();
}

nlohmann::json torque_drag_json(const pro::TorqueDragResult& r) {
  nlohmann::json j;
  j["status"] = status_name(r.report.status);
  j["message"] = r.report.message;
  j["last_residual_n"] = r.report.last_residual;
  j["elapsed_s"] = r.report.elapsed_seconds;
  j["model_top_md_m"] = r.model_top_md;
  j["bit_md_m"] = r.bit_md;
  nlohmann::json ops = nlohmann::json::array();
  for (const pro::TorqueDragOperation& o : r.operations) {
    nlohmann::json e;
    e["operation"] = snake(pro::operation_name(o.operation));
    e["friction"] = friction_key(o.friction);
    e["wob_n"] = o.wob;
    e["torque_on_bit_nm"] = o.torque_on_bit;
    e["status"] = status_name(o.report.status);
    e["message"] = o.report.message;
    e["newton_iterations"] = o.newton_iterations;
    if (o.report.ok()) {  // never numbers that look valid
      e["hook_load_n"] = o.hook_load;
      e["surface_torque_nm"] = o.surface_torque;
      e["max_wall_force_n"] = o.max_contact_force;
      e["max_wall_force_md_m"] = o.max_contact_md;
      e["contact_nodes"] = o.contact_nodes;
    }
    ops.push_back(std::move(e));
  }
  j["operations"] = ops;
  return j;
}

}  // namespace bhadyn::report
