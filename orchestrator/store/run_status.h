// The states of a run in the store. queued -> running -> completed | unstable | failed, with
// running -> queued again for a retry or after an interrupted orchestrator, and any unfinished
// state -> cancelled. completed and unstable are results; failed and cancelled are requeued only
// when their study is submitted again.
#pragma once

#include <optional>
#include <string>

namespace twinmix::orchestrator {

enum class RunStatus { Queued, Running, Completed, Failed, Unstable, Cancelled };

const char* to_string(RunStatus status);
std::optional<RunStatus> parse_run_status(const std::string& text);
bool is_finished(RunStatus status);  // anything but queued and running

}  // namespace twinmix::orchestrator
