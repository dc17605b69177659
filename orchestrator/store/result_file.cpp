#include "orchestrator/store/result_file.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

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

}  // namespace

RunStatus run_status_of(run::result::Status status) {
  switch (status) {
    case run::result::Status::Completed: return RunStatus::Completed;
    case run::result::Status::Unstable: return RunStatus::Unstable;
    case run::result::Status::Failed: break;
  }
  return RunStatus::Failed;
}

std::vector<std::pair<std::string, double>> metrics_of(const RunResult& result) {
  std::vector<std::pair<std::string, double>> out;
  flatten_numbers(result.error_indicators, "error_indicators", out);
  flatten_numbers(result.diagnostics, "diagnostics", out);
  return out;
}

}  // namespace twinmix::orchestrator
