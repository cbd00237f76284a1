#pragma once
// Study files: a design study in JSON (docs/file-format.md, "Study files"): the base case (a case
// file, relative to the study file), the sections whose moments are reported and the variants,
// either listed ("variants") or as the full factorial of "factors". Every field is checked and
// named in InputError, with the study file's name.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/io/tool_library.hpp"
#include "bhadyn/model/design_study.hpp"

namespace bhadyn::io {

inline constexpr int kStudyFormatVersion = 1;
// A full factorial larger than this is an error (a typo in a level list, not a study).
inline constexpr int kMaxVariants = 10000;

// Reads the study file and its base case (its own errors name the case file). The variants are
// read but not applied: model::apply_variant checks each when it runs, so one bad variant does
// not stop the others.
model::DesignStudy load_design_study(const std::filesystem::path& path, const ToolLibrary& library);
model::DesignStudy load_design_study(const std::filesystem::path& path);  // default library

// Parses a study document; `base_dir` resolves the base case, `file_label` goes into errors.
model::DesignStudy parse_design_study(const nlohmann::json& doc, const ToolLibrary& library,
                                      const std::filesystem::path& base_dir,
                                      const std::string& file_label);
// The same from the file's text (JSON syntax errors name `file_label`, line and column).
model::DesignStudy parse_design_study_text(const std::string& text, const ToolLibrary& library,
                                           const std::filesystem::path& base_dir,
                                           const std::string& file_label);

}  // namespace bhadyn::io
