// The contract of a run's result.json for its readers (the orchestrator's store): the keys,
// status words and version of solver/io/result_keys.h, where the analyses that write parts of it
// can see them too.
#pragma once

#include "solver/io/result_keys.h"

namespace twinmix::run {

namespace result = io::result;

}  // namespace twinmix::run
