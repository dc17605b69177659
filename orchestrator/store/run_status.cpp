#include "orchestrator/store/run_status.h"

namespace twinmix::orchestrator {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Queued:
      return "queued";
    case RunStatus::Running:
      return "running";
    case RunStatus::Completed:
      return "completed";
    case RunStatus::Failed:
      return "failed";
    case RunStatus::Unstable:
      return "unstable";
    case RunStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

std::optional<RunStatus> parse_run_status(const std::string& text) {
  for (RunStatus s : {RunStatus::Queued, RunStatus::Running, RunStatus::Completed,
                      RunStatus::Failed, RunStatus::Unstable, RunStatus::Cancelled}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

bool is_finished(RunStatus status) {
  return status != RunStatus::Queued && status != RunStatus::Running;
}

}  // namespace twinmix::orchestrator
