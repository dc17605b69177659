// Text for people at a terminal: the dry-run table of a study, one progress line per run, and the
// summary at the end of `twinmix study`.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "orchestrator/store/store.h"
#include "orchestrator/study/cost_model.h"
#include "orchestrator/study/study.h"

namespace twinmix::orchestrator {

// "geometry.stagger_deg=60 fluid.fill_fraction=0.9"
std::string describe_parameters(const nlohmann::json& parameters);

std::string progress_bar(double fraction, int width);

// One line: point, run id, bar, state, simulated time, ETA, parameters.
std::string run_progress_line(const StudyRunRecord& row);

// The expanded runs with ids, particle counts and estimated cost; `stored` gives the state of
// runs the database already has (reused results are not run again).
std::string dry_run_table(const ExpandedStudy& study, const std::vector<CostEstimate>& costs,
                          const std::map<std::string, RunStatus>& stored);

std::string summary_table(const StoreReader& store, const StudyRecord& study);

}  // namespace twinmix::orchestrator
