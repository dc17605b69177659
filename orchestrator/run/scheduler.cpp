#include "orchestrator/run/scheduler.h"

#include <cstring>

#include "orchestrator/run/provenance.h"
#include "orchestrator/run/run_directory.h"
#include "orchestrator/store/clock.h"
#include "orchestrator/store/result_file.h"
#include "orchestrator/study/admission.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

constexpr auto kSettledPoll = std::chrono::milliseconds(250);

std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto newline = text.rfind('\n', end);
  const auto from = newline == std::string::npos ? 0 : newline + 1;
  return text.substr(from, end + 1 - from);
}

std::string describe_failure(const ExitInfo& exit, const ResultRead& read) {
  std::string what;
  if (exit.signal) {
    what =
        "killed by signal " + std::to_string(*exit.signal) + " (" + strsignal(*exit.signal) + ")";
  } else if (exit.exit_code) {
    what = "exit status " + std::to_string(*exit.exit_code);
  } else {
    what = exit.reason.empty() ? "ended" : exit.reason;
  }
  // A cluster says why beside the status ("out of memory" beside SIGKILL).
  if ((exit.signal || exit.exit_code) && !exit.reason.empty()) what += " (" + exit.reason + ")";
  if (read.result && !read.result->error.empty()) return what + ": " + read.result->error;
  const std::string line = last_line(exit.log_tail);
  if (!line.empty()) return what + ": " + line;
  return what + (read.error.empty() ? "" : " (" + read.error + ")");
}

}  // namespace

struct Scheduler::Active {
  std::string run_id;
  int attempt = 0;
  std::string job;
  std::string command;
  std::string started_at;
  std::chrono::steady_clock::time_point started;
  std::optional<ProgressUpdate> pending_progress;
  bool cancelled = false;
  bool job_recorded = false;  // the store has its job id (a locked database may refuse it)
  ExitInfo exit;              // once it has ended
};

Scheduler::Scheduler(Store& store, std::unique_ptr<Backend> backend, SchedulerOptions options)
    : store_(store), backend_(std::move(backend)), options_(std::move(options)) {
  runs_root_ = std::filesystem::absolute(
      options_.runs_root.empty() ? default_runs_root(store_.path()) : options_.runs_root);
}

Scheduler::~Scheduler() { stop(); }

void Scheduler::start() {
  if (thread_.joinable()) return;
  lock_ = std::make_unique<OrchestratorLock>(store_.path());
  try {
    std::filesystem::create_directories(runs_root_);
    recover();
  } catch (...) {
    lock_.reset();
    throw;
  }
  stopping_ = false;
  thread_ = std::thread([this] { loop(); });
}

void Scheduler::stop() {
  if (!thread_.joinable()) return;
  stopping_ = true;
  backend_->wake();
  thread_.join();
  lock_.reset();
  notify_changed();
}

SubmitOutcome Scheduler::submit(const ExpandedStudy& study) {
  SubmitOutcome out = store_.submit(study, options_.max_attempts);
  backend_->wake();
  notify_changed();
  return out;
}

CancelOutcome Scheduler::cancel(const std::string& study_id) {
  CancelOutcome out = store_.cancel_study(study_id);
  {
    std::lock_guard lock(mutex_);
    for (const auto& [run_id, attempt] : out.cancelled_running) cancels_.push_back(run_id);
  }
  backend_->wake();
  notify_changed();
  return out;
}

bool Scheduler::wait_until_settled(const std::string& study_id, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(mutex_);
  for (;;) {
    lock.unlock();
    const auto status = store_.study_status(study_id);
    lock.lock();
    if (!status || status->counts.settled()) return true;  // an unknown study has nothing to run
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    changed_.wait_until(lock, std::min(deadline, now + kSettledPoll));
  }
}

