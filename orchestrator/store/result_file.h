// A run's result.json (the child contract of `twinmix run`) read into what the store keeps.
// The result files are the truth about a run: the scheduler imports them, whichever backend ran
// it. A malformed file is an error value, never an exception.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "orchestrator/store/run_status.h"

namespace twinmix::orchestrator {

struct RunResult {
  RunStatus status = RunStatus::Failed;  // completed | unstable | failed
  std::string error;                     // the reason when not completed
  nlohmann::json scene;                  // resolved, as the solver saw it
  std::optional<std::int64_t> particles_fluid, particles_wall, steps;
  std::optional<double> time_s, wall_seconds;
  std::vector<double> t_s;  // sample times of the curves
  // <M>(t) per volume ("one", "two"), one value per t_s; null in the file is nullopt.
  std::map<std::string, std::vector<std::optional<double>>> mixing;
  std::vector<std::pair<std::string, double>> metrics;  // error indicators, numeric diagnostics
  nlohmann::json warnings = nlohmann::json::array();
  nlohmann::json diagnostics = nlohmann::json::object();
  nlohmann::json provenance = nlohmann::json::object();  // what the child recorded about itself
};

struct ResultRead {
  std::optional<RunResult> result;
  std::string error;  // why there is no result: missing, malformed JSON, wrong shape
};

ResultRead parse_result(const nlohmann::json& result);
ResultRead read_result_file(const std::filesystem::path& path);

}  // namespace twinmix::orchestrator
