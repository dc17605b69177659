#include "orchestrator/trends.h"

#include <algorithm>
#include <cmath>

#include "orchestrator/trends_claims.h"
#include "orchestrator/trends_data.h"

namespace twinmix::orchestrator {

using nlohmann::json;

json evaluate_trends(const Store& store, const std::string& tier) {
  trends::Studies studies;
  for (const auto& name : trends::study_names()) {
    studies.emplace(name, trends::load_study(store, name, tier));
  }
  json rows = json::array();
  json counts = {{kVerdictHolds, 0}, {kVerdictFails, 0}, {kVerdictInconclusive, 0},
                 {kVerdictNotRun, 0}};
  for (const auto& claim : trends::claims()) {
    trends::Outcome outcome = claim.evaluate(studies);
    std::string names;
    json ids = json::array();
    for (const auto& name : claim.studies) {
      names += (names.empty() ? "" : ", ") + name;
      ids.push_back(studies.at(name).study_id);
    }
    rows.push_back({{"id", claim.id},
                    {"claim", claim.claim},
                    {"figure", claim.figure},
                    {"study", names},
                    {"study_ids", ids},
                    {"paper", claim.paper},
                    {"tolerance", claim.tolerance},
                    {"measured", outcome.measured},
                    {"summary", outcome.summary},
                    {"verdict", outcome.verdict},
                    {"note", outcome.note}});
    counts[outcome.verdict] = counts[outcome.verdict].get<int>() + 1;
  }
  json timing = json::object();
  for (const auto& [name, study] : studies) {
    if (study.found) timing[name] = study.wall_seconds();
  }
  return {{"tier", tier}, {"claims", rows}, {"counts", counts}, {"study_wall_seconds", timing}};
}

json evaluate_convergence(const Store& store, const std::string& tier) {
  const trends::StudyData study = trends::load_study(store, "convergence", tier);
  json out = {{"tier", tier}, {"study", "convergence"}, {"study_id", study.study_id},
              {"reference_dp_mm", nullptr}, {"rows", json::array()}};
  if (!study.found) return out;
  const trends::RunData* finest = nullptr;
  for (const auto& run : study.runs) {
    const json dp = trends::scene_value(run.scene, "resolution.dp_mm");
    if (!run.completed() || !dp.is_number()) continue;
    if (!finest ||
        dp.get<double>() < trends::scene_value(finest->scene, "resolution.dp_mm").get<double>()) {
      finest = &run;
    }
  }
  if (finest) out["reference_dp_mm"] = trends::scene_value(finest->scene, "resolution.dp_mm");
  for (const auto& run : study.runs) {
    json row = {{"dp_mm", trends::scene_value(run.scene, "resolution.dp_mm")},
                {"status", to_string(run.status)},
                {"wall_seconds", run.wall_seconds ? json(*run.wall_seconds) : json(nullptr)},
                {"particles", run.particles ? json(*run.particles) : json(nullptr)}};
    std::size_t compared = 0;
    for (const std::string volume : {"one", "two"}) {
      const Curve* mine = trends::curve_of(run, volume);
      const Curve* ref = finest ? trends::curve_of(*finest, volume) : nullptr;
      std::optional<double> worst;
      if (mine && ref && run.completed()) {
        // Every study point shares time.output_every_s, so the samples fall at the same times.
        for (std::size_t i = 0; i < mine->t_s.size(); ++i) {
          const auto m_ref = trends::m_at(*ref, mine->t_s[i]);
          if (!m_ref || !mine->m[i]) continue;
          worst = std::max(worst.value_or(0.0), std::abs(*mine->m[i] - *m_ref));
          if (volume == "one") ++compared;
        }
      }
      row["max_abs_diff_" + volume] = worst ? json(*worst) : json(nullptr);
    }
    row["samples"] = compared;
    out["rows"].push_back(row);
  }
  return out;
}

}  // namespace twinmix::orchestrator
