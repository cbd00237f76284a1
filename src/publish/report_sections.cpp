#include "report_sections.hpp"

#include <sstream>

#include "bhadyn/model/format.hpp"
#include "bhadyn/report/analytic_report.hpp"
#include "bhadyn/report/basic_report.hpp"
#include "bhadyn/report/forced_report.hpp"
#include "bhadyn/report/pro_report.hpp"

namespace bhadyn::publish {

namespace {

using report::Block;
using report::Paragraph;
using report::Preformatted;
using report::table_block;
using Results = std::vector<study::Result>;
using units::UnitSystem;

Paragraph note(std::string text) {
  return Paragraph{std::move(text), Paragraph::Style::kNote};
}
Paragraph verdict(std::string text) {
  return Paragraph{std::move(text), Paragraph::Style::kVerdict};
}
Paragraph body(std::string text) {
  return Paragraph{std::move(text), Paragraph::Style::kBody};
}

// Text of the terminal command without its trailing blank lines.
Preformatted pre(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  return Preformatted{std::move(text)};
}

void critical_speed_blocks(const model::Study&, const Results& r, UnitSystem u,
                           std::vector<Block>& out) {
  const auto& c = r[0].get<basic::CriticalSpeedResult>();
  const basic::ModalResult& m = c.modal;
  std::ostringstream model;
  model << "Straight-hole model: "
        << units::format_quantity(m.model_length, units::Dimension::kLength, u) << ", "
        << m.element_count << " elements, " << m.free_dof_count << " free DOFs, WOB "
        << units::format_quantity(m.wob, units::Dimension::kForce, u) << ".";
  out.push_back(body(model.str()));
  for (const std::string& n : m.notes)
    out.push_back(note("Note: " + n));
  out.push_back(table_block(report::mode_table(m), u));
  if (c.motor_rpm > 0.0) {
    out.push_back(body("Mud motor: " + units::format_number(c.motor_rpm, 4) + " rpm, " +
                       std::to_string(c.motor_lobes) +
                       " rotor lobes; the bit turns at string + motor speed."));
  }
  out.push_back(table_block(report::critical_speed_table(c), u));
  std::string bands = "Avoid bands (rpm):";
  if (c.avoid_bands_rpm.empty()) bands += " none below the rpm limit";
  for (const auto& [lo, hi] : c.avoid_bands_rpm)
    bands += " [" + units::format_number(lo, 4) + ", " + units::format_number(hi, 4) + "]";
  out.push_back(body(bands));
  out.push_back(note(report::coverage_text(c)));
  out.push_back(verdict(report::operating_verdict_text(c)));
}

void lateral_map_blocks(const model::Study&, const Results& r, UnitSystem u,
                        std::vector<Block>& out) {
  out.push_back(pre(report::lateral_map_text(r[0].get<basic::LateralMapResult>(), u)));
}

void natfreq_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  const auto& n = r[0].get<analytic::NatfreqResult>();
  out.push_back(body("Model: exact wave-equation transfer matrices per section, " + n.damping +
                     " (critical-speed peaks are unbounded); mud: " + n.mud_model + "."));
  out.push_back(table_block(report::natfreq_sections_table(n), u));
  out.push_back(table_block(report::natfreq_modes_table(n.axial, "axial"), u));
  out.push_back(table_block(report::natfreq_modes_table(n.torsional, "torsional"), u));
  out.push_back(table_block(report::critical_speeds_table(n), u));
  out.push_back(note(n.report.message));
}

void buckling_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  const auto& b = r[0].get<analytic::BucklingResult>();
  out.push_back(body(std::string("Axial force: soft string, WOB minus buoyed weight along the "
                                 "trajectory, no friction. Helical: ") +
                     analytic::helical_criterion_name(b.helical) +
                     "; vertical hole: K = " + units::format_number(b.vertical_coefficient, 4) +
                     " (" + analytic::vertical_condition_name(b.vertical) + ")."));
  out.push_back(table_block(report::buckling_table(b), u));
  out.push_back(verdict(b.report.message));
  if (r.size() > 1) out.push_back(pre(report::buckling_text(r[1].get<basic::BucklingResult>(), u)));
}

void fe_buckling_blocks(const model::Study&, const Results& r, UnitSystem u,
                        std::vector<Block>& out) {
  out.push_back(pre(report::buckling_text(r[0].get<basic::BucklingResult>(), u)));
}

void snaking_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  const auto& s = r[0].get<analytic::SnakingResult>();
  out.push_back(body(std::string("f_min = 1/(2 pi) sqrt(q/(r mu) - F^2/(4 EI mu)); 0 at the "
                                 "Paslay-Bogy load. Mass per length: ") +
                     analytic::snaking_mass_name(s.mass) + "."));
  out.push_back(table_block(report::snaking_table(s), u));
  out.push_back(verdict(s.report.message));
}

void statics_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  const auto& s = r[0].get<pro::StaticsResult>();
  out.push_back(pre(report::statics_summary(s, u)));
  out.push_back(table_block(report::statics_bit_table(s), u));
  out.push_back(table_block(report::statics_contact_table(s), u));
  out.push_back(table_block(report::statics_node_table(s), u));
}

void modal_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  const auto& m = r[0].get<pro::ModalResult>();
  out.push_back(pre(report::statics_summary(m.statics, u)));
  out.push_back(pre(report::modal_summary(m)));
  out.push_back(table_block(report::modal_mode_table(m), u));
  out.push_back(table_block(report::modal_critical_speed_table(m), u));
}

void forced_blocks(const model::Study&, const Results& r, UnitSystem u, std::vector<Block>& out) {
  out.push_back(pre(report::forced_text(r[0].get<pro::ForcedResult>(), u)));
}

void forced_map_blocks(const model::Study&, const Results& r, UnitSystem u,
                       std::vector<Block>& out) {
  out.push_back(pre(report::forced_map_text(r[0].get<pro::ForcedMap>(), u)));
}

std::vector<SectionSpec> make_specs() {
  return {
      {"critical-speeds",
       {"critical-speeds"},
       {"critical-speeds", "mode-shapes"},
       critical_speed_blocks},
      {"natfreq", {"natfreq"}, {"natfreq"}, natfreq_blocks},
      {"buckling", {"buckling", "fe-buckling"}, {"buckling"}, buckling_blocks},
      {"fe-buckling", {"fe-buckling"}, {}, fe_buckling_blocks},
      {"snaking", {"snaking"}, {"snaking"}, snaking_blocks},
      {"lateral-map", {"lateral-map"}, {"lateral-map"}, lateral_map_blocks},
      {"statics", {"statics"}, {"bending-moment"}, statics_blocks},
      {"modal", {"modal"}, {"statics-modes"}, modal_blocks},
      {"forced",
       {"forced"},
       {"resonance-curve"},
       forced_blocks,
       [](const model::Study& s) -> study::Options {
         // The resonance table, the verdict and the peak; the profile of every rpm point (pages
         // of numbers) stays in `bhadyn forced --json`.
         pro::ForcedOptions o = pro::ForcedOptions::from_study(s);
         o.keep_profiles = false;
         return o;
       }},
      {"forced-map", {"forced-map"}, {"forced-map"}, forced_map_blocks},
  };
}

}  // namespace

const std::vector<SectionSpec>& section_specs() {
  static const std::vector<SectionSpec> specs = make_specs();
  return specs;
}

const SectionSpec* find_section_spec(const std::string& name) {
  for (const SectionSpec& s : section_specs())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace bhadyn::publish
