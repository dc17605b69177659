// The writes of a run's life: submission, claim, progress, failure, result, cancellation and
// recovery. Each public call is one transaction.
#include <set>

#include "orchestrator/store/clock.h"
#include "orchestrator/store/store.h"
#include "orchestrator/store/volume.h"
#include "orchestrator/study/canonical_json.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

std::string dump(const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); }

}  // namespace

std::int64_t Store::next_queue_seq() {
  auto s = db_->prepare("SELECT COALESCE(MAX(queue_seq), 0) + 1 FROM runs");
  s.step();
  return s.integer(0);
}

// One distinct run of a submitted study: new -> queued; failed or cancelled -> queued again.
void Store::submit_run(const StudyPoint& point, const ExpandedStudy& study, int max_attempts,
                       const std::string& now, std::int64_t& seq, SubmitOutcome& out) {
  auto insert = db_->prepare(
      "INSERT OR IGNORE INTO runs (run_id, model_version, scene_json, status, max_attempts, "
      "queue_seq, created_at, updated_at) VALUES (?, ?, ?, 'queued', ?, ?, ?, ?)");
  insert.bind(1, point.run_id).bind(2, study.model_version).bind(3, canonical_json(point.scene));
  insert.bind(4, max_attempts).bind(5, seq).bind(6, now).bind(7, now).run();
  if (db_->changes() == 1) {
    ++seq;
    ++out.queued;
    return;
  }
  auto status = db_->prepare("SELECT status FROM runs WHERE run_id = ?");
  status.bind(1, point.run_id).step();
  switch (parse_run_status(status.text(0)).value_or(RunStatus::Failed)) {
    case RunStatus::Completed:
    case RunStatus::Unstable:
      ++out.reused;
      return;
    case RunStatus::Queued:
    case RunStatus::Running:
      ++out.active;
      return;
    case RunStatus::Failed:
    case RunStatus::Cancelled:
      break;
  }
  auto requeue = db_->prepare(
      "UPDATE runs SET status = 'queued', failures = 0, max_attempts = ?, queue_seq = ?, "
      "progress = 0, updated_at = ? WHERE run_id = ?");
  requeue.bind(1, max_attempts).bind(2, seq++).bind(3, now).bind(4, point.run_id).run();
  insert_event("requeued", "queued again by a new submission", study.study_id, point.run_id,
               std::nullopt, nullptr);
  ++out.requeued;
}

