// A run's result as the store reads it: the solver's one declaration of result.json
// (solver/run/result.h: the type, its version and its reader), with what the store derives from
// it. The result files are the truth about a run: the scheduler imports them, whichever backend
// ran it. A malformed file is an error value, never an exception.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "orchestrator/store/run_status.h"
#include "solver/run/result.h"

namespace twinmix::orchestrator {

using run::parse_result;
using run::read_result_file;
using run::ResultRead;
using run::RunResult;

// The store's status of a run that ended with this result.
RunStatus run_status_of(run::result::Status status);

// The numeric leaves of the error indicators and the diagnostics as dotted names
// (diagnostics.clearances.tip_fluid_fraction_max, ...), as the metrics table keeps them; lists
// are series, not metrics, and are left out; a boolean is 0 or 1.
std::vector<std::pair<std::string, double>> metrics_of(const RunResult& result);

}  // namespace twinmix::orchestrator
