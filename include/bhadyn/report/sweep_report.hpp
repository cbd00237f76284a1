#pragma once
// The results of a design sweep (model::DesignSweep): one table with a row per variant (text,
// CSV, JSON rows, HDF5 columns) and the ranking by the sweep's criterion.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "bhadyn/model/design_study.hpp"
#include "bhadyn/report/table.hpp"

namespace bhadyn::report {

// One row per variant, in the study's order: rank, variant, status, operating and nearest
// critical speed, margin, peak dynamic moment (BHA and per section), max side force, bit side
// force and tilt, seconds, message.
Table sweep_table(const model::DesignSweep& sweep);
// The table's rows in ranking order (ranked variants only).
Table sweep_ranking_table(const model::DesignSweep& sweep);

// {"study", "analyses", "rank_by", "threads" (per process), "ranks" (MPI processes),
// "cancelled", "lost_ranks", "seconds", "failed", "sections", "ranking" (variant names, best
// first), "variants" (the table's rows, SI keys, with field and message)}.
nlohmann::json sweep_json(const model::DesignSweep& sweep);

// The ranking as text, then the variants that failed with their field and message.
std::string sweep_text(const model::DesignSweep& sweep, units::UnitSystem system);

// One 1D dataset per numeric column of the table under /variants (SI, named by the JSON key), the
// variant names and statuses as attributes of /variants (one line per variant).
void write_sweep_hdf5(const model::DesignSweep& sweep, const std::filesystem::path& path);

}  // namespace bhadyn::report