SubmitOutcome Store::submit(const ExpandedStudy& study, int max_attempts) {
  std::lock_guard lock(mutex_);
  if (!study.ok() || study.study_id.empty()) {
    throw StoreError("refusing to store a study that did not validate", SQLITE_MISUSE);
  }
  Transaction tx(*db_);
  const std::string now = iso_now();
  SubmitOutcome out;
  out.study_id = study.study_id;
  {
    auto s = db_->prepare(
        "INSERT OR IGNORE INTO studies (study_id, name, description, tier, model_version, "
        "spec_json, parameters_json, submitted_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, study.study_id).bind(2, study.name).bind(3, study.description).bind(4, study.tier);
    s.bind(5, study.model_version).bind(6, canonical_json(study.spec));
    s.bind(7, dump(json(study.parameter_names))).bind(8, now);
    s.run();
    out.existed = db_->changes() == 0;
  }
  if (out.existed) {
    auto s = db_->prepare("UPDATE studies SET cancelled_at = NULL WHERE study_id = ?");
    s.bind(1, study.study_id).run();
  }
  std::set<std::string> seen;
  std::int64_t seq = next_queue_seq();
  for (const auto& point : study.points) {
    if (seen.insert(point.run_id).second) {
      ++out.runs;
      submit_run(point, study, max_attempts, now, seq, out);
    }
    auto s = db_->prepare(
        "INSERT OR IGNORE INTO study_runs (study_id, point, run_id, parameters_json) "
        "VALUES (?, ?, ?, ?)");
    s.bind(1, study.study_id).bind(2, point.index).bind(3, point.run_id);
    s.bind(4, dump(point.parameters)).run();
  }
  create_study_view(study);
  insert_event("submitted",
               std::to_string(out.runs) + " runs: " + std::to_string(out.queued) + " new, " +
                   std::to_string(out.requeued) + " requeued, " + std::to_string(out.reused) +
                   " reused, " + std::to_string(out.active) + " already queued or running",
               study.study_id, std::nullopt, std::nullopt,
               {{"tier", study.tier}, {"existed", out.existed}});
  tx.commit();
  return out;
}

CancelOutcome Store::cancel_study(const std::string& study_id) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  CancelOutcome out;
  const std::string now = iso_now();
  {
    auto s = db_->prepare(
        "UPDATE studies SET cancelled_at = COALESCE(cancelled_at, ?) "
        "WHERE study_id = ?");
    s.bind(1, now).bind(2, study_id).run();
    out.found = db_->changes() == 1;
  }
  if (!out.found) return out;
  // Unfinished runs of this study that no other study still waiting for results needs.
  auto s = db_->prepare(
      "SELECT r.run_id, r.status, r.attempt FROM runs r WHERE r.status IN ('queued', 'running') "
      "AND r.run_id IN (SELECT run_id FROM study_runs WHERE study_id = ?1) "
      "AND NOT EXISTS (SELECT 1 FROM study_runs o JOIN studies st ON st.study_id = o.study_id "
      "WHERE o.run_id = r.run_id AND o.study_id <> ?1 AND st.cancelled_at IS NULL)");
  s.bind(1, study_id);
  std::vector<std::tuple<std::string, bool, int>> runs;  // run id, running, attempt
  while (s.step())
    runs.emplace_back(s.text(0), parse_run_status(s.text(1)) == RunStatus::Running, int(s.integer(2)));
  for (const auto& [run_id, running, attempt] : runs) {
    auto u = db_->prepare(
        "UPDATE runs SET status = 'cancelled', finished_at = ?, "
        "updated_at = ? WHERE run_id = ?");
    u.bind(1, now).bind(2, now).bind(3, run_id).run();
    if (running) {
      out.cancelled_running.emplace_back(run_id, attempt);
    } else {
      ++out.cancelled_queued;
    }
    insert_event("cancelled", "cancelled with its study", study_id, run_id,
                 running ? std::optional<int>(attempt) : std::nullopt, nullptr);
  }
  insert_event("study_cancelled", std::to_string(runs.size()) + " unfinished runs cancelled",
               study_id, std::nullopt, std::nullopt, nullptr);
  tx.commit();
  return out;
}

std::optional<ClaimedRun> Store::claim_next(const std::string& backend,
                                            const std::string& only_study_id) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  ClaimedRun claim;
  {
    auto s = db_->prepare(
        "SELECT run_id, attempt, scene_json FROM runs WHERE status = 'queued' AND (?1 = '' OR "
        "run_id IN (SELECT run_id FROM study_runs WHERE study_id = ?1)) "
        "ORDER BY queue_seq LIMIT 1");
    s.bind(1, only_study_id);
    if (!s.step()) return std::nullopt;
    claim.run_id = s.text(0);
    claim.attempt = int(s.integer(1)) + 1;
    claim.scene = json::parse(s.text(2));
  }
  const std::string now = iso_now();
  auto u = db_->prepare(
      "UPDATE runs SET status = 'running', attempt = ?, progress = 0, sim_time_s = NULL, "
      "end_time_s = NULL, step = NULL, eta_s = NULL, elapsed_s = NULL, backend = ?, job = NULL, "
      "exit_code = NULL, exit_signal = NULL, error = NULL, started_at = ?, finished_at = NULL, "
      "updated_at = ? WHERE run_id = ?");
  u.bind(1, claim.attempt).bind(2, backend).bind(3, now).bind(4, now).bind(5, claim.run_id).run();
  insert_event("started", "attempt " + std::to_string(claim.attempt) + " on " + backend,
               std::nullopt, claim.run_id, claim.attempt, nullptr);
  tx.commit();
  return claim;
}

