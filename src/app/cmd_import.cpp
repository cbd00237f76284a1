// bhadyn import witsml FILE... -o CASE: a complete case from WITSML 1.4.1.1 objects (trajectory,
// tubular, wbGeometry, bhaRun), written atomically; prints what it mapped and what it skipped.

#include <iostream>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/witsml/witsml_import.hpp"
#include "commands.hpp"

namespace bhadyn::app {

namespace {

struct ImportOptions {
  std::vector<std::string> files;
  std::string output;
  std::string units = "oilfield";
};

int run_import_witsml(const ImportOptions& opts) {
  witsml::WitsmlData data;
  for (const std::string& file : opts.files) {
    witsml::read_witsml_document(io::read_file(file), file, data);
  }
  const std::string label = opts.files.size() == 1 ? opts.files.front() : "WITSML files";
  model::Study study;
  try {
    study = witsml::build_study(data, io::default_tool_library());
    study.units = opts.units == "si" ? units::UnitSystem::kSi : units::UnitSystem::kOilfield;
    model::validate(study);
  } catch (const InputError& e) {
    throw e.with_file(label);
  }
  io::save_study(study, opts.output);
  std::cout << "Mapped:\n";
  for (const std::string& m : data.mapped)
    std::cout << "  " << m << "\n";
  std::cout << "Skipped (not used by bhadyn):" << (data.skipped.empty() ? " none" : "") << "\n";
  for (const std::string& s : witsml::summarize_skipped(data.skipped))
    std::cout << "  " << s << "\n";
  for (const std::string& w : data.warnings)
    std::cerr << "warning: " << w << "\n";
  for (const std::string& w : model::warnings(study))
    std::cerr << "warning: " << w << "\n";
  std::cout << "Wrote " << opts.output << ": " << study.bha.components.size() << " BHA components, "
            << study.drill_string.sections.size() << " drill-string sections, "
            << study.wellbore.survey.size() << " survey stations, "
            << study.wellbore.hole_sections.size() << " hole sections\n";
  return kExitOk;
}

const Registrar registrar{Command{
    "import", "Build a case file from other formats (import witsml FILE... -o CASE)", 90,
    [](CLI::App& cmd) -> std::function<int()> {
      auto opts = std::make_shared<ImportOptions>();
      cmd.require_subcommand(1);
      CLI::App* w = cmd.add_subcommand("witsml",
                                       "WITSML 1.4.1.1 trajectory, tubular, "
                                       "wbGeometry and bhaRun objects");
      w->add_option("FILE", opts->files, "WITSML XML files (several objects per file allowed)")
          ->required();
      w->add_option("-o,--output", opts->output, "Case file to write (atomically)")->required();
      w->add_option("--units", opts->units, "Unit system of the written case: oilfield or si")
          ->check(CLI::IsMember({"oilfield", "si"}));
      return [opts] { return run_import_witsml(*opts); };
    }}};

}  // namespace

}  // namespace bhadyn::app
