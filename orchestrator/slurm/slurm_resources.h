// What an array job asks SLURM for. Every task of an array gets the same resources, so the
// largest run of the batch decides: CPUs per task = threads per run, memory from the particle
// count, the time limit from the cost estimate (cost_model.h) with a wide margin, because a task
// that overruns its limit is killed and its work lost while one that asks too much only waits.
#pragma once

#include <cstdint>

#include "orchestrator/study/admission.h"
#include "orchestrator/study/cost_model.h"

namespace twinmix::orchestrator {

// Memory: the program around the particles, plus kRunMemoryLimitOverEstimate times the measured
// resident bytes per particle of a run (run::kRunBytesPerParticle), as the local runs' limit.
constexpr std::int64_t kBaseMemoryMb = 512;
// The time limit is this many times the estimated wall time, and at least kMinTimeLimitMin. The
// cost model is measured on an idle core (docs/performance.md); a node shared with other jobs
// was seen to take twice as long, and a run killed at its limit loses everything, so the margin
// is generous.
constexpr double kTimeLimitMargin = 10.0;
constexpr std::int64_t kMinTimeLimitMin = 10;

struct SlurmResources {
  int cpus_per_task = 1;
  std::int64_t memory_mb = 0;       // 0: the partition's default (no --mem)
  std::int64_t time_limit_min = 0;  // 0: the partition's default (no --time)
};

// For one run. A scene whose cost could not be estimated asks for the partition's defaults.
SlurmResources resources_for_run(const CostEstimate& cost, int threads);

// What covers both: the larger of each figure; where either asks for the default (0), the
// default, since a run without an estimate may need anything.
SlurmResources covering(const SlurmResources& a, const SlurmResources& b);

}  // namespace twinmix::orchestrator
