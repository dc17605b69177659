// The reads of the store.
#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

constexpr const char* kRunColumns =
    "r.run_id, r.model_version, r.scene_json, r.status, r.attempt, r.failures, r.max_attempts, "
    "r.progress, r.sim_time_s, r.end_time_s, r.eta_s, r.elapsed_s, r.step, r.backend, r.job, "
    "r.particles_fluid, r.particles_wall, r.steps, r.time_s, r.wall_seconds, r.exit_code, "
    "r.exit_signal, r.error, r.warnings_json, r.diagnostics_json, r.created_at, r.started_at, "
    "r.finished_at, r.updated_at";
constexpr int kRunColumnCount = 29;

json parse_or(const std::optional<std::string>& text, json fallback) {
  if (!text) return fallback;
  json v = json::parse(*text, nullptr, false);
  return v.is_discarded() ? fallback : v;
}

StudyRecord read_study(const Statement& s, int first) {
  StudyRecord r;
  r.study_id = s.text(first);
  r.name = s.text(first + 1);
  r.description = s.text(first + 2);
  r.tier = s.text(first + 3);
  r.model_version = s.text(first + 4);
  r.spec = parse_or(s.text(first + 5), json::object());
  for (const auto& name : parse_or(s.text(first + 6), json::array())) {
    if (name.is_string()) r.parameter_names.push_back(name.get<std::string>());
  }
  r.submitted_at = s.text(first + 7);
  r.cancelled_at = s.optional_text(first + 8);
  return r;
}

constexpr const char* kStudyColumns =
    "s.study_id, s.name, s.description, s.tier, s.model_version, s.spec_json, "
    "s.parameters_json, s.submitted_at, s.cancelled_at";

}  // namespace

RunRecord StoreReader::read_run(Statement& s) const {
  RunRecord r;
  r.run_id = s.text(0);
  r.model_version = s.text(1);
  r.scene = parse_or(s.text(2), json::object());
  r.status = parse_run_status(s.text(3)).value_or(RunStatus::Failed);
  r.attempt = int(s.integer(4));
  r.failures = int(s.integer(5));
  r.max_attempts = int(s.integer(6));
  r.progress = s.real(7);
  r.sim_time_s = s.optional_real(8);
  r.end_time_s = s.optional_real(9);
  r.eta_s = s.optional_real(10);
  r.elapsed_s = s.optional_real(11);
  r.step = s.optional_integer(12);
  r.backend = s.text(13);
  r.job = s.text(14);
  r.particles_fluid = s.optional_integer(15);
  r.particles_wall = s.optional_integer(16);
  r.steps = s.optional_integer(17);
  r.time_s = s.optional_real(18);
  r.wall_seconds = s.optional_real(19);
  r.exit_code = s.optional_integer(20);
  r.exit_signal = s.optional_integer(21);
  r.error = s.text(22);
  r.warnings = parse_or(s.optional_text(23), json::array());
  r.diagnostics = parse_or(s.optional_text(24), json::object());
  r.created_at = s.text(25);
  r.started_at = s.optional_text(26);
  r.finished_at = s.optional_text(27);
  r.updated_at = s.text(28);
  return r;
}

std::optional<StudyRecord> StoreReader::find_study(const std::string& id_or_name) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(std::string("SELECT ") + kStudyColumns +
                        " FROM studies s WHERE s.study_id = ?1 OR s.name = ?1 "
                        "ORDER BY s.study_id = ?1 DESC, s.submitted_at DESC LIMIT 1");
  s.bind(1, id_or_name);
  if (!s.step()) return std::nullopt;
  return read_study(s, 0);
}

std::vector<StudyStatus> StoreReader::studies() const {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mutex_);
    auto s = db_->prepare("SELECT study_id FROM studies ORDER BY submitted_at, study_id");
    while (s.step()) ids.push_back(s.text(0));
  }
  std::vector<StudyStatus> out;
  for (const auto& id : ids) {
    if (auto status = study_status(id)) out.push_back(std::move(*status));
  }
  return out;
}

std::optional<StudyStatus> StoreReader::study_status(const std::string& study_id) const {
  std::lock_guard lock(mutex_);
  auto s =
      db_->prepare(std::string("SELECT ") + kStudyColumns + " FROM studies s WHERE s.study_id = ?");
  s.bind(1, study_id);
  if (!s.step()) return std::nullopt;
  StudyStatus out;
  out.study = read_study(s, 0);
  // Distinct runs: two points with the same scene are one run.
  auto c = db_->prepare(
      "SELECT r.status, COUNT(*), SUM(r.progress), MAX(CASE WHEN r.status = 'running' THEN "
      "r.eta_s END) FROM runs r WHERE r.run_id IN (SELECT run_id FROM study_runs WHERE "
      "study_id = ?) GROUP BY r.status");
  c.bind(1, study_id);
  double progress = 0;
  while (c.step()) {
    const int n = int(c.integer(1));
    const RunStatus status = parse_run_status(c.text(0)).value_or(RunStatus::Failed);
    switch (status) {
      case RunStatus::Queued:
        out.counts.queued = n;
        break;
      case RunStatus::Running:
        out.counts.running = n;
        break;
      case RunStatus::Completed:
        out.counts.completed = n;
        break;
      case RunStatus::Failed:
        out.counts.failed = n;
        break;
      case RunStatus::Unstable:
        out.counts.unstable = n;
        break;
      case RunStatus::Cancelled:
        out.counts.cancelled = n;
        break;
    }
    // A cancelled run counts with the progress it had made (issue 22: it counted as done).
    progress += is_finished(status) && status != RunStatus::Cancelled ? n : c.real(2);
    if (auto eta = c.optional_real(3)) out.eta_s = eta;
  }
  if (out.counts.total() > 0) out.progress = progress / out.counts.total();
  return out;
}

