// bhadyn report CASE [--analyses a,b,...] -o report.html|report.pdf: the case report (cover, BHA,
// hole, survey, then each analysis' tables, plots, warnings and verdict) as one self-contained
// HTML file or an A4 PDF. The content is publish::build_report (analyses through the study
// registry, plots through render's catalog); the writers are report/document.hpp.
// Exit codes: 0 written (also when an analysis failed: its section says so), 1 the file could not
// be written, 2 bad input (unknown analysis, unknown extension or --format).

#include <unistd.h>

#include <chrono>
#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/publish/report_builder.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct ReportCli {
  CommonOptions common;
  std::string output;
  std::string format;    // "" = from the extension
  std::string analyses;  // "" = the defaults
};

// The folder of the output must exist and be writable before minutes of analyses are spent.
void check_writable(const std::filesystem::path& output) {
  const std::filesystem::path dir =
      output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0) {
    throw io::WriteError("-o", "cannot write " + output.string() + ": folder " + dir.string() +
                                   " does not exist or is not writable");
  }
}

int run_report(const ReportCli& cli) {
  report::DocumentFormat format = report::DocumentFormat::kHtml;
  if (cli.format.empty()) {
    format = publish::report_format_from_path(cli.output, "-o");
  } else {
    format = cli.format == "pdf" ? report::DocumentFormat::kPdf : report::DocumentFormat::kHtml;
  }
  publish::ReportOptions options;
  if (!cli.analyses.empty())
    options.analyses = publish::parse_report_analyses(cli.analyses, "--analyses");
  check_writable(cli.output);
  const model::Study study = load_case(cli.common);
  options.system = display_units(cli.common, study);
  options.case_label = std::filesystem::path(cli.common.case_path).filename().string();
  options.case_bytes = io::read_file(cli.common.case_path);
  const auto start = std::chrono::steady_clock::now();
  const report::Document doc = publish::build_report(study, options);
  report::write_document(cli.output, doc, format);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int failed = 0;
  for (const report::Section& s : doc.sections) {
    for (const report::Block& b : s.blocks) {
      const auto* p = std::get_if<report::Paragraph>(&b);
      if (p != nullptr && p->style == report::Paragraph::Style::kError) {
        std::cerr << "warning: " << s.title << ": " << p->text << "\n";
        ++failed;
      }
    }
  }
  std::cout << "wrote " << cli.output << " (" << doc.sections.size() << " sections, "
            << (format == report::DocumentFormat::kPdf ? "PDF" : "HTML") << ", "
            << units::format_number(seconds, 3) << " s";
  if (failed > 0) std::cout << "; " << failed << " problem(s), see the report";
  std::cout << ")\n";
  return kExitOk;
}

const Registrar registrar{
    Command{"report", "Case report with every analysis' tables and plots as HTML or PDF", 85,
            [](CLI::App& cmd) -> std::function<int()> {
              auto cli = std::make_shared<ReportCli>();
              cmd.add_option("CASE", cli->common.case_path, "Case file (JSON)")->required();
              cmd.add_option("-o,--output", cli->output, "Report file: .html or .pdf")->required();
              cmd.add_option("--format", cli->format, "html or pdf (default: from the extension)")
                  ->check(CLI::IsMember({"html", "pdf"}));
              std::string names;
              for (const std::string& n : publish::report_analysis_names())
                names += (names.empty() ? "" : ",") + n;
              cmd.add_option(
                  "--analyses", cli->analyses,
                  "Comma-separated analyses, in order, of " + names +
                      " (default: critical-speeds,natfreq,buckling,snaking,lateral-map,statics)");
              cmd.add_option("--units", cli->common.units, "oilfield or si (default: the case's)")
                  ->check(CLI::IsMember({"oilfield", "si"}));
              return [cli] { return run_report(*cli); };
            }}};

}  // namespace

}  // namespace bhadyn::app
