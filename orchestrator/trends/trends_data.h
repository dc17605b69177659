// What the trend checker reads from a store: the latest study of a name at a tier, its runs with
// their resolved scenes, curves and diagnostics, and the few numbers a claim compares (trends.h).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "orchestrator/store/store.h"
#include "orchestrator/store/volume.h"

namespace twinmix::orchestrator::trends {

struct RunData {
  std::string run_id;
  RunStatus status = RunStatus::Queued;
  nlohmann::json scene;
  nlohmann::json diagnostics;
  std::string error;
  std::optional<double> wall_seconds;
  std::optional<std::int64_t> particles;  // fluid + wall
  std::map<std::string, Curve> curves;    // by word(Volume)
  std::map<std::string, MixingFigures> figures;  // by word(Volume)
  // From the run's error indicators and diagnostics (nullopt where the run did not record them).
  std::optional<double> max_density_deviation, max_inside_solid, mixing_length_mm;
  bool completed() const { return status == RunStatus::Completed; }
};

struct StudyData {
  bool found = false;
  std::string study_id, name;
  std::vector<RunData> runs;  // one per distinct run, in point order
  double wall_seconds() const;  // sum over its runs
};

// The most recently submitted study called `name` at `tier` (found = false when none).
StudyData load_study(const StoreReader& store, const std::string& name, const std::string& tier);
// The study with this id (its runs; `name` is only carried along).
StudyData load_study_by_id(const StoreReader& store, const std::string& study_id,
                           const std::string& name);

// A value of a resolved (nested) scene by its path "group.key"; null when absent.
nlohmann::json scene_value(const nlohmann::json& scene, const std::string& path);

// The run whose scene has `path` equal to `value` (numbers compared to 1e-9), or nullptr.
const RunData* find_run(const StudyData& study, const std::string& path,
                        const nlohmann::json& value);

// Numbers of one <M>(t) curve. Missing samples (null) are skipped; nullopt when nothing is left.
std::optional<double> initial_m(const Curve& curve);
std::optional<double> final_m(const Curve& curve);
std::optional<double> final_t_s(const Curve& curve);
// The mean of <M>(t) - <M>(0) over the samples after t = 0: the area between the curve and its
// start over the run's time, a rate of mixing that is insensitive to the initial aliasing value.
std::optional<double> mean_gain(const Curve& curve);
// <M> at time t, linearly interpolated; nullopt outside the curve.
std::optional<double> m_at(const Curve& curve, double t_s);
// <M> extrapolated linearly to t_s from a least-squares line through the samples of the second
// half of the run (the paper's screws mix linearly after 10 s).
std::optional<double> extrapolate_m(const Curve& curve, double t_s);

// The fitted rate k (1/s) of an exponential approach to the mixed state,
// <M>(t) = 1 - (1 - <M>(0)) exp(-k t): the least-squares slope through the origin of
// -ln((1 - <M>(t)) / (1 - <M>(0))) over the samples with t > 0 up to (not including) the first
// above kRateCeiling (docs/trends.md, "Rules shared by the claims"); nullopt with fewer than two.
inline constexpr double kRateCeiling = 0.95;
std::optional<double> fitted_rate(const Curve& curve);
// The least-squares slope of <M>(t) over the samples with t in [from_s, to_s]; nullopt with fewer
// than two.
std::optional<double> slope_between(const Curve& curve, double from_s, double to_s);

const Curve* curve_of(const RunData& run, Volume volume);

}  // namespace twinmix::orchestrator::trends