std::vector<StudyRunRecord> StoreReader::study_runs(const std::string& study_id) const {
  return study_runs(study_id, 0, 0);
}

std::size_t StoreReader::study_run_count(const std::string& study_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("SELECT COUNT(*) FROM study_runs WHERE study_id = ?");
  s.bind(1, study_id);
  return s.step() ? std::size_t(s.integer(0)) : 0;
}

std::vector<StudyRunRecord> StoreReader::study_runs(const std::string& study_id, std::size_t offset,
                                              std::size_t limit) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(std::string("SELECT ") + kRunColumns +
                        ", sr.point, sr.parameters_json FROM study_runs sr JOIN runs r ON "
                        "r.run_id = sr.run_id WHERE sr.study_id = ? ORDER BY sr.point "
                        "LIMIT ? OFFSET ?");
  s.bind(1, study_id).bind(2, limit ? std::int64_t(limit) : std::int64_t(-1)).bind(3, std::int64_t(offset));
  std::vector<StudyRunRecord> out;
  while (s.step()) {
    StudyRunRecord rec;
    rec.run = read_run(s);
    rec.point = std::size_t(s.integer(kRunColumnCount));
    rec.parameters = parse_or(s.text(kRunColumnCount + 1), json::object());
    out.push_back(std::move(rec));
  }
  return out;
}

std::optional<RunRecord> StoreReader::run(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(std::string("SELECT ") + kRunColumns + " FROM runs r WHERE r.run_id = ?");
  s.bind(1, run_id);
  if (!s.step()) return std::nullopt;
  return read_run(s);
}

std::vector<std::string> StoreReader::run_ids_with_prefix(const std::string& prefix,
                                                    std::size_t limit) const {
  std::lock_guard lock(mutex_);
  // Hex digits sort below 'g': [prefix, prefix + "g") holds exactly the ids with that prefix.
  auto s = db_->prepare(
      "SELECT run_id FROM runs WHERE run_id >= ? AND run_id < ? "
      "ORDER BY run_id LIMIT ?");
  s.bind(1, prefix).bind(2, prefix + "g").bind(3, limit);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

std::vector<std::pair<std::string, std::size_t>> StoreReader::points_of_run(
    const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "SELECT study_id, point FROM study_runs WHERE run_id = ? "
      "ORDER BY study_id, point");
  s.bind(1, run_id);
  std::vector<std::pair<std::string, std::size_t>> out;
  while (s.step()) out.emplace_back(s.text(0), std::size_t(s.integer(1)));
  return out;
}

bool StoreReader::is_running(const std::string& run_id, int attempt) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "SELECT 1 FROM runs WHERE run_id = ? AND attempt = ? AND "
      "status = 'running'");
  s.bind(1, run_id).bind(2, attempt);
  return s.step();
}

std::map<std::string, Curve> StoreReader::curves(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("SELECT volume, t_s, m FROM curves WHERE run_id = ? ORDER BY volume, idx");
  s.bind(1, run_id);
  std::map<std::string, Curve> out;
  while (s.step()) {
    Curve& c = out[s.text(0)];
    c.t_s.push_back(s.real(1));
    c.m.push_back(s.optional_real(2));
  }
  return out;
}

std::map<std::string, MixingFigures> StoreReader::mixing_figures(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "SELECT f.volume, f.final_t_s, f.final_m, t.t_m08_s, t.t_m09_s FROM run_final_mixing f "
      "LEFT JOIN run_mixing_times t ON t.run_id = f.run_id AND t.volume = f.volume "
      "WHERE f.run_id = ? ORDER BY f.volume");
  s.bind(1, run_id);
  std::map<std::string, MixingFigures> out;
  while (s.step()) {
    out[s.text(0)] = {s.optional_real(1), s.optional_real(2), s.optional_real(3),
                      s.optional_real(4)};
  }
  return out;
}

std::vector<std::pair<std::string, std::optional<double>>> StoreReader::metrics(
    const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("SELECT name, value FROM metrics WHERE run_id = ? ORDER BY name");
  s.bind(1, run_id);
  std::vector<std::pair<std::string, std::optional<double>>> out;
  while (s.step()) out.emplace_back(s.text(0), s.optional_real(1));
  return out;
}

std::vector<json> StoreReader::provenance(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("SELECT detail_json FROM provenance WHERE run_id = ? ORDER BY attempt");
  s.bind(1, run_id);
  std::vector<json> out;
  while (s.step()) out.push_back(parse_or(s.text(0), json::object()));
  return out;
}

std::vector<EventRecord> StoreReader::events(std::int64_t after_event_id, std::size_t limit,
                                       const std::optional<std::string>& run_id) const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "SELECT event_id, at, study_id, run_id, attempt, kind, message, detail_json FROM events "
      "WHERE event_id > ? AND (?2 IS NULL OR run_id = ?2) ORDER BY event_id LIMIT ?3");
  s.bind(1, after_event_id).bind(2, run_id).bind(3, limit);
  std::vector<EventRecord> out;
  while (s.step()) {
    EventRecord e;
    e.event_id = s.integer(0);
    e.at = s.text(1);
    e.study_id = s.optional_text(2);
    e.run_id = s.optional_text(3);
    e.attempt = s.optional_integer(4);
    e.kind = s.text(5);
    e.message = s.text(6);
    e.detail = parse_or(s.optional_text(7), nullptr);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace twinmix::orchestrator
