#include "orchestrator/store/result_file.h"

#include <fstream>
#include <sstream>

#include "solver/run/result.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
namespace keys = run::result;

// Numeric leaves of a JSON tree as dotted names (diagnostics.max_density_deviation, ...);
// arrays are series, not metrics, and are left out.
void flatten_numbers(const json& v, const std::string& prefix,
                     std::vector<std::pair<std::string, double>>& out) {
  if (v.is_number()) {
    out.emplace_back(prefix, v.get<double>());
  } else if (v.is_boolean()) {
    out.emplace_back(prefix, v.get<bool>() ? 1.0 : 0.0);
  } else if (v.is_object()) {
    for (const auto& [key, item] : v.items()) flatten_numbers(item, prefix + "." + key, out);
  }
}

std::optional<std::int64_t> integer_at(const json& v, const char* key) {
  if (!v.contains(key) || !v[key].is_number()) return std::nullopt;
  return v[key].get<std::int64_t>();
}

std::optional<double> number_at(const json& v, const char* key) {
  if (!v.contains(key) || !v[key].is_number()) return std::nullopt;
  return v[key].get<double>();
}

std::string read_curves(const json& curves, RunResult& out) {
  if (!curves.is_object()) return "curves: expected an object";
  if (!curves.contains(keys::kCurveTimesS)) return curves.empty() ? "" : "curves: no t_s";
  if (!curves[keys::kCurveTimesS].is_array()) return "curves.t_s: expected a list of numbers";
  for (const auto& t : curves[keys::kCurveTimesS]) {
    if (!t.is_number()) return "curves.t_s: expected a list of numbers";
    out.t_s.push_back(t.get<double>());
  }
  for (const auto& [name, volume] : {std::pair{"one", keys::kVolumeOne}, {"two", keys::kVolumeTwo}}) {
    if (!curves.contains(volume)) continue;
    const json& values = curves[volume];
    if (!values.is_array() || values.size() != out.t_s.size()) {
      return std::string("curves.") + volume + ": expected " + std::to_string(out.t_s.size()) +
             " values (one per t_s)";
    }
    auto& series = out.mixing[name];
    for (const auto& m : values) {
      if (m.is_null()) {
        series.push_back(std::nullopt);
      } else if (m.is_number()) {
        series.push_back(m.get<double>());
      } else {
        return std::string("curves.") + volume + ": expected numbers";
      }
    }
  }
  return "";
}

}  // namespace

ResultRead parse_result(const json& r) {
  ResultRead read;
  if (!r.is_object()) {
    read.error = "result.json: expected an object";
    return read;
  }
  if (r.contains(keys::kResultVersion) && r[keys::kResultVersion] != keys::kVersion) {
    read.error = "result.json: version " + r[keys::kResultVersion].dump() + ", this twinmix reads " +
                 std::to_string(keys::kVersion);
    return read;
  }
  RunResult out;
  const json status = r.value(keys::kStatus, json());
  const std::optional<keys::Status> stated = keys::status_of(status);
  if (!stated) {
    read.error = "result.json: status " + status.dump() + " is not completed, unstable or failed";
    return read;
  }
  out.status = *stated == keys::Status::Completed  ? RunStatus::Completed
               : *stated == keys::Status::Unstable ? RunStatus::Unstable
                                                   : RunStatus::Failed;
  if (r.contains(keys::kError))
    out.error = r[keys::kError].is_string() ? r[keys::kError].get<std::string>() : r[keys::kError].dump();
  if (r.contains(keys::kScene)) out.scene = r[keys::kScene];
  if (r.contains(keys::kParticles) && r[keys::kParticles].is_object()) {
    out.particles_fluid = integer_at(r[keys::kParticles], keys::kFluid);
    out.particles_wall = integer_at(r[keys::kParticles], keys::kWall);
  }
  out.steps = integer_at(r, keys::kSteps);
  out.time_s = number_at(r, keys::kTimeS);
  out.wall_seconds = number_at(r, keys::kWallSeconds);
  if (r.contains(keys::kCurves)) {
    const std::string error = read_curves(r[keys::kCurves], out);
    if (!error.empty()) {
      read.error = "result.json: " + error;
      return read;
    }
  }
  if (r.contains(keys::kErrorIndicators))
    flatten_numbers(r[keys::kErrorIndicators], keys::kErrorIndicators, out.metrics);
  if (r.contains(keys::kDiagnostics)) {
    out.diagnostics = r[keys::kDiagnostics];
    flatten_numbers(r[keys::kDiagnostics], keys::kDiagnostics, out.metrics);
  }
  if (r.contains(keys::kWarnings) && r[keys::kWarnings].is_array()) out.warnings = r[keys::kWarnings];
  if (r.contains(keys::kProvenance) && r[keys::kProvenance].is_object())
    out.provenance = r[keys::kProvenance];
  read.result = std::move(out);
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

}  // namespace twinmix::orchestrator
