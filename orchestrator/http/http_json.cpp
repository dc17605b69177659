#include "orchestrator/http/http_json.h"

#include <cstdio>

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

template <typename T>
json optional_json(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

json counts_json(const StatusCounts& c) {
  return {{"queued", c.queued},       {"running", c.running},     {"completed", c.completed},
          {"failed", c.failed},       {"unstable", c.unstable},   {"cancelled", c.cancelled},
          {"total", c.total()}};
}

std::string study_state(const StudyStatus& s) {
  if (s.study.cancelled_at) return "cancelled";
  if (s.counts.running > 0) return "running";
  if (s.counts.queued > 0) return "queued";
  if (s.counts.failed > 0 || s.counts.cancelled > 0) return "failed";
  if (s.counts.unstable > 0) return "unstable";
  return "completed";
}

// The progress a dashboard draws: a finished result is complete, a failed run counts nothing.
double display_progress(const RunRecord& r) {
  if (r.status == RunStatus::Completed || r.status == RunStatus::Unstable) return 1.0;
  return r.progress;
}

json error_indicators(const std::vector<std::pair<std::string, std::optional<double>>>& metrics) {
  const std::string prefix = "error_indicators.";
  json out = json::object();
  for (const auto& [name, value] : metrics) {
    if (name.compare(0, prefix.size(), prefix) == 0)
      out[name.substr(prefix.size())] = optional_json(value);
  }
  return out;
}

std::string number_cell(const std::optional<double>& v) {
  if (!v) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", *v);
  return buffer;
}

}  // namespace

json study_status_json(const StudyStatus& s) {
  const StudyRecord& st = s.study;
  return {{"study_id", st.study_id},
          {"name", st.name},
          {"description", st.description},
          {"tier", st.tier},
          {"model_version", st.model_version},
          {"parameter_names", st.parameter_names},
          {"submitted_at", st.submitted_at},
          {"cancelled_at", optional_json(st.cancelled_at)},
          {"state", study_state(s)},
          {"counts", counts_json(s.counts)},
          {"progress", s.progress},
          {"eta_s", optional_json(s.eta_s)}};
}

json study_run_json(const StudyRunRecord& row) {
  const RunRecord& r = row.run;
  return {{"point", row.point},
          {"parameters", row.parameters},
          {"run_id", r.run_id},
          {"status", to_string(r.status)},
          {"progress", display_progress(r)},
          {"attempt", r.attempt},
          {"failures", r.failures},
          {"sim_time_s", optional_json(r.sim_time_s)},
          {"end_time_s", optional_json(r.end_time_s)},
          {"eta_s", optional_json(r.eta_s)},
          {"elapsed_s", optional_json(r.elapsed_s)},
          {"wall_seconds", optional_json(r.wall_seconds)},
          {"particles_fluid", optional_json(r.particles_fluid)},
          {"error", r.error},
          {"warnings", r.warnings.is_null() ? json::array() : r.warnings},
          {"started_at", optional_json(r.started_at)},
          {"finished_at", optional_json(r.finished_at)}};
}

json run_detail_json(const StoreReader& store, const RunRecord& r) {
  const auto metrics = store.metrics(r.run_id);
  json metric_map = json::object();
  for (const auto& [name, value] : metrics) metric_map[name] = optional_json(value);
  json mixing = json::object();
  for (const auto& [volume, f] : store.mixing_figures(r.run_id)) {
    mixing[volume] = {{"final_t_s", optional_json(f.final_t_s)},
                      {"final_m", optional_json(f.final_m)},
                      {"t_m08_s", optional_json(f.t_m08_s)},
                      {"t_m09_s", optional_json(f.t_m09_s)}};
  }
  json points = json::array();
  for (const auto& [study_id, point] : store.points_of_run(r.run_id))
    points.push_back({{"study_id", study_id}, {"point", point}});
  return {{"run_id", r.run_id},
          {"model_version", r.model_version},
          {"status", to_string(r.status)},
          {"progress", display_progress(r)},
          {"attempt", r.attempt},
          {"failures", r.failures},
          {"max_attempts", r.max_attempts},
          {"sim_time_s", optional_json(r.sim_time_s)},
          {"end_time_s", optional_json(r.end_time_s)},
          {"step", optional_json(r.step)},
          {"eta_s", optional_json(r.eta_s)},
          {"elapsed_s", optional_json(r.elapsed_s)},
          {"backend", r.backend},
          {"job", r.job},
          {"particles", {{"fluid", optional_json(r.particles_fluid)},
                         {"wall", optional_json(r.particles_wall)}}},
          {"steps", optional_json(r.steps)},
          {"time_s", optional_json(r.time_s)},
          {"wall_seconds", optional_json(r.wall_seconds)},
          {"exit_code", optional_json(r.exit_code)},
          {"exit_signal", optional_json(r.exit_signal)},
          {"error", r.error},
          {"warnings", r.warnings.is_null() ? json::array() : r.warnings},
          {"diagnostics", r.diagnostics.is_null() ? json::object() : r.diagnostics},
          {"error_indicators", error_indicators(metrics)},
          {"metrics", metric_map},
          {"mixing", mixing},
          {"scene", r.scene},
          {"provenance", store.provenance(r.run_id)},
          {"studies", points},
          {"created_at", r.created_at},
          {"started_at", optional_json(r.started_at)},
          {"finished_at", optional_json(r.finished_at)},
          {"updated_at", r.updated_at}};
}

json curves_json(const std::map<std::string, Curve>& curves) {
  json out = {{"t_s", json::array()}};
  for (const auto& [volume, curve] : curves) {
    if (out["t_s"].empty()) out["t_s"] = curve.t_s;
    json values = json::array();
    for (const auto& m : curve.m) values.push_back(optional_json(m));
    out["volume_" + volume] = values;
  }
  return out;
}

std::string curves_csv(const std::map<std::string, Curve>& curves) {
  std::string out = "t_s";
  std::vector<double> t;
  for (const auto& [volume, curve] : curves) {
    out += ",volume_" + volume;
    if (t.empty()) t = curve.t_s;
  }
  out += "\n";
  for (std::size_t i = 0; i < t.size(); ++i) {
    out += number_cell(t[i]);
    for (const auto& [volume, curve] : curves)
      out += "," + (i < curve.m.size() ? number_cell(curve.m[i]) : std::string());
    out += "\n";
  }
  return out;
}

json event_json(const EventRecord& e) {
  return {{"event_id", e.event_id},
          {"at", e.at},
          {"study_id", optional_json(e.study_id)},
          {"run_id", optional_json(e.run_id)},
          {"attempt", optional_json(e.attempt)},
          {"kind", e.kind},
          {"message", e.message},
          {"detail", e.detail}};
}

}  // namespace twinmix::orchestrator
