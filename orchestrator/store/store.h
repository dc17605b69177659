// The SQLite store of studies, runs and their results: one database file in WAL mode with a busy
// timeout and a versioned schema (schema.h). docs/database.md describes the tables and views.
//
// Two sides: StoreReader holds every query and opens the file read-only (the HTTP handlers, the
// trend checker, export, the CLI's reports); Store is a StoreReader that also writes (submission,
// the run lifecycle), for the Scheduler, which is the only writer (it holds <db>.lock). Readers
// are never blocked by the writer's transactions (WAL), and code that only reads takes a
// const StoreReader&.
//
// Thread safety: every method may be called from any thread; one connection per object, used
// under an internal mutex, so calls are serialised. Failures of SQLite (locked, disk full,
// corrupt) are thrown as StoreError; every write is one transaction, so a failed call leaves the
// database as it was.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "orchestrator/store/result_file.h"
#include "orchestrator/store/volume.h"
#include "orchestrator/store/run_status.h"
#include "orchestrator/store/sqlite.h"
#include "orchestrator/study/study.h"

namespace twinmix::orchestrator {

struct StudyRecord {
  std::string study_id, name, description, tier, model_version;
  nlohmann::json spec;
  std::vector<std::string> parameter_names;
  std::string submitted_at;
  std::optional<std::string> cancelled_at;
};

struct StatusCounts {
  int queued = 0, running = 0, completed = 0, failed = 0, unstable = 0, cancelled = 0;
  int total() const { return queued + running + completed + failed + unstable + cancelled; }
  bool settled() const { return queued == 0 && running == 0; }  // nothing left to run
};

struct StudyStatus {
  StudyRecord study;
  StatusCounts counts;
  double progress = 0;          // 0..1 over its runs, finished runs counting 1
  std::optional<double> eta_s;  // the longest ETA of its running runs
};

struct RunRecord {
  std::string run_id, model_version;
  nlohmann::json scene;
  RunStatus status = RunStatus::Queued;
  int attempt = 0, failures = 0, max_attempts = 0;
  double progress = 0;
  std::optional<double> sim_time_s, end_time_s, eta_s, elapsed_s;
  std::optional<std::int64_t> step;
  std::string backend, job;
  std::optional<std::int64_t> particles_fluid, particles_wall, steps;
  std::optional<double> time_s, wall_seconds;
  std::optional<std::int64_t> exit_code, exit_signal;
  std::string error;
  nlohmann::json warnings, diagnostics;
  std::string created_at;
  std::optional<std::string> started_at, finished_at;
  std::string updated_at;
};

struct StudyRunRecord {
  std::size_t point = 0;
  nlohmann::json parameters;
  RunRecord run;
};

struct Curve {
  std::vector<double> t_s;
  std::vector<std::optional<double>> m;
};

// The mixing figures of one volume (views run_final_mixing and run_mixing_times).
struct MixingFigures {
  std::optional<double> final_t_s, final_m, t_m08_s, t_m09_s;
};

struct EventRecord {
  std::int64_t event_id = 0;
  std::string at;
  std::optional<std::string> study_id, run_id;
  std::optional<std::int64_t> attempt;
  std::string kind, message;
  nlohmann::json detail;
};

struct SubmitOutcome {
  std::string study_id;
  bool existed = false;      // the same study (spec, tier, model) was submitted before
  std::size_t runs = 0;      // distinct runs of the study
  std::size_t queued = 0;    // new runs queued now
  std::size_t requeued = 0;  // failed or cancelled runs queued again
  std::size_t reused = 0;    // completed or unstable runs whose results are reused
  std::size_t active = 0;    // already queued or running (perhaps for another study)
  std::size_t started() const { return queued + requeued; }
};

struct CancelOutcome {
  bool found = false;
  std::size_t cancelled_queued = 0;
  std::vector<std::pair<std::string, int>> cancelled_running;  // (run id, attempt) to stop
};

// A run the scheduler has taken off the queue (or found running after a restart).
struct ClaimedRun {
  std::string run_id;
  int attempt = 0;
  nlohmann::json scene;
};

struct ProgressUpdate {
  double sim_time_s = 0, end_time_s = 0, elapsed_s = 0, eta_s = 0;
  std::int64_t step = 0;
};

struct Failure {
  std::optional<int> exit_code;
  std::optional<int> signal;
  std::string error;
  nlohmann::json detail = nlohmann::json::object();  // e.g. the last lines of the child's log
};

// Every query of the store, on a connection of its own.
class StoreReader {
 public:
  static constexpr std::chrono::milliseconds kDefaultBusyTimeout{10000};

  // Opens `path` read-only; requires the current schema (a Store migrates it). Throws StoreError.
  explicit StoreReader(std::string path, std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);
  virtual ~StoreReader();
  StoreReader(const StoreReader&) = delete;
  StoreReader& operator=(const StoreReader&) = delete;

  const std::string& path() const { return path_; }
  int schema_version() const;
  std::string integrity_check() const;  // "ok" when PRAGMA integrity_check finds nothing
  // PRAGMA data_version: changes when another connection, of this process or another, commits
  // to the database; while it stays the same, what this connection reads stays the same.
  std::int64_t data_version() const;

