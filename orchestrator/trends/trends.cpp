#include "orchestrator/trends/trends.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_claims.h"
#include "orchestrator/trends/trends_data.h"

namespace twinmix::orchestrator {

using nlohmann::json;

namespace {

// What a verdict rests on: the shortest completed run of the claim's studies (simulated s), and
// the largest density deviation and most fluid particles inside a solid among their runs.
struct Basis {
  std::optional<double> shortest_s, density, inside;
};

Basis basis_of(const trends::Studies& studies, const std::vector<std::string>& names) {
  Basis b;
  auto largest = [](std::optional<double>& into, const std::optional<double>& v) {
    if (v) into = std::max(into.value_or(*v), *v);
  };
  for (const auto& name : names) {
    for (const auto& run : studies.at(name).runs) {
      if (!run.completed()) continue;
      if (const auto t = trends::end_time(run)) b.shortest_s = std::min(b.shortest_s.value_or(*t), *t);
      largest(b.density, run.max_density_deviation);
      largest(b.inside, run.max_inside_solid);
    }
  }
  return b;
}

json number_or_null(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

json evaluate_trends(const StoreReader& store, const std::string& tier) {
  trends::Studies studies;
  for (const auto& name : trends::study_names()) {
    studies.emplace(name, trends::load_study(store, name, tier));
  }
  json rows = json::array();
  json counts = json::object();
  for (Verdict v : {Verdict::Holds, Verdict::Fails, Verdict::Inconclusive, Verdict::NotRun})
    counts[to_string(v)] = 0;
  for (const auto& claim : trends::claims()) {
    trends::Outcome outcome = claim.evaluate(studies);
    const std::vector<std::string>& read = outcome.read.empty() ? claim.studies : outcome.read;
    const Basis basis = basis_of(studies, read);
    if (outcome.verdict != Verdict::NotRun && basis.shortest_s && *basis.shortest_s < claim.min_window_s - 1e-9) {
      outcome.verdict = Verdict::Inconclusive;
      outcome.note = "runs of " + trends::fmt(*basis.shortest_s) +
                     " s are shorter than the claim's minimum window of " +
                     trends::fmt(claim.min_window_s) + " s";
    }
    const bool beyond = basis.density && *basis.density > trends::kPaperDensityDeviation;
    if (beyond && outcome.verdict != Verdict::NotRun) {
      outcome.note += std::string(outcome.note.empty() ? "" : "; ") +
                      "rests on runs beyond the paper's 1 % density variation (" +
                      trends::fmt(100 * *basis.density) + " %)";
    }
    std::string names;
    json ids = json::array();
    for (const auto& name : read) {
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
                    {"min_window_s", claim.min_window_s},
                    {"shortest_run_s", number_or_null(basis.shortest_s)},
                    {"max_density_deviation", number_or_null(basis.density)},
                    {"max_particles_inside_solid", number_or_null(basis.inside)},
                    {"beyond_paper_density", beyond},
                    {"measured", outcome.measured},
                    {"summary", outcome.summary},
                    {"verdict", outcome.verdict},
                    {"note", outcome.note}});
    counts[to_string(outcome.verdict)] = counts[to_string(outcome.verdict)].get<int>() + 1;
  }
  json timing = json::object();
  for (const auto& [name, study] : studies) {
    if (study.found) timing[name] = study.wall_seconds();
  }
  return {{"tier", tier}, {"claims", rows}, {"counts", counts}, {"study_wall_seconds", timing}};
}

namespace {

std::optional<double> dp_mm_of(const trends::RunData& run) {
  const json dp = trends::scene_value(run.scene, "resolution.dp_mm");
  return dp.is_number() ? std::optional<double>(dp.get<double>()) : std::nullopt;
}

struct Difference {
  std::optional<double> largest;
  std::size_t samples = 0;
};

// The largest |a(t) - b(t)| over a's samples, b interpolated; with `from_start`, each curve's
// <M>(0) is subtracted first (the difference of the gains, blind to the initial sampling offset).
Difference largest_difference(const Curve& mine, const Curve& ref, bool from_start) {
  Difference out;
  const auto mine_0 = trends::initial_m(mine), ref_0 = trends::initial_m(ref);
  if (!mine_0 || !ref_0) return out;
  // Every study point shares time.output_every_s, so the samples fall at the same times.
  for (std::size_t i = 0; i < mine.t_s.size(); ++i) {
    const auto m_ref = trends::m_at(ref, mine.t_s[i]);
    if (!m_ref || !mine.m[i]) continue;
    const double d = from_start ? (*mine.m[i] - *mine_0) - (*m_ref - *ref_0) : *mine.m[i] - *m_ref;
    out.largest = std::max(out.largest.value_or(0.0), std::abs(d));
    ++out.samples;
  }
  return out;
}

json convergence_table(const trends::StudyData& study, const std::string& tier) {
  json out = {{"tier", tier}, {"study", study.name}, {"study_id", study.study_id},
              {"reference_dp_mm", nullptr}, {"rows", json::array()}};
  std::set<double> resolutions;
  const trends::RunData* finest = nullptr;
  double finest_dp_mm = 0;
  for (const auto& run : study.runs) {
    const auto dp = dp_mm_of(run);
    if (!dp) continue;
    resolutions.insert(*dp);
    if (run.completed() && (!finest || *dp < finest_dp_mm)) {
      finest = &run;
      finest_dp_mm = *dp;
    }
  }
  if (resolutions.size() < 2) return out;  // not a resolution ladder
  if (finest) out["reference_dp_mm"] = finest_dp_mm;
  for (const auto& run : study.runs) {
    json row = {{"dp_mm", trends::scene_value(run.scene, "resolution.dp_mm")},
                {"status", to_string(run.status)},
                {"wall_seconds", run.wall_seconds ? json(*run.wall_seconds) : json(nullptr)},
                {"particles", run.particles ? json(*run.particles) : json(nullptr)}};
    std::size_t compared = 0;
    for (Volume volume : kVolumes) {
      const Curve* mine = trends::curve_of(run, volume);
      const Curve* ref = finest ? trends::curve_of(*finest, volume) : nullptr;
      Difference of_m, of_gain;
      if (mine && ref && run.completed()) {
        of_m = largest_difference(*mine, *ref, false);
        of_gain = largest_difference(*mine, *ref, true);
      }
      if (volume == Volume::One) compared = of_m.samples;
      row["max_abs_diff_" + word(volume)] = of_m.largest ? json(*of_m.largest) : json(nullptr);
      row["max_abs_gain_diff_" + word(volume)] =
          of_gain.largest ? json(*of_gain.largest) : json(nullptr);
    }
    row["samples"] = compared;
    out["rows"].push_back(row);
  }
  return out;
}

}  // namespace

json evaluate_convergence(const StoreReader& store, const std::string& tier) {
  return convergence_table(trends::load_study(store, "convergence", tier), tier);
}

json convergence_of_study(const StoreReader& store, const StudyRecord& study) {
  // Only a study with dp among its axes has two resolutions: another one's runs are not read.
  const auto& axes = study.parameter_names;
  if (std::find(axes.begin(), axes.end(), "resolution.dp_mm") == axes.end()) {
    return {{"tier", study.tier}, {"study", study.name}, {"study_id", study.study_id},
            {"reference_dp_mm", nullptr}, {"rows", json::array()}};
  }
  return convergence_table(trends::load_study_by_id(store, study.study_id, study.name), study.tier);
}

}  // namespace twinmix::orchestrator
