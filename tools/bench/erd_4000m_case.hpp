#pragma once
// The 4000 m case of the 3D benchmarks (bench_export3d, bench_view3d): the ERD example with the
// bit at 4000 m MD and its top drill pipe (with tool joints) extended to surface from the BHA, as
// tests/pro/long_string_validation.cpp does, and the statics options that model the whole string.

#include <filesystem>

#include "bhadyn/io/case_file.hpp"
#include "bhadyn/pro/statics.hpp"

namespace bhadyn::bench {

inline model::Study erd_4000m_study() {
  model::Study study = io::load_study(std::filesystem::path(BHADYN_SOURCE_DIR) / "examples" /
                                      "horizontal-erd-8.5in.json");
  study.operating.bit_depth = 4000.0;  // [m]
  study.drill_string.sections = {study.drill_string.sections.back()};
  study.drill_string.extend_to_surface = true;
  return study;
}

inline pro::StaticsOptions whole_string_statics(const model::Study& study) {
  pro::StaticsOptions o = pro::StaticsOptions::from_study(study);
  o.model_length = -1.0;  // the whole string
  return o;
}

}  // namespace bhadyn::bench
