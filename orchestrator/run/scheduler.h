// The scheduler: takes queued runs from the Store, gives them to a Backend, records their progress
// and imports their results. One Scheduler per database and process (it holds <db>.lock); an HTTP
// service creates one beside its Store and calls submit() and cancel() from its handler threads.
//
// Thread safety: submit(), cancel() and wait_until_settled() may be called from any thread, at
// any time; start() and stop() from the thread that owns the Scheduler (not concurrently with
// each other). The backend is used only by the scheduler's own thread, which also calls the
// listener. Status queries go to the Store directly (it is thread-safe).
//
// Policy: a failed attempt (non-zero exit, a signal, no result) is retried until the run has
// failed max_attempts times, each retry at the back of the queue; an unstable result is a result
// and is never retried; a run left running by a dead orchestrator is imported if its result.json
// is complete, else queued again without counting a failure.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "orchestrator/run/backend.h"
#include "orchestrator/run/orchestrator_lock.h"
#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

struct SchedulerOptions {
  int threads_per_run = 1;
  int max_attempts = 3;
  // Wall seconds between a run's checkpoints; a run interrupted by a crash resumes from its last
  // one when it is launched again (docs/reliability.md, "Checkpoints").
  double checkpoint_every_s = run::kDefaultCheckpointEveryS;
  std::filesystem::path runs_root;                // empty: <db>.runs next to the database
  std::chrono::milliseconds tick{200};            // longest wait between looks at the queue
  std::chrono::milliseconds progress_flush{500};  // progress is written at most this often
  // How often runs are checked for a cancellation made by another process (twinmix study cancel).
  std::chrono::milliseconds cancel_check{2000};
  // Empty: run every queued run of the database (the service). A study id: only that study's
  // runs (`twinmix study`, which ends when its study has settled and would otherwise leave
  // another study's run half done).
  std::string only_study_id;
};

struct SchedulerEvent {
  enum class Kind { Started, Progress, Finished, Error };
  Kind kind = Kind::Progress;
  std::string run_id;
  int attempt = 0;
  RunStatus status = RunStatus::Running;  // Finished: the run's state after the attempt
  ProgressUpdate progress;
  std::string message;
};

class Scheduler {
 public:
  using Listener = std::function<void(const SchedulerEvent&)>;

  Scheduler(Store& store, std::unique_ptr<Backend> backend, SchedulerOptions options = {});
  ~Scheduler();  // stop()
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  // Takes <db>.lock, settles the runs a dead orchestrator left running and starts the thread.
  // Throws std::runtime_error when another orchestrator holds the database.
  void start();
  // Stops the thread. Attempts still running are stopped and their runs queued again (not
  // counted as failures); a later start() runs them.
  void stop();

  // Stores the study (Store::submit) and wakes the thread. Throws StoreError.
  SubmitOutcome submit(const ExpandedStudy& study);
  // Cancels the study's unfinished runs and stops those that are running.
  CancelOutcome cancel(const std::string& study_id);
  // Until no run of the study is queued or running; false when the timeout passes first.
  bool wait_until_settled(const std::string& study_id, std::chrono::milliseconds timeout);

  // Called on the scheduler's thread; set before start().
  void set_listener(Listener listener) { listener_ = std::move(listener); }
  Store& store() { return store_; }
  const std::filesystem::path& runs_root() const { return runs_root_; }

 private:
  struct Active;
  void loop();
  void recover();
  void launch_queued();
  std::string study_of(const std::string& run_id);
  void could_not_start(std::unique_ptr<Active> active, const std::string& why);
  void started(std::unique_ptr<Active> active, const std::string& job);
  bool record_job(Active& active);
  void record_jobs();
  void handle(const BackendEvent& event);
  void finish(Active& active, const ExitInfo& exit);
  void flush_progress();
  void check_cancelled_elsewhere();
  void retry_unfinished();
  void apply_cancels();
  void emit(const SchedulerEvent& event);
  void report_error(const std::string& what);
  void notify_changed();

  Store& store_;
  std::unique_ptr<Backend> backend_;
  SchedulerOptions options_;
  std::filesystem::path runs_root_;
  Listener listener_;

  std::unique_ptr<OrchestratorLock> lock_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::map<std::string, std::unique_ptr<Active>> active_;  // by run id; scheduler thread only
  std::vector<std::unique_ptr<Active>>
      unfinished_;  // ended attempts the store could not record yet
  std::chrono::steady_clock::time_point last_flush_, last_cancel_check_;

  std::mutex mutex_;  // guards cancels_; changed_ wakes wait_until_settled()
  std::vector<std::string> cancels_;
  std::condition_variable changed_;
};

}  // namespace twinmix::orchestrator
