#include "bhadyn/publish/report_builder.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <sstream>

#include "bhadyn/model/error.hpp"
#include "bhadyn/model/format.hpp"
#include "bhadyn/model/trajectory.hpp"
#include "bhadyn/render/image.hpp"
#include "bhadyn/render/plot_catalog.hpp"
#include "bhadyn/report/study_report.hpp"
#include "report_sections.hpp"

#ifndef BHADYN_VERSION
#define BHADYN_VERSION "unknown"
#endif

namespace bhadyn::publish {

namespace {

using report::Block;
using report::Paragraph;
using units::Dimension;

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

const char* system_name(units::UnitSystem u) {
  return u == units::UnitSystem::kSi ? "SI" : "oilfield";
}

// The plot `name` drawn from results already computed (by analysis name) into a PNG block; a
// plot that cannot be drawn becomes an error paragraph.
Block plot_block(const std::string& name, const model::Study& study,
                 const std::vector<std::pair<std::string, const study::Result*>>& computed,
                 const ReportOptions& options) {
  const render::PlotEntry* entry = render::find_plot(name);
  if (entry == nullptr || !entry->unavailable.empty()) {
    return Paragraph{"Plot '" + name + "' is not available in this build.",
                     Paragraph::Style::kError};
  }
  try {
    std::vector<study::Result> results;
    for (const study::Request& q : render::plot_requests(*entry, study)) {
      const auto it = std::find_if(computed.begin(), computed.end(),
                                   [&](const auto& c) { return c.first == q.analysis; });
      BHADYN_ASSERT(it != computed.end(), "report plot '" << name << "' needs " << q.analysis);
      results.push_back(*it->second);
    }
    const std::vector<render::PlotSpec> panels =
        render::draw_results(*entry, study, results, options.system);
    const render::Image image =
        render::render_panels(panels, options.plot_width, options.plot_height);
    return report::ImageBlock{entry->description, render::encode_png(image), image.width,
                              image.height};
  } catch (const std::exception& e) {
    return Paragraph{"Plot '" + name + "' could not be drawn: " + e.what(),
                     Paragraph::Style::kError};
  }
}

// A study plot (bha, well): no analyses.
Block study_plot_block(const std::string& name, const model::Study& study,
                       const ReportOptions& options) {
  return plot_block(name, study, {}, options);
}

std::string status_line(const study::Result& r) {
  std::ostringstream os;
  os << "Status: " << status_name(r.report.status);
  if (!r.report.message.empty() && r.report.message != status_name(r.report.status))
    os << " - " << r.report.message;
  if (!r.report.ok() && r.report.last_residual > 0.0)
    os << " (last residual " << units::format_number(r.report.last_residual, 3) << ")";
  return os.str();
}

void add_cover(report::Document& doc, const model::Study& study, const ReportOptions& options) {
  doc.title = "Drillstring dynamics report";
  doc.subtitle = study.name.empty() ? options.case_label : study.name;
  double length = 0.0;  // [m]
  for (const model::Component& c : study.bha.components)
    length += c.length;
  std::ostringstream bha;
  bha << (study.bha.name.empty() ? std::string("BHA") : study.bha.name) << ": "
      << study.bha.components.size() << " components, "
      << units::format_quantity(length, Dimension::kLength, options.system);
  if (!study.bha.components.empty()) {
    bha << ", bit " << study.bha.components.front().name << " "
        << units::format_diameter(study.bha.components.front().od, options.system);
  }
  std::ostringstream hole;
  for (const model::HoleSection& h : study.wellbore.hole_sections) {
    if (hole.tellp() > 0) hole << "; ";
    hole << (h.name.empty() ? std::string("section") : h.name) << " "
         << units::format_diameter(h.diameter, options.system) << " from "
         << units::format_quantity(h.md_top, Dimension::kLength, options.system,
                                   units::Flavour::kDepth)
         << " to "
         << units::format_quantity(h.md_bottom, Dimension::kLength, options.system,
                                   units::Flavour::kDepth);
  }
  doc.cover = {
      {"Case", study.name.empty() ? std::string("(unnamed)") : study.name},
      {"Description", study.description.empty() ? std::string("-") : study.description},
      {"Case file", options.case_label},
      {"Case file SHA-256", report::sha256_hex(options.case_bytes)},
      {"BHA", bha.str()},
      {"Hole", hole.str().empty() ? std::string("-") : hole.str()},
      {"Bit depth", units::format_quantity(model::bit_depth(study), Dimension::kLength,
                                           options.system, units::Flavour::kDepth)},
      {"Units", system_name(options.system)},
      {"Date", options.date.empty() ? utc_now() : options.date},
      {"Software", std::string("bhadyn ") + BHADYN_VERSION},
  };
  doc.footer = std::string("bhadyn ") + BHADYN_VERSION + " - " + options.case_label;
}

report::Section case_section(const model::Study& study, const ReportOptions& options) {
  report::Section s{"Case, warnings and units", {}, true};
  const std::vector<std::string> warnings = model::warnings(study);
  if (warnings.empty()) s.blocks.push_back(Paragraph{"No case warnings.", Paragraph::Style::kNote});
  for (const std::string& w : warnings)
    s.blocks.push_back(Paragraph{"Warning: " + w, Paragraph::Style::kWarning});
  report::TableBlock units_table;
  units_table.title = std::string("Units used (") + system_name(options.system) + ")";
  units_table.header = {"Quantity", "Unit"};
  units_table.numeric = {false, false};
  const std::pair<const char*, const units::UnitDef*> rows[] = {
      {"Depth", &units::default_unit(Dimension::kLength, options.system, units::Flavour::kDepth)},
      {"Length", &units::default_unit(Dimension::kLength, options.system)},
      {"Diameter",
       &units::default_unit(Dimension::kLength, options.system, units::Flavour::kDiameter)},
      {"Force", &units::default_unit(Dimension::kForce, options.system)},
      {"Moment", &units::default_unit(Dimension::kMoment, options.system)},
      {"Weight per length", &units::default_unit(Dimension::kMassPerLength, options.system)},
      {"Angle", &units::default_unit(Dimension::kAngle, options.system)},
      {"Dogleg severity", &units::default_unit(Dimension::kCurvature, options.system)},
      {"Pressure, stress", &units::default_unit(Dimension::kPressure, options.system)},
      {"Density", &units::default_unit(Dimension::kDensity, options.system)},
  };
  for (const auto& [what, unit] : rows)
    units_table.rows.push_back({what, std::string(unit->name)});
  units_table.rows.push_back({"Rotary speed", "rpm"});
  units_table.rows.push_back({"Frequency", "Hz"});
  s.blocks.push_back(units_table);
  return s;
}

report::Section bha_section(const model::Study& study, const ReportOptions& options) {
  report::Section s{"BHA", {}, true};
  s.blocks.push_back(report::table_block(report::bha_table(study), options.system));
  s.blocks.push_back(study_plot_block("bha", study, options));
  s.blocks.push_back(report::table_block(report::hole_table(study), options.system));
  return s;
}

report::Section well_section(const model::Study& study, const ReportOptions& options) {
  report::Section s{"Survey and trajectory", {}, true};
  s.blocks.push_back(
      report::Preformatted{report::to_text(report::trajectory_summary(study), options.system)});
  s.blocks.push_back(study_plot_block("well", study, options));
  const model::Trajectory trajectory(study.wellbore.survey);
  s.blocks.push_back(report::table_block(report::survey_table(trajectory), options.system));
  return s;
}

report::Section analysis_section(const SectionSpec& spec, const model::Study& study,
                                 const ReportOptions& options, study::Progress& progress) {
  const study::Analysis* a = study::find_analysis(spec.analyses.front());
  report::Section s{a != nullptr ? a->title : spec.name, {}, true};
  std::vector<study::Result> results;
  try {
    for (const std::string& name : spec.analyses) {
      if (results.empty() && spec.options) {
        results.push_back(study::run(name, study, spec.options(study), progress));
      } else {
        results.push_back(study::run(name, study, progress));
      }
      if (results.back().cancelled) {
        s.blocks.push_back(Paragraph{"Cancelled before this analysis finished: no results.",
                                     Paragraph::Style::kError});
        return s;
      }
    }
  } catch (const std::exception& e) {
    s.blocks.push_back(
        Paragraph{"Status: not run - " + std::string(e.what()), Paragraph::Style::kError});
    return s;
  }
  bool all_ok = true;
  for (const study::Result& r : results) {
    s.blocks.push_back(
        Paragraph{status_line(r), r.ok() ? Paragraph::Style::kNote : Paragraph::Style::kError});
    all_ok = all_ok && r.ok();
  }
  if (!all_ok) {
    s.blocks.push_back(
        Paragraph{"The analysis failed: no tables or plots.", Paragraph::Style::kError});
    return s;
  }
  try {
    spec.blocks(study, results, options.system, s.blocks);
  } catch (const std::exception& e) {
    s.blocks.push_back(Paragraph{"Tables could not be written: " + std::string(e.what()),
                                 Paragraph::Style::kError});
  }
  std::vector<std::pair<std::string, const study::Result*>> computed;
  for (std::size_t i = 0; i < results.size(); ++i)
    computed.emplace_back(spec.analyses[i], &results[i]);
  for (const std::string& plot : spec.plots)
    s.blocks.push_back(plot_block(plot, study, computed, options));
  return s;
}

}  // namespace

const std::vector<std::string>& report_analysis_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const SectionSpec& s : section_specs())
      out.push_back(s.name);
    return out;
  }();
  return names;
}