void Store::set_job(const std::string& run_id, int attempt, const std::string& job) {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare("UPDATE runs SET job = ? WHERE run_id = ? AND attempt = ?");
  s.bind(1, job).bind(2, run_id).bind(3, attempt).run();
}

bool Store::record_progress(const std::string& run_id, int attempt, const ProgressUpdate& p) {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "UPDATE runs SET progress = ?, sim_time_s = ?, end_time_s = ?, step = ?, eta_s = ?, "
      "elapsed_s = ?, updated_at = ? WHERE run_id = ? AND attempt = ? AND status = 'running'");
  const double fraction =
      p.end_time_s > 0 ? std::min(1.0, std::max(0.0, p.sim_time_s / p.end_time_s)) : 0.0;
  s.bind(1, fraction).bind(2, p.sim_time_s).bind(3, p.end_time_s).bind(4, p.step);
  s.bind(5, p.eta_s).bind(6, p.elapsed_s).bind(7, iso_now()).bind(8, run_id).bind(9, attempt);
  s.run();
  return db_->changes() == 1;
}

RunStatus Store::record_failure(const std::string& run_id, int attempt, const Failure& failure,
                                const json& provenance) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  auto q = db_->prepare(
      "SELECT status, attempt, failures, max_attempts, queue_seq FROM runs "
      "WHERE run_id = ?");
  q.bind(1, run_id);
  if (!q.step()) return RunStatus::Failed;
  const RunStatus current = parse_run_status(q.text(0)).value_or(RunStatus::Failed);
  if (current != RunStatus::Running || q.integer(1) != attempt) return current;
  const int failures = int(q.integer(2)) + 1;
  const bool retry = failures < int(q.integer(3));
  // A retry goes to the back of the queue, so that the other runs carry on first.
  const std::int64_t queue_seq = retry ? next_queue_seq() : q.integer(4);
  const std::string now = iso_now();
  auto u = db_->prepare(
      "UPDATE runs SET status = ?, failures = ?, queue_seq = ?, exit_code = ?, exit_signal = ?, "
      "error = ?, finished_at = ?, updated_at = ? WHERE run_id = ?");
  u.bind(1, to_string(retry ? RunStatus::Queued : RunStatus::Failed)).bind(2, failures).bind(3, queue_seq);
  u.bind(4, failure.exit_code).bind(5, failure.signal).bind(6, failure.error);
  u.bind(7, now).bind(8, now).bind(9, run_id).run();
  json detail = failure.detail;
  if (failure.exit_code) detail["exit_code"] = *failure.exit_code;
  if (failure.signal) detail["signal"] = *failure.signal;
  insert_event(retry ? "retry" : "failed",
               "attempt " + std::to_string(attempt) + " failed: " + failure.error +
                   (retry ? "; queued again" : "; no attempts left"),
               std::nullopt, run_id, attempt, detail);
  insert_provenance(run_id, attempt, provenance);
  tx.commit();
  return retry ? RunStatus::Queued : RunStatus::Failed;
}

