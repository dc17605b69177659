// Where the attempts of runs execute. A backend only launches `twinmix run SCENE --out DIR` for a
// run directory and reports what happened; the result files in the directory are the truth and
// the Scheduler imports them, whatever the backend. The local backend runs child processes; a
// cluster backend (SLURM) can batch the launches of one scheduling pass into a job array.
//
// Threads: the Scheduler calls every method from its one thread, except wake(), which any thread
// may call to end a poll() early.
#pragma once

#include <charconv>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "orchestrator/store/store.h"
#include "solver/run/defaults.h"

namespace twinmix::orchestrator {

class BackendError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LaunchRequest {
  std::string run_id;
  int attempt = 0;
  std::filesystem::path run_dir;  // holds scene.json; the child writes its result here
  std::filesystem::path scene_file;
  std::filesystem::path log_file;  // where the child's output goes
  int threads = 1;
  std::string study;  // the study it was claimed for ("name-id"): a cluster's job name
  double checkpoint_every_s = run::kDefaultCheckpointEveryS;  // twinmix run --checkpoint-every-s
  std::filesystem::path packing_cache = {};  // twinmix run --packing-cache: shared by a store's runs
  // The address space the run may map (RLIMIT_AS) unless the backend is given one of its own;
  // 0: none. The scheduler sets it from the run's estimate (admission.h).
  double memory_limit_bytes = 0;
};

// The packed starts every run of a store shares (one per geometry and resolution), beside the
// run directories.
inline std::filesystem::path packing_cache_of(const std::filesystem::path& runs_root) {
  return runs_root / "packing";
}

// Seconds as a command-line argument that reads back as the same double (shortest round trip).
inline std::string seconds_text(double seconds) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, seconds).ptr);
}

struct LaunchOutcome {
  std::string job;    // its job id, when it started
  std::string error;  // else why it could not start
};

struct ExitInfo {
  std::optional<int> exit_code;  // when it exited
  std::optional<int> signal;     // when a signal ended it
  std::string log_tail;          // the last lines of its output that were not progress
  std::string reason;            // backend's own reason (e.g. "timed out", "out of memory")
};

struct BackendEvent {
  enum class Kind { Progress, Exited };
  Kind kind = Kind::Progress;
  std::string run_id;
  int attempt = 0;
  ProgressUpdate progress;  // Progress
  ExitInfo exit;            // Exited
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  // How many more attempts it can take now.
  virtual std::size_t free_slots() const = 0;
  // Starts an attempt; returns its job id (a pid, a cluster job id). Throws BackendError.
  virtual std::string launch(const LaunchRequest& request) = 0;
  // Starts the attempts of one scheduling pass (at most free_slots()); one outcome per request,
  // in order. A cluster backend submits them together, as job arrays; by default each one is
  // launch()ed.
  virtual std::vector<LaunchOutcome> launch_batch(const std::vector<LaunchRequest>& requests) {
    std::vector<LaunchOutcome> out;
    for (const auto& request : requests) {
      try {
        out.push_back({launch(request), ""});
      } catch (const std::exception& e) {
        out.push_back({"", e.what()});
      }
    }
    return out;
  }
  // The command line an attempt runs, for its provenance.
  virtual std::string command_line(const LaunchRequest& request) const = 0;
  // Waits up to `timeout` for something to happen and returns what did.
  virtual std::vector<BackendEvent> poll(std::chrono::milliseconds timeout) = 0;
  // Stops an attempt; its Exited event follows from poll().
  virtual void cancel(const std::string& run_id) = 0;
  // Stops every attempt and waits for them to end (no events follow).
  virtual void stop_all() = 0;
  // Ends a poll() early; callable from any thread.
  virtual void wake() = 0;
};

}  // namespace twinmix::orchestrator