// Runs recorded as running while we hold the lock were left by an orchestrator that died.
void Scheduler::recover() {
  for (const auto& run : store_.running_runs()) {
    const RunDirectory dir(runs_root_, run.run_id);
    const ResultRead read = read_result_file(dir.result_file());
    if (read.result && read.result->status != run::result::Status::Failed) {
      AttemptContext context;
      context.attempt = run.attempt;
      context.command = "(finished while no orchestrator was running; imported on restart)";
      context.threads = options_.threads_per_run;
      context.backend = backend_->name();
      context.finished_at = iso_now();
      store_.import_result(run.run_id, run.attempt, *read.result,
                           attempt_provenance(context, read.result->provenance));
    } else {
      store_.requeue_interrupted(run.run_id, run.attempt,
                                 "the orchestrator running it stopped; queued again on restart");
    }
  }
}

void Scheduler::loop() {
  while (!stopping_) {
    try {
      apply_cancels();
      retry_unfinished();
      record_jobs();
      launch_queued();
      for (const auto& event : backend_->poll(options_.tick)) handle(event);
      flush_progress();
      check_cancelled_elsewhere();
    } catch (const std::exception& e) {
      // A locked or full database: keep the runs going and try again on the next tick.
      report_error(e.what());
      std::this_thread::sleep_for(options_.tick);
    }
  }
  backend_->stop_all();
  for (auto& [run_id, active] : active_) {
    try {
      if (active->cancelled) {
        AttemptContext context{active->attempt,
                               active->command,
                               options_.threads_per_run,
                               backend_->name(),
                               active->job,
                               active->started_at,
                               iso_now(),
                               0};
        store_.record_cancelled_attempt(run_id, active->attempt, attempt_provenance(context, {}));
      } else {
        store_.requeue_interrupted(run_id, active->attempt,
                                   "the orchestrator stopped; queued again");
      }
    } catch (const std::exception& e) {
      report_error(e.what());  // left running in the store: the next start() requeues it
    }
  }
  active_.clear();
  retry_unfinished();
  unfinished_.clear();  // still running in the store: recovered from result.json on restart
}

void Scheduler::apply_cancels() {
  std::vector<std::string> cancels;
  {
    std::lock_guard lock(mutex_);
    cancels.swap(cancels_);
  }
  for (const auto& run_id : cancels) {
    auto it = active_.find(run_id);
    if (it == active_.end() || it->second->cancelled) continue;
    it->second->cancelled = true;
    backend_->cancel(run_id);
  }
}

// Claims what the backend can take, then launches it in one batch (a cluster backend submits a
// scheduling pass as job arrays).
void Scheduler::launch_queued() {
  std::vector<std::unique_ptr<Active>> batch;
  std::vector<LaunchRequest> requests;
  while (!stopping_ && backend_->free_slots() > requests.size()) {
    std::optional<ClaimedRun> claim;
    try {
      claim = store_.claim_next(backend_->name(), options_.only_study_id);
    } catch (const std::exception& e) {
      // A locked database: launch what is already claimed (it is `running` in the store and
      // would otherwise be left there with no process behind it) and claim more next tick.
      report_error(std::string("claiming the next run: ") + e.what() + " (will try again)");
      break;
    }
    if (!claim) break;
    auto active = std::make_unique<Active>();
    active->run_id = claim->run_id;
    active->attempt = claim->attempt;
    const RunDirectory dir(runs_root_, claim->run_id);
    const LaunchRequest request{claim->run_id,
                                claim->attempt,
                                dir.path(),
                                dir.scene_file(),
                                dir.log_file(claim->attempt),
                                options_.threads_per_run,
                                study_of(claim->run_id),
                                options_.checkpoint_every_s,
                                packing_cache_of(runs_root_),
                                run_memory_limit_bytes(claim->scene, options_.threads_per_run)};
    active->command = backend_->command_line(request);
    try {
      dir.prepare(claim->scene);
    } catch (const std::exception& e) {
      could_not_start(std::move(active), e.what());
      continue;
    }
    batch.push_back(std::move(active));
    requests.push_back(request);
  }
  if (requests.empty()) return;
  const std::vector<LaunchOutcome> outcomes = backend_->launch_batch(requests);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    batch[i]->started_at = iso_now();
    batch[i]->started = std::chrono::steady_clock::now();
    if (i >= outcomes.size() || !outcomes[i].error.empty()) {
      could_not_start(std::move(batch[i]),
                      i < outcomes.size() ? outcomes[i].error : "the backend lost it");
    } else {
      started(std::move(batch[i]), outcomes[i].job);
    }
  }
}