  // --- studies
  // By id, else the most recently submitted study of that name.
  std::optional<StudyRecord> find_study(const std::string& id_or_name) const;
  std::vector<StudyStatus> studies() const;
  std::optional<StudyStatus> study_status(const std::string& study_id) const;
  std::vector<StudyRunRecord> study_runs(const std::string& study_id) const;
  // Points [offset, offset + limit) of them, in point order (limit 0: to the end), read alone:
  // a page of a 10 000-run study costs a page.
  std::vector<StudyRunRecord> study_runs(const std::string& study_id, std::size_t offset,
                                         std::size_t limit) const;
  std::size_t study_run_count(const std::string& study_id) const;

  // --- runs and results
  std::optional<RunRecord> run(const std::string& run_id) const;
  // Whether the run is still running that attempt (false: cancelled from another process).
  bool is_running(const std::string& run_id, int attempt) const;
  // Run ids that start with `prefix` (lowercase hex), at most `limit` of them.
  std::vector<std::string> run_ids_with_prefix(const std::string& prefix, std::size_t limit) const;
  // (study id, point) of every study point that is this run.
  std::vector<std::pair<std::string, std::size_t>> points_of_run(const std::string& run_id) const;
  std::map<std::string, Curve> curves(const std::string& run_id) const;  // by volume
  std::map<std::string, MixingFigures> mixing_figures(const std::string& run_id) const;
  std::vector<std::pair<std::string, std::optional<double>>> metrics(
      const std::string& run_id) const;
  std::vector<nlohmann::json> provenance(const std::string& run_id) const;  // one per attempt
  std::vector<EventRecord> events(std::int64_t after_event_id, std::size_t limit,
                                  const std::optional<std::string>& run_id = std::nullopt) const;

 protected:
  // A writer's connection: read-write, in WAL mode.
  struct Writer {};
  StoreReader(std::string path, std::chrono::milliseconds busy_timeout, Writer);
  void check_schema() const;
  RunRecord read_run(Statement& s) const;

  std::string path_;
  std::unique_ptr<Database> db_;
  mutable std::mutex mutex_;
};

// The store's writer: submission and the life of runs, besides every query.
class Store : public StoreReader {
 public:
  // Creates the file and applies missing migrations. Throws StoreError.
  explicit Store(std::string path, std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);

  // --- studies
  // Records the study and its runs in one transaction: new runs are queued, completed and unstable
  // runs are reused, failed and cancelled ones are queued again with a fresh retry budget.
  SubmitOutcome submit(const ExpandedStudy& study, int max_attempts);
  // Cancels the study's unfinished runs that no other live study needs.
  CancelOutcome cancel_study(const std::string& study_id);

  // --- the life of a run (called by the Scheduler)
  // The queued run first in line; with a study id, the first of that study's runs (the others
  // wait for an orchestrator that serves them).
  std::optional<ClaimedRun> claim_next(const std::string& backend,
                                       const std::string& only_study_id = "");
  void set_job(const std::string& run_id, int attempt, const std::string& job);
  // False when the run is no longer running that attempt (cancelled meanwhile): stop it.
  bool record_progress(const std::string& run_id, int attempt, const ProgressUpdate& progress);
  // A failed attempt: queued again while failures < max_attempts, else failed. Returns the state.
  RunStatus record_failure(const std::string& run_id, int attempt, const Failure& failure,
                           const nlohmann::json& provenance);
  // A completed or unstable result, with its curves, metrics and provenance, in one transaction.
  // False (nothing written) when the run is no longer running that attempt.
  bool import_result(const std::string& run_id, int attempt, const RunResult& result,
                     const nlohmann::json& provenance);
  // The end of an attempt whose run was cancelled while it ran.
  void record_cancelled_attempt(const std::string& run_id, int attempt,
                                const nlohmann::json& provenance);
  // Runs recorded as running (after a restart: left by a dead orchestrator).
  std::vector<ClaimedRun> running_runs() const;
  // Back to the queue without counting a failure (the orchestrator, not the run, was interrupted).
  void requeue_interrupted(const std::string& run_id, int attempt, const std::string& why);
  void add_event(const std::string& kind, const std::string& message,
                 const std::optional<std::string>& study_id = std::nullopt,
                 const std::optional<std::string>& run_id = std::nullopt,
                 std::optional<int> attempt = std::nullopt, const nlohmann::json& detail = nullptr);

 private:
  void migrate();
  void insert_event(const std::string& kind, const std::string& message,
                    const std::optional<std::string>& study_id,
                    const std::optional<std::string>& run_id, std::optional<int> attempt,
                    const nlohmann::json& detail);
  void insert_provenance(const std::string& run_id, int attempt, const nlohmann::json& provenance);
  void create_study_view(const ExpandedStudy& study);
  void submit_run(const StudyPoint& point, const ExpandedStudy& study, int max_attempts,
                  const std::string& now, std::int64_t& seq, SubmitOutcome& out);
  std::int64_t next_queue_seq();
};

// The name of the per-study view whose columns are the study's parameters: study_<id>.
std::string study_view_name(const std::string& study_id);

}  // namespace twinmix::orchestrator
