// Runs one SLURM client command (sbatch, squeue, sacct, scancel, scontrol) to its end and captures
// what it printed. The SLURM backend talks to the cluster only through these programs, as a user
// would, so that no SLURM library is linked and any cluster's client version works.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace twinmix::orchestrator {

struct ProcessOutput {
  std::optional<int> exit_code;  // when it exited
  std::optional<int> signal;     // when a signal ended it
  bool timed_out = false;        // killed after the timeout
  std::string out, err;
  bool ok() const { return exit_code == 0; }
  // "exit status 1: <first line of stderr>" and the like, for error messages.
  std::string describe() const;
};

// Runs argv[0] (looked up in PATH) with stdin from /dev/null; kills it (SIGKILL) after `timeout`.
// Throws std::runtime_error when the program cannot be started at all.
ProcessOutput run_process(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

}  // namespace twinmix::orchestrator
