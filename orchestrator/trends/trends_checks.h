// Checks shared by the claims of trends_claims.cpp: finding a study's runs, the numbers of their
// curves, and the comparisons with their tolerances (docs/trends.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "orchestrator/trends/trends_claims.h"

namespace twinmix::orchestrator::trends {

// Relative slack of "increases", "best" and plain orderings of rates: differences below 5 % of
// the largest are within what two coarse runs of neighbouring parameters resolve; the slack of
// an ordering of relative changes (themselves ratios) is 0.05 (docs/trends.md, "Rules").
inline constexpr double kRelativeSlack = 0.05;
inline constexpr double kRelativeChangeSlack = 0.05;

// The paper's mixing length: L = 2h at dp 0.75 mm, h = 1.5 dp (section 3); levels of <M> are
// decided only on runs with this L, within kLengthTolerance (docs/trends.md, "Rules").
inline constexpr double kPaperMixingLength_mm = 2.25;
inline constexpr double kLengthTolerance = 0.01;

// The paper's promise of section 3: c = 10 V keeps density variations below 1 %; a verdict's
// runs are held to it (density_below_1pct, and the note beside every verdict).
inline constexpr double kPaperDensityDeviation = 0.01;

std::string fmt(double v);
std::string fmt(const std::optional<double>& v);
nlohmann::json num(const std::optional<double>& v);
std::string describe(const nlohmann::json& value);
Outcome with_verdict(Verdict verdict, std::string note = "");

// The runs of `study` whose scene has `path` at each of `values`, all completed; otherwise
// `missing` says what is absent.
struct Lookup {
  std::vector<const RunData*> runs;
  std::string missing;
  bool ok() const { return missing.empty(); }
};
Lookup lookup(const Studies& studies, const std::string& name, const std::string& path,
              const std::vector<nlohmann::json>& values);

// The axial spans of a combined impeller's sections (geometry.sections of the run's scene), in
// order from z = 0: the element word and [z0, z1) in mm. Empty for a single element.
struct SectionSpan {
  std::string element;
  double z0_mm = 0, z1_mm = 0;
};
std::vector<SectionSpan> section_spans(const RunData& run);

std::optional<double> rate(const RunData& run, Volume volume);        // fitted_rate
std::optional<double> final_gain(const RunData& run, Volume volume);  // M(end) - M(0)
std::optional<double> gain_at(const RunData& run, Volume volume, double t_s);
std::optional<double> end_time(const RunData& run);
std::optional<double> time_to(const RunData& run, Volume volume, double level);

// Fitted rates of both volumes for each run. `missing`: a run has no curves (not run);
// `saturated`: a curve passes the rate's ceiling before its second sample (inconclusive).
struct Rates {
  std::vector<double> one, two;
  std::string missing, saturated;
  bool ok() const { return missing.empty() && saturated.empty(); }
  Outcome failure() const;  // the verdict when !ok()
};
Rates rates_of(const std::vector<const RunData*>& runs);

// "a exceeds b" for two noisy numbers: holds beyond the slack, fails below minus the slack,
// inconclusive within it.
Verdict ordered(double a, double b, double slack);
// The worse of two verdicts: fails over inconclusive over holds.
Verdict worse(Verdict a, Verdict b);

// Why a level of <M> cannot be read on this run (its L is not the paper's), or nullopt.
std::optional<std::string> length_mismatch(const RunData& run);

// Non-decreasing within the slack, and a real increase (beyond the slack) from first to last.
bool increases(const std::vector<double>& v);
double relative_change(const std::vector<double>& v);  // (last - first) / |first|

std::string series(const std::string& label, const std::vector<nlohmann::json>& keys,
                   const std::vector<double>& values);
nlohmann::json keyed(const std::vector<nlohmann::json>& keys, const std::vector<double>& values);

// "Mixing increases with `path`" on the fitted rates of the chosen volumes.
Outcome increases_with(const Studies& studies, const std::string& study, const std::string& path,
                       const std::vector<nlohmann::json>& values, bool volume_one,
                       bool volume_two);

}  // namespace twinmix::orchestrator::trends