std::vector<std::string> default_report_analyses() {
  return {"critical-speeds", "natfreq", "buckling", "snaking", "lateral-map", "statics"};
}

std::vector<std::string> parse_report_analyses(const std::string& list, const std::string& field) {
  std::vector<std::string> out;
  std::string known;
  for (const std::string& n : report_analysis_names())
    known += (known.empty() ? "" : ", ") + n;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) continue;
    if (find_section_spec(item) == nullptr) {
      throw InputError(field, "unknown analysis '" + item + "': expected one of " + known);
    }
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw InputError(field, "no analysis given: expected one of " + known);
  return out;
}

report::DocumentFormat report_format_from_path(const std::string& path, const std::string& field) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".html" || ext == ".htm") return report::DocumentFormat::kHtml;
  if (ext == ".pdf") return report::DocumentFormat::kPdf;
  throw InputError(field, "cannot tell the report format from '" + path +
                              "': expected a .html or .pdf file (or --format html|pdf)");
}

report::Document build_report(const model::Study& study, const ReportOptions& options,
                              study::Progress* progress) {
  study::Progress own;
  study::Progress& p = progress != nullptr ? *progress : own;
  const std::vector<std::string> names =
      options.analyses.empty() ? default_report_analyses() : options.analyses;
  for (const std::string& n : names) {
    if (find_section_spec(n) == nullptr) parse_report_analyses(n, "analyses");  // throws
  }
  report::Document doc;
  add_cover(doc, study, options);
  doc.sections.push_back(case_section(study, options));
  doc.sections.push_back(bha_section(study, options));
  doc.sections.push_back(well_section(study, options));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double n = static_cast<double>(names.size());
    p.set_range(static_cast<double>(i) / n, static_cast<double>(i + 1) / n);
    if (p.cancelled()) {
      doc.sections.push_back(report::Section{
          names[i],
          {Paragraph{"Cancelled before this analysis ran: no results.", Paragraph::Style::kError}},
          true});
      continue;
    }
    doc.sections.push_back(analysis_section(*find_section_spec(names[i]), study, options, p));
  }
  p.set_range(0.0, 1.0);
  p.set(1.0, "report built");
  return doc;
}

}  // namespace bhadyn::publish
