// What a SLURM job state (squeue %T, sacct State, the JobState of the job-completion log) means
// for one array task: still waiting, running, or ended, and in words why it ended.
#pragma once

#include <string>

namespace twinmix::orchestrator {

enum class SlurmPhase { Waiting, Running, Ended };

// "PENDING" → Waiting, "RUNNING" → Running, "TIMEOUT" → Ended; sacct's "CANCELLED by 0" reads
// as "CANCELLED". A state this program does not know is taken as Running: the task is asked
// about again, where taking it as ended would start a second attempt beside it.
SlurmPhase slurm_phase(const std::string& state);

// The first word, upper case: "CANCELLED by 0" → "CANCELLED".
std::string slurm_state_name(const std::string& state);

// Why a task in an ended state ended, for the run's error: "" for COMPLETED, "cancelled" for
// CANCELLED, "timed out" for TIMEOUT, "out of memory" for OUT_OF_MEMORY, ...
std::string slurm_end_reason(const std::string& state);

}  // namespace twinmix::orchestrator
