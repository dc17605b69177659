// Reading what SLURM says about array tasks, from its three sources: squeue (tasks the controller
// still holds, ended ones included for MinJobAge seconds), sacct (accounting, when it is on) and
// the job-completion log (jobcomp/filetxt, where accounting is off). Each parser takes the text a
// command printed with the format the backend asks for and ignores lines it cannot read.
#pragma once

#include <string>
#include <vector>

namespace twinmix::orchestrator {

struct SlurmTaskRecord {
  std::string task;       // "<array job id>_<index>", as scancel takes it
  std::string state;      // "RUNNING", "CANCELLED", ...
  std::string exit_code;  // sacct and the completion log: "code:signal"; "" from squeue
};

std::string slurm_task_name(const std::string& array_job, int index);

// The options for squeue that parse_squeue_tasks reads: one line per task, pending ones included.
std::vector<std::string> squeue_task_options();
// squeue -h -r -t all -o "%F|%K|%T": "12|3|RUNNING".
std::vector<SlurmTaskRecord> parse_squeue_tasks(const std::string& text);

std::vector<std::string> sacct_task_options();
// sacct -n -P -X -o JobID,State,ExitCode: "12_3|CANCELLED by 0|0:15"; not-yet-split pending
// ranges ("12_[4-9%2]") are left out.
std::vector<SlurmTaskRecord> parse_sacct_tasks(const std::string& text);

// jobcomp/filetxt lines: "JobId=5 ... JobState=CANCELLED ... ArrayJobId=2 ArrayTaskId=0 ...
// ExitCode=0:0". Jobs that are not array tasks are left out.
std::vector<SlurmTaskRecord> parse_job_completions(const std::string& text);

// The value of `key` in `scontrol show config` ("JobCompLoc              = /var/log/x"); "" if
// it is not there.
std::string slurm_config_value(const std::string& text, const std::string& key);

}  // namespace twinmix::orchestrator
