#pragma once
// The analyses' sections of the report (report_sections.cpp): which analyses each runs, which
// plots of the catalog it draws, and the blocks of its results (tables and texts of src/report).

#include <functional>
#include <string>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/report/document.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::publish {

struct SectionSpec {
  std::string name;                   // "critical-speeds" (the --analyses name)
  std::vector<std::string> analyses;  // registry names run for it, in order
  std::vector<std::string> plots;     // plot catalog names drawn from those results
  // The blocks of the results (one per `analyses`, each ok()), in the report's unit system.
  std::function<void(const model::Study&, const std::vector<study::Result>&, units::UnitSystem,
                     std::vector<report::Block>&)>
      blocks;
  // Options of the first analysis instead of the case's defaults (the forced sweep without the
  // moment profile of every rpm point); empty = the defaults.
  std::function<study::Options(const model::Study&)> options{};
};

const std::vector<SectionSpec>& section_specs();
const SectionSpec* find_section_spec(const std::string& name);

}  // namespace bhadyn::publish
