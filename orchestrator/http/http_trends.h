// GET /api/studies/{id}/trends: the claims of the paper's trend checker (trends.h, issue 8) that
// concern one study, evaluated at that study's tier, plus the convergence table when the study's
// runs differ in resolution (a resolution ladder: the convergence study, or a user's own).
#pragma once

#include <nlohmann/json.hpp>

#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

// {"study_id", "tier", "claims": [...claims whose study_ids include the study...],
//  "counts": {verdict: n} over those claims, "convergence": {...} (resolution ladders only)}
nlohmann::json trends_for_study(const StoreReader& store, const StudyRecord& study);

}  // namespace twinmix::orchestrator
