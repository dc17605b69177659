// What a run does unless its caller (twinmix run, study, serve; the orchestrator's launches)
// says otherwise, declared where those callers can include it without the solver's internals.
#pragma once

namespace twinmix::run {

// Wall seconds between checkpoints (run/checkpoints.h): a killed paper-resolution run (hours)
// loses at most this much, at the cost of writing its state (about 180 MB at dp = 0.75 mm) once
// per interval.
inline constexpr double kDefaultCheckpointEveryS = 600;

}  // namespace twinmix::run
