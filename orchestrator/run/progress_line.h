// The progress a `twinmix run` child prints on stderr, one JSON object a line:
// {"event":"progress","t_s":..,"end_s":..,"step":..,"wall_s":..,"eta_s":..}. Any other line
// (a warning, a message) is not progress and goes to the run's log only.
#pragma once

#include <optional>
#include <string>

#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

std::optional<ProgressUpdate> parse_progress_line(const std::string& line);

}  // namespace twinmix::orchestrator
