#include "solver/io/run_result.h"

#include <fstream>
#include <sstream>

namespace twinmix::io {
namespace {

using nlohmann::json;

// The keys of result.json, written and read only here.
constexpr const char* kStatus = "status";
constexpr const char* kError = "error";
constexpr const char* kScene = "scene";
constexpr const char* kStartedAt = "started_at";
constexpr const char* kFinishedAt = "finished_at";
constexpr const char* kWallSeconds = "wall_seconds";
constexpr const char* kWarnings = "warnings";
constexpr const char* kParticles = "particles";
constexpr const char* kFluid = "fluid";
constexpr const char* kWall = "wall";
constexpr const char* kConstants = "constants";
constexpr const char* kSteps = "steps";
constexpr const char* kTimeS = "time_s";
constexpr const char* kCurves = "curves";
constexpr const char* kCurveTimesS = "t_s";
constexpr const char* kVolumeOne = "volume_one";
constexpr const char* kVolumeTwo = "volume_two";
constexpr const char* kErrorIndicators = "error_indicators";
constexpr const char* kDiagnostics = "diagnostics";
constexpr const char* kInstability = "instability";
constexpr const char* kCheckpoints = "checkpoints";
constexpr const char* kProvenance = "provenance";

json values_or_null(const std::vector<std::optional<double>>& values) {
  json out = json::array();
  for (const auto& v : values) out.push_back(v ? json(*v) : json());
  return out;
}

std::optional<std::int64_t> integer_at(const json& v, const char* key) {
  if (!v.contains(key) || !v[key].is_number()) return std::nullopt;
  return v[key].get<std::int64_t>();
}

std::optional<double> number_at(const json& v, const char* key) {
  if (!v.contains(key) || !v[key].is_number()) return std::nullopt;
  return v[key].get<double>();
}

std::string string_at(const json& v, const char* key) {
  if (!v.contains(key)) return "";
  return v[key].is_string() ? v[key].get<std::string>() : v[key].dump();
}

// The status a file states, or nullopt for another value (get<Status>() would read any unknown
// word as the first).
std::optional<result::Status> status_of(const json& word) {
  for (auto s : {result::Status::Completed, result::Status::Unstable, result::Status::Failed})
    if (word == json(s)) return s;
  return std::nullopt;
}

std::string read_curves(const json& curves, MixingCurves& out) {
  if (!curves.is_object()) return "curves: expected an object";
  if (!curves.contains(kCurveTimesS)) return curves.empty() ? "" : "curves: no t_s";
  if (!curves[kCurveTimesS].is_array()) return "curves.t_s: expected a list of numbers";
  for (const auto& t : curves[kCurveTimesS]) {
    if (!t.is_number()) return "curves.t_s: expected a list of numbers";
    out.t_s.push_back(t.get<double>());
  }
  for (const auto& [key, series] :
       {std::pair{kVolumeOne, &out.volume_one}, std::pair{kVolumeTwo, &out.volume_two}}) {
    if (!curves.contains(key)) continue;
    const json& values = curves[key];
    if (!values.is_array() || values.size() != out.t_s.size()) {
      return std::string("curves.") + key + ": expected " + std::to_string(out.t_s.size()) +
             " values (one per t_s)";
    }
    for (const auto& m : values) {
      if (m.is_null()) {
        series->push_back(std::nullopt);
      } else if (m.is_number()) {
        series->push_back(m.get<double>());
      } else {
        return std::string("curves.") + key + ": expected numbers";
      }
    }
  }
  return "";
}

}  // namespace

void to_json(json& j, const RunResult& r) {
  j = {{result::kResultVersion, r.result_version},
       {kStatus, r.status},
       {kScene, r.scene},
       {kStartedAt, r.started_at},
       {kFinishedAt, r.finished_at},
       {kWallSeconds, r.wall_seconds ? json(*r.wall_seconds) : json()},
       {kWarnings, r.warnings},
       {kProvenance, r.provenance}};
  if (r.status != result::Status::Completed || !r.error.empty()) j[kError] = r.error;
  if (r.particles) j[kParticles] = {{kFluid, r.particles->fluid}, {kWall, r.particles->wall}};
  if (r.constants) {
    j[kConstants] = {{"h_m", r.constants->h_m},
                     {"sound_speed_m_s", r.constants->sound_speed_m_s},
                     {"max_speed_m_s", r.constants->max_speed_m_s},
                     {"viscosity_xi", r.constants->viscosity_xi}};
  }
  if (r.steps) j[kSteps] = *r.steps;
  if (r.time_s) j[kTimeS] = *r.time_s;
  if (!r.curves.t_s.empty()) {
    j[kCurves] = {{kCurveTimesS, r.curves.t_s},
                  {kVolumeOne, values_or_null(r.curves.volume_one)},
                  {kVolumeTwo, values_or_null(r.curves.volume_two)}};
  }
  if (!r.error_indicators.empty()) j[kErrorIndicators] = r.error_indicators;
  if (!r.diagnostics.empty()) j[kDiagnostics] = r.diagnostics;
  if (!r.instability.is_null()) j[kInstability] = r.instability;
  if (!r.checkpoints.is_null()) j[kCheckpoints] = r.checkpoints;
}

ResultRead parse_result(const json& j) {
  ResultRead read;
  if (!j.is_object()) {
    read.error = "result.json: expected an object";
    return read;
  }
  RunResult r;
  if (j.contains(result::kResultVersion) && j[result::kResultVersion] != result::kVersion) {
    read.error = "result.json: version " + j[result::kResultVersion].dump() +
                 ", this twinmix reads " + std::to_string(result::kVersion);
    return read;
  }
  const json status = j.value(kStatus, json());
  const std::optional<result::Status> stated = status_of(status);
  if (!stated) {
    read.error = "result.json: status " + status.dump() + " is not completed, unstable or failed";
    return read;
  }
  r.status = *stated;
  r.error = string_at(j, kError);
  if (j.contains(kScene)) r.scene = j[kScene];
  r.started_at = string_at(j, kStartedAt);
  r.finished_at = string_at(j, kFinishedAt);
  r.wall_seconds = number_at(j, kWallSeconds);
  if (j.contains(kWarnings) && j[kWarnings].is_array()) {
    for (const auto& w : j[kWarnings]) r.warnings.push_back(w.is_string() ? w.get<std::string>() : w.dump());
  }
  if (j.contains(kParticles) && j[kParticles].is_object()) {
    const auto fluid = integer_at(j[kParticles], kFluid), wall = integer_at(j[kParticles], kWall);
    if (fluid && wall) r.particles = ParticleCounts{*fluid, *wall};
  }
  if (j.contains(kConstants) && j[kConstants].is_object()) {
    const json& c = j[kConstants];
    r.constants = SolverConstants{number_at(c, "h_m").value_or(0),
                                  number_at(c, "sound_speed_m_s").value_or(0),
                                  number_at(c, "max_speed_m_s").value_or(0),
                                  number_at(c, "viscosity_xi").value_or(0)};
  }
  r.steps = integer_at(j, kSteps);
  r.time_s = number_at(j, kTimeS);
  if (j.contains(kCurves)) {
    const std::string error = read_curves(j[kCurves], r.curves);
    if (!error.empty()) {
      read.error = "result.json: " + error;
      return read;
    }
  }
  for (const auto& [key, part] : {std::pair{kErrorIndicators, &r.error_indicators},
                                  std::pair{kDiagnostics, &r.diagnostics},
                                  std::pair{kProvenance, &r.provenance}}) {
    if (j.contains(key) && j[key].is_object()) *part = j[key];
  }
  if (j.contains(kInstability)) r.instability = j[kInstability];
  if (j.contains(kCheckpoints)) r.checkpoints = j[kCheckpoints];
  read.result = std::move(r);
  return read;
}

ResultRead read_result_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return {std::nullopt, "no " + path.filename().string()};
  std::stringstream text;
  text << in.rdbuf();
  json parsed = json::parse(text.str(), nullptr, false);
  if (parsed.is_discarded()) return {std::nullopt, path.filename().string() + ": malformed JSON"};
  return parse_result(parsed);
}

}  // namespace twinmix::io
