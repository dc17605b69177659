// The result of a run (solver/io/run_result.h) for the solver's readers, the orchestrator's store
// among them: one declared type, its version and status words, and the one reader.
#pragma once

#include "solver/io/run_result.h"

namespace twinmix::run {

namespace result = io::result;
using io::MixingCurves;
using io::ParticleCounts;
using io::parse_result;
using io::read_result_file;
using io::ResultRead;
using io::RunResult;
using io::SolverConstants;

}  // namespace twinmix::run
