// The paper's published trends (Robinson & Cleary, sections 4-7) checked against the results in a
// store: each claim names its figure, what the paper says, the numbers measured on the studies of
// studies/fig*.json at one tier, and a verdict. docs/trends.md gives every claim's tolerance and
// why. The checker only reads the store; it never runs anything.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "orchestrator/store/store.h"
#include "orchestrator/trends/verdict.h"

namespace twinmix::orchestrator {

// Verdicts: trends/verdict.h.

// {"tier": T, "claims": [{"id", "claim", "figure", "study", "study_ids", "paper", "tolerance",
// "min_window_s", "shortest_run_s", "max_density_deviation", "max_particles_inside_solid",
// "beyond_paper_density", "measured" (object of numbers), "summary" (the numbers as text),
// "verdict", "note"}, ...], "counts": {"holds": n, ...}, "study_wall_seconds"}. Uses the latest
// study of each name submitted at `tier`.
nlohmann::json evaluate_trends(const StoreReader& store, const std::string& tier);

// The convergence study at `tier`: for each resolution, the largest difference from the finest
// completed resolution's run over the common samples, of <M>(t) itself and of its gain
// <M>(t) - <M>(0) (which leaves out how each resolution samples the same initial interface),
// per volume, against the run's wall time.
// {"tier", "study", "study_id", "reference_dp_mm", "rows": [{"dp_mm", "status", "wall_seconds",
//  "particles", "max_abs_diff_one", "max_abs_diff_two", "max_abs_gain_diff_one",
//  "max_abs_gain_diff_two", "samples"}]}; "rows" is empty when the study was not run.
nlohmann::json evaluate_convergence(const StoreReader& store, const std::string& tier);

// The same table for any study whose runs differ in resolution.dp_mm ("rows" empty otherwise).
nlohmann::json convergence_of_study(const StoreReader& store, const StudyRecord& study);

}  // namespace twinmix::orchestrator