bool Store::import_result(const std::string& run_id, int attempt, const RunResult& r,
                          const json& provenance) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  {
    auto q = db_->prepare(
        "SELECT 1 FROM runs WHERE run_id = ? AND attempt = ? AND "
        "status = 'running'");
    q.bind(1, run_id).bind(2, attempt);
    if (!q.step()) return false;
  }
  const std::string now = iso_now();
  const RunStatus status = run_status_of(r.status);
  const bool completed = status == RunStatus::Completed;
  {
    auto u = db_->prepare(
        "UPDATE runs SET status = ?, progress = CASE WHEN ? THEN 1 ELSE progress END, "
        "particles_fluid = ?, particles_wall = ?, steps = ?, time_s = ?, wall_seconds = ?, "
        "error = ?, warnings_json = ?, diagnostics_json = ?, exit_code = NULL, exit_signal = NULL, "
        "eta_s = 0, finished_at = ?, updated_at = ? WHERE run_id = ?");
    const auto fluid = r.particles ? std::optional(r.particles->fluid) : std::nullopt;
    const auto wall = r.particles ? std::optional(r.particles->wall) : std::nullopt;
    u.bind(1, to_string(status)).bind(2, completed).bind(3, fluid).bind(4, wall);
    u.bind(5, r.steps).bind(6, r.time_s).bind(7, r.wall_seconds);
    if (completed) {
      u.bind_null(8);
    } else {
      u.bind(8, r.error);
    }
    u.bind(9, dump(json(r.warnings))).bind(10, dump(r.diagnostics)).bind(11, now).bind(12, now);
    u.bind(13, run_id).run();
  }
  for (const char* table :
       {"DELETE FROM curves WHERE run_id = ?", "DELETE FROM metrics WHERE run_id = ?"}) {
    auto d = db_->prepare(table);
    d.bind(1, run_id).run();
  }
  auto c = db_->prepare("INSERT INTO curves (run_id, volume, idx, t_s, m) VALUES (?, ?, ?, ?, ?)");
  for (const auto& [volume, series] :
       {std::pair{Volume::One, &r.curves.volume_one}, std::pair{Volume::Two, &r.curves.volume_two}}) {
    for (std::size_t i = 0; i < series->size(); ++i) {
      c.reset();
      c.bind(1, run_id).bind(2, word(volume)).bind(3, i).bind(4, r.curves.t_s[i]).bind(5, (*series)[i]).run();
    }
  }
  auto m = db_->prepare("INSERT OR REPLACE INTO metrics (run_id, name, value) VALUES (?, ?, ?)");
  auto metric = [&](const std::string& name, std::optional<double> value) {
    if (!value) return;
    m.reset();
    m.bind(1, run_id).bind(2, name).bind(3, *value).run();
  };
  for (const auto& [name, value] : metrics_of(r)) metric(name, value);
  metric("wall_seconds", r.wall_seconds);
  metric("time_s", r.time_s);
  if (r.steps) metric("steps", double(*r.steps));
  insert_provenance(run_id, attempt, provenance);
  insert_event(completed ? "completed" : "unstable",
               completed ? "result imported" : "unstable: " + r.error, std::nullopt, run_id,
               attempt, nullptr);
  tx.commit();
  return true;
}

void Store::record_cancelled_attempt(const std::string& run_id, int attempt,
                                     const json& provenance) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  insert_provenance(run_id, attempt, provenance);
  insert_event("stopped", "the cancelled run's process has ended", std::nullopt, run_id, attempt,
               nullptr);
  tx.commit();
}

std::vector<ClaimedRun> Store::running_runs() const {
  std::lock_guard lock(mutex_);
  auto s = db_->prepare(
      "SELECT run_id, attempt, scene_json FROM runs WHERE status = 'running' "
      "ORDER BY queue_seq");
  std::vector<ClaimedRun> out;
  while (s.step()) out.push_back({s.text(0), int(s.integer(1)), json::parse(s.text(2))});
  return out;
}

void Store::requeue_interrupted(const std::string& run_id, int attempt, const std::string& why) {
  std::lock_guard lock(mutex_);
  Transaction tx(*db_);
  auto u = db_->prepare(
      "UPDATE runs SET status = 'queued', progress = 0, updated_at = ? "
      "WHERE run_id = ? AND attempt = ? AND status = 'running'");
  u.bind(1, iso_now()).bind(2, run_id).bind(3, attempt).run();
  if (db_->changes() == 1) {
    insert_event("requeued", why, std::nullopt, run_id, attempt, nullptr);
  }
  tx.commit();
}

}  // namespace twinmix::orchestrator
