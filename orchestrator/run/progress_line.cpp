#include "orchestrator/run/progress_line.h"

#include <cmath>

namespace twinmix::orchestrator {

std::optional<ProgressUpdate> parse_progress_line(const std::string& line) {
  const auto start = line.find_first_not_of(" \t");
  if (start == std::string::npos || line[start] != '{') return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (!j.is_object() || j.value("event", std::string()) != "progress") return std::nullopt;
  auto number = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number()) return 0.0;
    const double v = it->get<double>();
    return std::isfinite(v) ? v : 0.0;
  };
  ProgressUpdate p;
  p.sim_time_s = number("t_s");
  p.end_time_s = number("end_s");
  p.step = std::int64_t(number("step"));
  p.elapsed_s = number("wall_s");
  p.eta_s = number("eta_s");
  return p;
}

}  // namespace twinmix::orchestrator
