// The SLURM backend: the runs a scheduling pass launches become one job array per study
// (slurm_batch.h), each task a `twinmix run` on its run directory, which must be on a filesystem
// the compute nodes share. The orchestrator never waits on a task: it reads the task's log for
// progress (slurm_task_log.h) and its exit status file, and asks SLURM how tasks stand, first
// squeue, then sacct, then the job-completion log (slurm_queue.h). The Scheduler imports the
// result.json files and stays the only writer of the database, which stays on a local disk.
//
// A task SLURM ended (FAILED, CANCELLED by someone else, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, ...)
// is reported as an exit with that reason, so the Scheduler records it and retries it per its
// policy. cancel() is scancel of the task; stop_all() cancels every task this backend submitted:
// jobs do not outlive the orchestrator that tracks them. docs/cluster.md is the user's guide.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orchestrator/run/backend.h"
#include "orchestrator/run/wake_pipe.h"
#include "orchestrator/slurm/slurm_queue.h"
#include "orchestrator/slurm/slurm_resources.h"

namespace twinmix::orchestrator {

struct SlurmBackendOptions {
  std::filesystem::path executable;  // the twinmix program, at a path the compute nodes share
  std::string partition, account;    // passed to sbatch when not empty
  int throttle = 0;                  // %K of each study's arrays; 0: no limit
  std::size_t max_submitted = 1000;  // tasks submitted and not yet ended (MaxArraySize is 1001)
  std::chrono::milliseconds state_poll{5000};        // how often squeue is asked
  std::chrono::milliseconds log_poll{1000};          // how often the tasks' logs are read
  std::chrono::milliseconds command_timeout{60000};  // for one sbatch, squeue, ... call
  std::chrono::milliseconds stop_wait{60000};        // stop_all(): for the cancelled tasks to leave
  // How many state polls a task may be missing from every source before it is taken as ended
  // (a controller that restarted, a shared filesystem that shows the status file late).
  int missing_polls = 3;
};

class SlurmBackend : public Backend {
 public:
  explicit SlurmBackend(SlurmBackendOptions options);
  ~SlurmBackend() override;

  std::string name() const override { return "slurm"; }
  std::size_t free_slots() const override;
  std::string launch(const LaunchRequest& request) override;
  std::vector<LaunchOutcome> launch_batch(const std::vector<LaunchRequest>& requests) override;
  std::string command_line(const LaunchRequest& request) const override;
  std::vector<BackendEvent> poll(std::chrono::milliseconds timeout) override;
  void cancel(const std::string& run_id) override;
  void stop_all() override;
  void wake() override;

 private:
  struct Task;
  std::vector<LaunchOutcome> submit_array(const std::string& study,
                                          const std::vector<LaunchRequest>& requests);
  SlurmResources resources_for(const std::vector<LaunchRequest>& requests) const;
  void read_logs(std::vector<BackendEvent>& events);
  void poll_states(std::vector<BackendEvent>& events);
  std::map<std::string, SlurmTaskRecord> ended_elsewhere(const std::vector<std::string>& tasks);
  void read_job_completion_log();
  void end_task(Task& task, const SlurmTaskRecord& record, std::vector<BackendEvent>& events);
  std::vector<std::string> submitted_arrays() const;

  SlurmBackendOptions options_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::chrono::steady_clock::time_point next_state_poll_, next_log_read_;
  bool accounting_off_ = false;  // sacct said so once: not asked again
  std::optional<std::optional<std::filesystem::path>> completion_log_;  // looked up once
  std::uintmax_t completion_log_offset_ = 0;                            // read up to here
  std::map<std::string, SlurmTaskRecord> completions_;  // of our arrays, from that log
  WakePipe wake_;
};

}  // namespace twinmix::orchestrator
