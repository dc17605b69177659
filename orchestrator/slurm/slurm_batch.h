// One job array per study and scheduling pass: the batch script its tasks run and the sbatch
// command that submits it. Task i runs `twinmix run` on the i-th run directory, with stdout and
// stderr (the progress lines included) into the attempt's log, then writes the exit status to
// attempt-N.exit beside it; the directory is the task's whole input and output, so the run
// directories must be on a filesystem the compute nodes share. docs/cluster.md shows a script.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "orchestrator/run/backend.h"
#include "orchestrator/slurm/slurm_resources.h"

namespace twinmix::orchestrator {

struct SlurmArray {
  std::string job_name;
  std::vector<LaunchRequest> tasks;  // task i is tasks[i]
  SlurmResources resources;
  int throttle = 0;  // %K: at most this many tasks run at once; 0: no limit
  // Wait for every earlier job of this name (sbatch --dependency=singleton): a study's retries,
  // submitted as a later array, then never run beside its first array and the throttle holds.
  bool after_earlier_arrays = false;
  std::string partition, account;  // passed through when not empty
  std::filesystem::path work_dir;  // the tasks' working directory, on the shared filesystem
  std::filesystem::path output;    // sbatch --output: what the script itself prints (%A_%a)
};

// attempt-N.exit beside attempt-N.log: the exit status of `twinmix run`, written when it ends.
std::filesystem::path exit_status_file(const LaunchRequest& request);

// The command line of one task (the `twinmix run` the script starts), for provenance.
std::string task_command_line(const std::filesystem::path& executable, const LaunchRequest& task);

std::string array_batch_script(const std::filesystem::path& executable, const SlurmArray& array);

// sbatch --parsable --array=0-N%K --job-name=... SCRIPT
std::vector<std::string> sbatch_arguments(const SlurmArray& array,
                                          const std::filesystem::path& script);

// The array's job id from sbatch --parsable ("123" or "123;cluster"); "" when it is not one.
std::string parse_sbatch_job_id(const std::string& output);

// A job name SLURM and a shell take as it is: letters, digits, '-', '_' and '.'.
std::string slurm_job_name(const std::string& text);

}  // namespace twinmix::orchestrator
