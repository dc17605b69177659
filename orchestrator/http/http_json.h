// The JSON (and CSV) forms of studies, runs, curves and events that the HTTP API returns.
// docs/api.md shows each of them.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

nlohmann::json study_status_json(const StudyStatus& status);
nlohmann::json study_run_json(const StudyRunRecord& row);
// A run with its resolved scene, provenance of every attempt, error indicators and metrics.
nlohmann::json run_detail_json(const StoreReader& store, const RunRecord& run);
// {"t_s": [...], "volume_one": [...], "volume_two": [...]}, like the solver's result file.
nlohmann::json curves_json(const std::map<std::string, Curve>& curves);
// One row per sample time: t_s,volume_one,volume_two (an empty cell for a missing value).
std::string curves_csv(const std::map<std::string, Curve>& curves);
nlohmann::json event_json(const EventRecord& event);

}  // namespace twinmix::orchestrator
