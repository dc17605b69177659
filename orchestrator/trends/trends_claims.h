// The claims of the paper that the trend checker evaluates (trends.h), one per row of its table.
// Each names the study it reads; its tolerance is stated in words here and argued in
// docs/trends.md.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orchestrator/trends/trends_data.h"
#include "orchestrator/trends/verdict.h"

namespace twinmix::orchestrator::trends {

using Studies = std::map<std::string, StudyData>;  // by study name

struct Outcome {
  Verdict verdict = Verdict::NotRun;
  nlohmann::json measured = nlohmann::json::object();
  std::string summary;  // the measured numbers, as a reader wants them in a table
  std::string note;     // why not run / inconclusive, or what was compared
  // The studies the verdict read, where a claim reads one of several (the Figure 6 claims: the
  // combined impeller's planes or the isolated elements'); empty: all of the claim's studies.
  std::vector<std::string> read;
};

struct Claim {
  std::string id, claim, figure;
  std::vector<std::string> studies;  // the studies it may read
  std::string paper, tolerance;
  // The shortest run (simulated s) the claim can be read on; below it the verdict is
  // inconclusive whichever way the numbers point (docs/trends.md, "Rules"). 0: none.
  double min_window_s = 0;
  std::function<Outcome(const Studies&)> evaluate;
};

const std::vector<std::string>& study_names();  // every study a claim reads
const std::vector<Claim>& claims();

}  // namespace twinmix::orchestrator::trends
