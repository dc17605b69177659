#include "orchestrator/store/result_file.h"

#include <fstream>
#include <sstream>

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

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
  if (!curves.contains("t_s")) return curves.empty() ? "" : "curves: no t_s";
  if (!curves["t_s"].is_array()) return "curves.t_s: expected a list of numbers";
  for (const auto& t : curves["t_s"]) {
    if (!t.is_number()) return "curves.t_s: expected a list of numbers";
    out.t_s.push_back(t.get<double>());
  }
  for (const auto& [name, volume] : {std::pair{"one", "volume_one"}, {"two", "volume_two"}}) {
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
  RunResult out;
  const std::string status = r.value("status", std::string());
  if (status == "completed") {
    out.status = RunStatus::Completed;
  } else if (status == "unstable") {
    out.status = RunStatus::Unstable;
  } else if (status == "failed") {
    out.status = RunStatus::Failed;
  } else {
    read.error = "result.json: status \"" + status + "\" is not completed, unstable or failed";
    return read;
  }
  if (r.contains("error"))
    out.error = r["error"].is_string() ? r["error"].get<std::string>() : r["error"].dump();
  if (r.contains("scene")) out.scene = r["scene"];
  if (r.contains("particles") && r["particles"].is_object()) {
    out.particles_fluid = integer_at(r["particles"], "fluid");
    out.particles_wall = integer_at(r["particles"], "wall");
  }
  out.steps = integer_at(r, "steps");
  out.time_s = number_at(r, "time_s");
  out.wall_seconds = number_at(r, "wall_seconds");
  if (r.contains("curves")) {
    const std::string error = read_curves(r["curves"], out);
    if (!error.empty()) {
      read.error = "result.json: " + error;
      return read;
    }
  }
  if (r.contains("error_indicators"))
    flatten_numbers(r["error_indicators"], "error_indicators", out.metrics);
  if (r.contains("diagnostics")) {
    out.diagnostics = r["diagnostics"];
    flatten_numbers(r["diagnostics"], "diagnostics", out.metrics);
  }
  if (r.contains("warnings") && r["warnings"].is_array()) out.warnings = r["warnings"];
  if (r.contains("provenance") && r["provenance"].is_object()) out.provenance = r["provenance"];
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
