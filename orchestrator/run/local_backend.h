// The local backend: N slots, each attempt a `twinmix run` child process of its own, so that a
// crash ends one run, not the service. The child gets its own process group (cancel signals the
// whole group), dies with the orchestrator (PR_SET_PDEATHSIG: a killed orchestrator leaves no
// orphans writing into run directories), has OMP_NUM_THREADS and --threads set to the threads per
// run, the niceness of LocalBackendOptions::nice, stdout into the attempt's log and stderr
// through a pipe: progress lines are parsed, every line is appended to the log.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orchestrator/run/backend.h"
#include "orchestrator/run/wake_pipe.h"

namespace twinmix::orchestrator {

struct LocalBackendOptions {
  std::filesystem::path executable;  // the twinmix program
  std::size_t slots = 1;
  std::chrono::milliseconds stop_grace{3000};  // SIGTERM, then SIGKILL after this long
  // Address-space limit of each child (RLIMIT_AS); 0: each run's own from its estimate
  // (LaunchRequest::memory_limit_bytes; none where that is 0). A run that needs more fails with
  // its own "out of memory" error instead of pushing the machine, and the service with it, into
  // swap or the OOM killer.
  std::size_t memory_limit_bytes = 0;
  // Added to each child's niceness (setpriority; at most 19): on cores the runs saturate, the
  // service's HTTP threads then preempt them rather than wait behind them. 0: as this process.
  int nice = 0;
};

class LocalBackend : public Backend {
 public:
  explicit LocalBackend(LocalBackendOptions options);
  ~LocalBackend() override;

  std::string name() const override { return "local"; }
  std::size_t free_slots() const override;
  std::string launch(const LaunchRequest& request) override;
  std::string command_line(const LaunchRequest& request) const override;
  std::vector<BackendEvent> poll(std::chrono::milliseconds timeout) override;
  void cancel(const std::string& run_id) override;
  void stop_all() override;
  void wake() override;

 private:
  struct Child;
  std::vector<std::string> arguments(const LaunchRequest& request) const;
  void read_output(Child& child, std::vector<BackendEvent>& events);
  void handle_line(Child& child, const std::string& line, std::vector<BackendEvent>& events);

  LocalBackendOptions options_;
  std::vector<std::unique_ptr<Child>> children_;
  WakePipe wake_;
};

// The path of the running program (/proc/self/exe), for launching `twinmix run` from twinmix.
std::filesystem::path current_executable();

}  // namespace twinmix::orchestrator
