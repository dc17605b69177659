#include "orchestrator/http/http_trends.h"

#include <algorithm>

#include "orchestrator/trends/trends.h"
#include "orchestrator/trends/trends_claims.h"

namespace twinmix::orchestrator {

nlohmann::json trends_for_study(const StoreReader& store, const StudyRecord& study) {
  using nlohmann::json;
  // The claims concern the paper's studies by name: another study is in none of them, and the
  // whole store's evaluation (seconds beside a 10 000-run study) is not needed to say so.
  const auto& names = trends::study_names();
  const bool paper_study = std::find(names.begin(), names.end(), study.name) != names.end();
  const json all = paper_study ? evaluate_trends(store, study.tier) : json::object();
  json claims = json::array();
  json counts = json::object();
  for (const auto& claim : all.value("claims", json::array())) {
    const json ids = claim.value("study_ids", json::array());
    if (std::find(ids.begin(), ids.end(), json(study.study_id)) == ids.end()) continue;
    const std::string verdict = claim.value("verdict", "");
    counts[verdict] = counts.value(verdict, 0) + 1;
    claims.push_back(claim);
  }
  json out = {{"study_id", study.study_id}, {"tier", study.tier}, {"claims", claims},
              {"counts", counts}};
  const json convergence = convergence_of_study(store, study);
  if (!convergence["rows"].empty()) out["convergence"] = convergence;
  return out;
}

}  // namespace twinmix::orchestrator
