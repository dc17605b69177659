#include "orchestrator/slurm/slurm_task_state.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace twinmix::orchestrator {
namespace {

// The job states of SLURM's squeue(1) and sacct(1) man pages.
constexpr std::array<const char*, 6> kWaiting = {"PENDING",      "REQUEUED",      "REQUEUE_FED",
                                                 "REQUEUE_HOLD", "RESV_DEL_HOLD", "SUSPENDED"};
constexpr std::array<std::pair<const char*, const char*>, 11> kEnded = {{
    {"COMPLETED", ""},
    {"FAILED", "failed"},
    {"CANCELLED", "cancelled"},
    {"TIMEOUT", "timed out (the time limit of the job)"},
    {"OUT_OF_MEMORY", "out of memory (the memory limit of the job)"},
    {"NODE_FAIL", "its node failed"},
    {"BOOT_FAIL", "its node failed to boot"},
    {"PREEMPTED", "preempted"},
    {"DEADLINE", "reached its deadline"},
    {"REVOKED", "revoked"},
    {"SPECIAL_EXIT", "special exit"},
}};

}  // namespace

std::string slurm_state_name(const std::string& state) {
  const auto start = state.find_first_not_of(' ');
  if (start == std::string::npos) return "";
  std::string name = state.substr(start, state.find(' ', start) - start);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  return name;
}

SlurmPhase slurm_phase(const std::string& state) {
  const std::string name = slurm_state_name(state);
  for (const char* w : kWaiting)
    if (name == w) return SlurmPhase::Waiting;
  for (const auto& [ended, reason] : kEnded)
    if (name == ended) return SlurmPhase::Ended;
  return SlurmPhase::Running;  // RUNNING, CONFIGURING, COMPLETING, SIGNALING, STAGE_OUT, ...
}

std::string slurm_end_reason(const std::string& state) {
  const std::string name = slurm_state_name(state);
  for (const auto& [ended, reason] : kEnded)
    if (name == ended) return reason;
  return name;
}

}  // namespace twinmix::orchestrator
