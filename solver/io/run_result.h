// The result of one run, as one declared type: what `twinmix run` writes into its output
// directory as result.json (to_json) and the orchestrator's store reads back (parse_result),
// through this one declaration. The solver fills it (solver/run/run.cpp, each analysis its
// part); a key, a unit or a version changes here, for both sides. docs/analysis.md lists the
// file.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace twinmix::io {

namespace result {

// Written as "result_version"; a reader refuses another (a file without it is version 1).
inline constexpr int kVersion = 1;
inline constexpr const char* kResultVersion = "result_version";

enum class Status { Completed, Unstable, Failed };
NLOHMANN_JSON_SERIALIZE_ENUM(Status, {{Status::Completed, "completed"},
                                      {Status::Unstable, "unstable"},
                                      {Status::Failed, "failed"}})

}  // namespace result

// A number for result.json: none (null in the file) when it is not finite, as JSON has no NaN.
inline std::optional<double> finite_or_none(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}
inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

struct ParticleCounts {
  std::int64_t fluid = 0;
  std::int64_t wall = 0;
};

// The solver's derived constants (eqs. 5 and 6).
struct SolverConstants {
  double h_m = 0;
  double sound_speed_m_s = 0;
  double max_speed_m_s = 0;
  double viscosity_xi = 0;
};

// <M>(t) of eq. (8) for the two initial volumes, one value per sample time; a value that was not
// finite is nullopt (null in the file). Empty when the scene records no mixing.
struct MixingCurves {
  std::vector<double> t_s;
  std::vector<std::optional<double>> volume_one;
  std::vector<std::optional<double>> volume_two;
};

struct RunResult {
  int result_version = result::kVersion;
  result::Status status = result::Status::Failed;
  std::string error;                          // the reason, when not completed
  nlohmann::json scene = nlohmann::json::object();  // resolved, as the solver saw it
  std::string started_at, finished_at;        // UTC, ISO 8601
  std::optional<double> wall_seconds;         // the run's own wall-clock time (always written)
  std::vector<std::string> warnings;
  // Set once the particles exist (a run that fails before has none of these).
  std::optional<ParticleCounts> particles;
  std::optional<SolverConstants> constants;
  std::optional<std::int64_t> steps;
  std::optional<double> time_s;  // simulated time reached
  MixingCurves curves;
  // The analyses' own parts, each an object with units in its keys (docs/analysis.md): the
  // error indicators (analysis/error_indicators.h) and one diagnostics entry per analysis.
  nlohmann::json error_indicators = nlohmann::json::object();
  nlohmann::json diagnostics = nlohmann::json::object();
  nlohmann::json instability;  // where and why, when unstable (run/stability.h)
  nlohmann::json checkpoints;  // written, resumed from (run/checkpoints.h)
  nlohmann::json provenance = nlohmann::json::object();  // what the run recorded about itself
};

// result.json as the solver writes it: the optional parts only when set.
void to_json(nlohmann::json& j, const RunResult& r);

struct ResultRead {
  std::optional<RunResult> result;
  std::string error;  // why there is no result: missing, malformed JSON, wrong shape, version
};

// A result.json read back, checked: its version, its status word, the shape of its curves. A
// malformed file is an error value, never an exception.
ResultRead parse_result(const nlohmann::json& j);
ResultRead read_result_file(const std::filesystem::path& path);

}  // namespace twinmix::io