// "name-<study id>" of a study the run belongs to (the first by id, when several share it).
// Only names jobs, so a locked database gives "" rather than losing a run already claimed.
std::string Scheduler::study_of(const std::string& run_id) {
  try {
    const auto points = store_.points_of_run(run_id);
    if (points.empty()) return "";
    const auto study = store_.find_study(points.front().first);
    return (study ? study->name + "-" : std::string()) + points.front().first;
  } catch (const std::exception& e) {
    report_error(std::string("naming the job of run ") + run_id + ": " + e.what());
    return "";
  }
}

// Recorded like any attempt that ended: a failure, retried per the policy.
void Scheduler::could_not_start(std::unique_ptr<Active> active, const std::string& why) {
  if (active->started_at.empty()) active->started_at = iso_now();
  active->exit.reason = "could not start: " + why;
  try {
    finish(*active, active->exit);
  } catch (const std::exception& store_error) {
    report_error("recording that run " + active->run_id +
                 " could not start: " + store_error.what() + " (will try again)");
    unfinished_.push_back(std::move(active));
  }
  notify_changed();
}

// Throws nothing: the other attempts of the batch are running too and must be tracked as well
// (a store error here once left them running in the store with nobody waiting for them).
void Scheduler::started(std::unique_ptr<Active> active, const std::string& job) {
  active->job = job;
  const std::string run_id = active->run_id, command = active->command;
  const int attempt = active->attempt;
  Active& tracked = *active;
  active_[run_id] = std::move(active);
  record_job(tracked);
  emit({SchedulerEvent::Kind::Started, run_id, attempt, RunStatus::Running, {}, command});
  notify_changed();
}

// The job id in the store is for display and for `twinmix study` users; the attempt's provenance
// gets it from the Active. A locked database delays it to a later tick.
bool Scheduler::record_job(Active& active) {
  try {
    store_.set_job(active.run_id, active.attempt, active.job);
    active.job_recorded = true;
  } catch (const std::exception& e) {
    report_error("recording the job of run " + active.run_id + ": " + e.what() +
                 " (will try again)");
  }
  return active.job_recorded;
}

void Scheduler::record_jobs() {
  for (auto& [run_id, active] : active_) {
    if (!active->job_recorded && !record_job(*active)) return;  // the store still refuses
  }
}

void Scheduler::handle(const BackendEvent& event) {
  auto it = active_.find(event.run_id);
  if (it == active_.end() || it->second->attempt != event.attempt) return;
  if (event.kind == BackendEvent::Kind::Progress) {
    it->second->pending_progress = event.progress;
    return;
  }
  std::unique_ptr<Active> active = std::move(it->second);
  active_.erase(it);
  active->exit = event.exit;
  if (active->pending_progress) {
    try {
      store_.record_progress(active->run_id, active->attempt, *active->pending_progress);
    } catch (const std::exception&) {
      // progress is not worth keeping a finished run for
    }
  }
  try {
    finish(*active, active->exit);
  } catch (const std::exception& e) {
    report_error("recording the end of run " + active->run_id + ": " + e.what() +
                 " (will try again)");
    unfinished_.push_back(std::move(active));
  }
  notify_changed();
}

