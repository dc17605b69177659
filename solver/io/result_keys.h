// result.json: what `twinmix run` writes into its output directory and the orchestrator's store
// imports (orchestrator/store/result_file.h). Its version, status words and the keys both sides
// read are declared here once: the solver's writers (solver/run/run.cpp, the analyses) and the
// store's reader use these names, so that a key renamed on one side is renamed on both. Units are
// in the keys' names (docs/analysis.md lists the whole file).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

namespace twinmix::io::result {

// Written as "result_version"; a reader refuses another (a file without it is version 1).
inline constexpr int kVersion = 1;
inline constexpr const char* kResultVersion = "result_version";

enum class Status { Completed, Unstable, Failed };
NLOHMANN_JSON_SERIALIZE_ENUM(Status, {{Status::Completed, "completed"},
                                      {Status::Unstable, "unstable"},
                                      {Status::Failed, "failed"}})
// The status a file states, or nullopt for another value (get<Status>() would read any unknown
// word as the first).
inline std::optional<Status> status_of(const nlohmann::json& word) {
  for (Status s : {Status::Completed, Status::Unstable, Status::Failed})
    if (word == nlohmann::json(s)) return s;
  return std::nullopt;
}
inline constexpr const char* kStatus = "status";
inline constexpr const char* kError = "error";              // the reason when not completed
inline constexpr const char* kScene = "scene";              // resolved, as the solver saw it
inline constexpr const char* kParticles = "particles";      // {"fluid": n, "wall": n}
inline constexpr const char* kFluid = "fluid";
inline constexpr const char* kWall = "wall";
inline constexpr const char* kSteps = "steps";
inline constexpr const char* kTimeS = "time_s";             // simulated time reached
inline constexpr const char* kWallSeconds = "wall_seconds";  // the run's own wall-clock time
inline constexpr const char* kCurves = "curves";            // <M>(t): {"t_s": [...], "volume_one": [...], ...}
inline constexpr const char* kCurveTimesS = "t_s";
inline constexpr const char* kVolumeOne = "volume_one";
inline constexpr const char* kVolumeTwo = "volume_two";
inline constexpr const char* kErrorIndicators = "error_indicators";
inline constexpr const char* kDiagnostics = "diagnostics";
inline constexpr const char* kWarnings = "warnings";
inline constexpr const char* kProvenance = "provenance";

}  // namespace twinmix::io::result
