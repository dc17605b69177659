// Checks shared by the claims of trends_claims.cpp: finding a study's runs, the numbers of their
// curves, and the comparisons with their tolerances (docs/trends.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "orchestrator/trends_claims.h"

namespace twinmix::orchestrator::trends {

// Relative slack of "increases" and "best": differences of <M> gain below 5 % of the largest
// are within what two coarse runs of neighbouring parameters resolve (docs/trends.md).
inline constexpr double kRelativeSlack = 0.05;

std::string fmt(double v);
std::string fmt(const std::optional<double>& v);
nlohmann::json num(const std::optional<double>& v);
std::string describe(const nlohmann::json& value);
Outcome with_verdict(const char* verdict, std::string note = "");

// The runs of `study` whose scene has `path` at each of `values`, all completed; otherwise
// `missing` says what is absent.
struct Lookup {
  std::vector<const RunData*> runs;
  std::string missing;
  bool ok() const { return missing.empty(); }
};
Lookup lookup(const Studies& studies, const std::string& name, const std::string& path,
              const std::vector<nlohmann::json>& values);

std::optional<double> gain(const RunData& run, const std::string& volume);        // mean_gain
std::optional<double> final_gain(const RunData& run, const std::string& volume);  // M(end) - M(0)
std::optional<double> end_time(const RunData& run);
std::optional<double> time_to(const RunData& run, const std::string& volume, double level);

// Mean gains of both volumes for each run, or the note of the first one missing.
struct Gains {
  std::vector<double> one, two;
  std::string missing;
};
Gains gains_of(const std::vector<const RunData*>& runs);

// Non-decreasing within the slack, and a real increase (beyond the slack) from first to last.
bool increases(const std::vector<double>& v);
double relative_change(const std::vector<double>& v);  // (last - first) / |first|

std::string series(const std::string& label, const std::vector<nlohmann::json>& keys,
                   const std::vector<double>& values);
nlohmann::json keyed(const std::vector<nlohmann::json>& keys, const std::vector<double>& values);

// "Mixing increases with `path`" on the mean gains of the chosen volumes.
Outcome increases_with(const Studies& studies, const std::string& study, const std::string& path,
                       const std::vector<nlohmann::json>& values, bool volume_one,
                       bool volume_two);

}  // namespace twinmix::orchestrator::trends