// The result files are the truth: a complete result.json is imported whatever the exit status
// says; anything else is a failed attempt.
void Scheduler::finish(Active& active, const ExitInfo& exit) {
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - active.started).count();
  AttemptContext context{active.attempt,   active.command, options_.threads_per_run,
                         backend_->name(), active.job,     active.started_at,
                         iso_now(),        wall_s};
  if (active.cancelled) {
    store_.record_cancelled_attempt(active.run_id, active.attempt, attempt_provenance(context, {}));
    emit({SchedulerEvent::Kind::Finished,
          active.run_id,
          active.attempt,
          RunStatus::Cancelled,
          {},
          "cancelled"});
    return;
  }
  const RunDirectory dir(runs_root_, active.run_id);
  const ResultRead read = read_result_file(dir.result_file());
  if (read.result && read.result->status != run::result::Status::Failed) {
    json provenance = attempt_provenance(context, read.result->provenance);
    provenance["exit"] = {{"code", exit.exit_code ? json(*exit.exit_code) : json()},
                          {"signal", exit.signal ? json(*exit.signal) : json()}};
    const bool imported =
        store_.import_result(active.run_id, active.attempt, *read.result, provenance);
    emit({SchedulerEvent::Kind::Finished,
          active.run_id,
          active.attempt,
          imported ? run_status_of(read.result->status) : RunStatus::Cancelled,
          {},
          imported ? to_string(run_status_of(read.result->status)) : "finished after it was cancelled"});
    return;
  }
  Failure failure;
  failure.exit_code = exit.exit_code;
  failure.signal = exit.signal;
  failure.error = describe_failure(exit, read);
  failure.detail = {{"log_tail", exit.log_tail},
                    {"result", read.result ? "status failed" : read.error}};
  json provenance =
      attempt_provenance(context, read.result ? read.result->provenance : json::object());
  provenance["exit"] = {{"code", exit.exit_code ? json(*exit.exit_code) : json()},
                        {"signal", exit.signal ? json(*exit.signal) : json()},
                        {"error", failure.error}};
  const RunStatus status =
      store_.record_failure(active.run_id, active.attempt, failure, provenance);
  emit({SchedulerEvent::Kind::Finished, active.run_id, active.attempt, status, {}, failure.error});
}

void Scheduler::retry_unfinished() {
  for (auto it = unfinished_.begin(); it != unfinished_.end();) {
    try {
      finish(**it, (*it)->exit);
      it = unfinished_.erase(it);
      notify_changed();
    } catch (const std::exception&) {
      return;  // the store still refuses; try on the next tick
    }
  }
}

void Scheduler::flush_progress() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ < options_.progress_flush) return;
  last_flush_ = now;
  bool any = false;
  for (auto& [run_id, active] : active_) {
    if (!active->pending_progress) continue;
    const ProgressUpdate progress = *active->pending_progress;
    active->pending_progress.reset();
    any = true;
    // A run that is no longer running in the store was cancelled by someone: stop it.
    if (!store_.record_progress(run_id, active->attempt, progress) && !active->cancelled) {
      active->cancelled = true;
      backend_->cancel(run_id);
    }
    emit({SchedulerEvent::Kind::Progress, run_id, active->attempt, RunStatus::Running, progress,
          ""});
  }
  if (any) notify_changed();
}

// Progress writes notice a cancellation too, but a run may print nothing for a long time.
void Scheduler::check_cancelled_elsewhere() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_cancel_check_ < options_.cancel_check) return;
  last_cancel_check_ = now;
  for (auto& [run_id, active] : active_) {
    if (active->cancelled || store_.is_running(run_id, active->attempt)) continue;
    active->cancelled = true;
    backend_->cancel(run_id);
  }
}

void Scheduler::emit(const SchedulerEvent& event) {
  if (!listener_) return;
  try {
    listener_(event);
  } catch (...) {
    // a listener's failure is not the scheduler's
  }
}

void Scheduler::report_error(const std::string& what) {
  emit({SchedulerEvent::Kind::Error, "", 0, RunStatus::Running, {}, what});
}

void Scheduler::notify_changed() {
  std::lock_guard lock(mutex_);  // a waiter between its check and its wait cannot miss this
  changed_.notify_all();
}

}  // namespace twinmix::orchestrator
