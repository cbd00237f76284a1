#pragma once
// The fuzz property of the WITSML 1.4.1.1 reader and the case built from it (witsml layer), kept
// apart from fuzz_checks.hpp because it needs the witsml layer: used by fuzz_witsml.cpp and by
// RobustnessFuzzRegression.Witsml (tests/witsml/witsml_fuzz_regression_test.cpp).
// Bad input is an InputError with a message and the file name (fuzz_checks.hpp); a document the
// importer accepts gives a study that validates, saves, and loads back equal (the CLI's
// `import witsml` path).
#include <string>
#include <string_view>
#include <vector>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/io/case_file.hpp"
#include "bhadyn/witsml/witsml_import.hpp"
#include "fuzz_checks.hpp"

namespace bhadyn::fuzz {

// A document holds one kind of object; the seeds' trajectory, tubular and hole sections complete
// it so that the case building is fuzzed too.
inline const std::vector<std::string>& companions() {
  static const std::vector<std::string> docs = [] {
    std::vector<std::string> out;
    for (const char* f : {"trajectory.xml", "tubular.xml", "wbgeometry.xml"}) {
      out.push_back(io::read_file(std::string(BHADYN_SOURCE_DIR) + "/tests/data/witsml/" + f));
    }
    return out;
  }();
  return docs;
}

inline std::string check_witsml(std::string_view data) {
  return run_guarded(
      [&]() -> std::string {
        witsml::WitsmlData imported;
        witsml::read_witsml_document(data, kFuzzLabel, imported);
        if (imported.survey.empty())
          witsml::read_witsml_document(companions()[0], "seed", imported);
        if (imported.tubular.empty())
          witsml::read_witsml_document(companions()[1], "seed", imported);
        if (imported.holes.empty()) witsml::read_witsml_document(companions()[2], "seed", imported);
        model::Study study;
        try {
          study = witsml::build_study(imported, shipped_library());
          model::validate(study);
        } catch (const InputError& e) {
          throw e.with_file(kFuzzLabel);
        }
        std::string saved;
        try {
          saved = io::study_to_json(study).dump(2);
          const model::Study back =
              io::parse_study_text(saved, shipped_library(), case_base_dir(), "saved");
          if (!(back == study)) return "save -> load changed the imported study:\n" + saved;
        } catch (const std::exception& e) {
          return std::string("the saved case of an accepted import does not load: ") + e.what() +
                 "\n" + saved;
        }
        return "";
      },
      /*needs_file=*/true);
}

}  // namespace bhadyn::fuzz
