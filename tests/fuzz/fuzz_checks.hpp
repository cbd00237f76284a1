#pragma once
// The properties every fuzz target checks, shared by the libFuzzer entry points
// (tests/fuzz/fuzz_*.cpp) and by the regression test that replays tests/data/fuzz/<target>/*
// (tests/io/robustness_fuzz_regression_test.cpp), so that a saved crash input is judged by exactly
// the rule that found it.
//
// The rule (docs/reliability.md): any input ends either in a result or in bhadyn::InputError that
// names where the problem is (the file label, and a field path or a line/column); a result must be
// usable: finite numbers, and (case files) a save -> load round trip that gives back the same
// study. Any other exception, an AssertionError (a bhadyn bug), a crash, a leak, a hang or a
// sanitizer report is a failure. Each check returns "" on success, else what went wrong.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/io/quantity.hpp"
#include "bhadyn/io/study_file.hpp"
#include "bhadyn/io/survey_csv.hpp"
#include "bhadyn/io/time_series_csv.hpp"
#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/model/units.hpp"

namespace bhadyn::fuzz {

inline constexpr const char* kFuzzLabel = "fuzz-input";

// The shipped tool library, loaded once, so that "ref" entries of fuzzed case files resolve.
inline const io::ToolLibrary& shipped_library() {
  static const io::ToolLibrary lib =
      io::ToolLibrary::load_directory(std::filesystem::path(BHADYN_SOURCE_DIR) / "tool_library");
  return lib;
}

// Survey {"file": "..."} references resolve next to the examples (where a survey CSV ships).
inline std::filesystem::path case_base_dir() {
  return std::filesystem::path(BHADYN_SOURCE_DIR) / "examples";
}

// An InputError from a document parser must name its file (the fuzz label, or the survey CSV a
// case file refers to) and say what is wrong; the field path is checked where the parser is given
// one (quantities) and by the unit tests of each error path.
inline std::string judge_input_error(const InputError& e, bool needs_file) {
  if (e.message().empty()) return std::string("InputError with an empty message: ") + e.what();
  if (needs_file && e.file().empty()) {
    return std::string("InputError without a file name: ") + e.what();
  }
  return "";
}

// Runs `body`; converts every exception into the verdict of the rule above.
template <class Body>
std::string run_guarded(Body&& body, bool needs_file) {
  try {
    return body();
  } catch (const InputError& e) {
    return judge_input_error(e, needs_file);
  } catch (const AssertionError& e) {
    return std::string("AssertionError (a bhadyn bug): ") + e.what();
  } catch (const std::exception& e) {
    return std::string("unexpected exception (not InputError): ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }
}

// Case file: parse; on success save (study_to_json) and parse the saved text again: it must load
// and compare equal (no data lost). Exceptions from the second parse are failures, not input
// errors: a study bhadyn accepted must save into a file it accepts.
inline std::string check_case_file(std::string_view data) {
  return run_guarded(
      [&]() -> std::string {
        const std::string text(data);
        const model::Study study =
            io::parse_study_text(text, shipped_library(), case_base_dir(), kFuzzLabel);
        std::string saved;
        try {
          saved = io::study_to_json(study).dump(2);
        } catch (const std::exception& e) {
          return std::string("saving an accepted study failed: ") + e.what();
        }
        try {
          const model::Study back =
              io::parse_study_text(saved, shipped_library(), case_base_dir(), "saved");
          if (!(back == study)) return "save -> load changed the study:\n" + saved;
        } catch (const std::exception& e) {
          return std::string("the saved file of an accepted study does not load: ") + e.what() +
                 "\n" + saved;
        }
        return "";
      },
      /*needs_file=*/true);
}

// Unit strings: the first three bytes pick the dimension, the unit system and the flavour, the
// rest is the text. A parsed value must be finite, and format -> parse must give it back exactly.
inline std::string check_quantity(std::string_view data) {
  constexpr int kDimensions = static_cast<int>(units::Dimension::kSecondMoment) + 1;
  constexpr int kFlavours = static_cast<int>(units::Flavour::kSmallLength) + 1;
  if (data.size() < 3) return "";
  const auto dimension =
      static_cast<units::Dimension>(static_cast<unsigned char>(data[0]) % kDimensions);
  const units::UnitSystem system =
      (data[1] & 1) != 0 ? units::UnitSystem::kSi : units::UnitSystem::kOilfield;
  const auto flavour = static_cast<units::Flavour>(static_cast<unsigned char>(data[2]) % kFlavours);
  const std::string_view text = data.substr(3);
  return run_guarded(
      [&]() -> std::string {
        const std::string field = "fuzz.value";
        double value = 0.0;
        try {
          value = io::parse_quantity_string(text, dimension, system, flavour, field);
        } catch (const InputError& e) {
          if (e.field() != field)
            return "InputError without the field path: " + std::string(e.what());
          throw;
        }
        if (!std::isfinite(value)) return "parse_quantity_string returned a non-finite value";
        const std::string formatted = io::format_quantity(value, dimension, system, flavour);
        const double back = io::parse_quantity_string(formatted, dimension, system, flavour, field);
        if (back != value) {
          return "format -> parse changed the value: \"" + formatted + "\"";
        }
        return "";
      },
      /*needs_file=*/false);
}

// Survey CSV: the first byte picks the default unit system (odd: SI); a result must have finite,
// strictly increasing MD and inclinations within 0..180 deg.
inline std::string check_survey_csv(std::string_view data) {
  if (data.empty()) return "";
  const units::UnitSystem system =
      (data[0] & 1) != 0 ? units::UnitSystem::kSi : units::UnitSystem::kOilfield;
  return run_guarded(
      [&]() -> std::string {
        const std::vector<model::SurveyStation> stations =
            io::parse_survey_csv(data.substr(1), kFuzzLabel, system);
        if (stations.empty()) return "an empty survey was accepted";
        for (std::size_t i = 0; i < stations.size(); ++i) {
          const model::SurveyStation& s = stations[i];
          if (!std::isfinite(s.md) || !std::isfinite(s.inclination) || !std::isfinite(s.azimuth)) {
            return "non-finite station " + std::to_string(i);
          }
          if (s.inclination < 0.0 || s.inclination > units::kPi + 1e-12) {
            return "inclination out of range at station " + std::to_string(i);
          }
          if (i > 0 && !(s.md > stations[i - 1].md)) {
            return "MD does not increase at station " + std::to_string(i);
          }
        }
        return "";
      },
      /*needs_file=*/true);
}

// Time-series CSV (`bhadyn spectrum`): a result has finite times and values, one value per
// channel per sample and one line number per sample, on increasing lines.
inline std::string check_time_series_csv(std::string_view data) {
  return run_guarded(
      [&]() -> std::string {
        const io::TimeSeries ts = io::parse_time_series_csv(data, kFuzzLabel);
        if (ts.time.empty() || ts.channels.empty()) return "an empty time series was accepted";
        if (ts.line_numbers.size() != ts.time.size()) return "line numbers do not match samples";
        for (std::size_t i = 0; i < ts.time.size(); ++i) {
          if (!std::isfinite(ts.time[i])) return "non-finite time at sample " + std::to_string(i);
          if (i > 0 && !(ts.line_numbers[i] > ts.line_numbers[i - 1])) return "lines out of order";
        }
        for (const io::TimeSeriesChannel& c : ts.channels) {
          if (c.values.size() != ts.time.size()) return "channel " + c.name + " is short";
          for (double v : c.values) {
            if (!std::isfinite(v)) return "non-finite value in channel " + c.name;
          }
        }
        return "";
      },
      /*needs_file=*/true);
}

// Tool library: a document either adds all its entries or none (a failed add leaves the library
// unchanged); adding the same accepted document again must fail on a duplicate id.
inline std::string check_tool_library(std::string_view data) {
  io::ToolLibrary lib;
  const std::string text(data);
  std::string verdict = run_guarded(
      [&]() -> std::string {
        lib.add_document(text, kFuzzLabel);
        return "";
      },
      /*needs_file=*/true);
  if (!verdict.empty()) return verdict;
  if (lib.entries().empty()) return "";  // the error case, or a document with no components
  const std::size_t count = lib.entries().size();
  verdict = run_guarded(
      [&]() -> std::string {
        lib.add_document(text, kFuzzLabel);
        return "the same document was accepted twice (duplicate ids not detected)";
      },
      /*needs_file=*/true);
  if (!verdict.empty()) return verdict;
  if (lib.entries().size() != count) return "a rejected document changed the library";
  return "";
}

// Study files (io/study_file): the base case resolves next to the examples. An accepted study is
// usable: every variant (the first 64) either applies to a valid case or is refused with an
// InputError naming its field (model::apply_variant), as `bhadyn sweep` reports a bad variant.
inline std::string check_study_file(std::string_view data) {
  model::DesignStudy study;
  bool accepted = false;
  std::string verdict = run_guarded(
      [&]() -> std::string {
        study = io::parse_design_study_text(std::string(data), shipped_library(), case_base_dir(),
                                            kFuzzLabel);
        accepted = true;
        return "";
      },
      /*needs_file=*/true);
  if (!verdict.empty() || !accepted) return verdict;
  if (study.variants.empty() || study.variants.front().name != "base") {
    return "an accepted study has no base variant first";
  }
  const std::size_t n = std::min<std::size_t>(study.variants.size(), 64);
  for (std::size_t i = 0; i < n; ++i) {
    verdict = run_guarded(
        [&]() -> std::string {
          (void)model::apply_variant(study.base, study.variants[i]);
          return "";
        },
        /*needs_file=*/false);
    if (!verdict.empty()) return "variant " + study.variants[i].name + ": " + verdict;
  }
  return "";
}

}  // namespace bhadyn::fuzz
