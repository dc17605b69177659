#include "orchestrator/slurm/slurm_resources.h"

#include <algorithm>
#include <cmath>

namespace twinmix::orchestrator {
namespace {

constexpr double kBytesPerMb = 1024.0 * 1024.0;
constexpr double kSecondsPerMinute = 60.0;

}  // namespace

SlurmResources resources_for_run(const CostEstimate& cost, int threads) {
  SlurmResources out;
  out.cpus_per_task = std::max(1, threads);
  if (!cost.error.empty()) return out;
  const double particles = double(cost.particles_fluid + cost.particles_wall);
  out.memory_mb = kBaseMemoryMb + std::int64_t(std::ceil(kRunMemoryLimitOverEstimate * particles *
                                                         run::kRunBytesPerParticle / kBytesPerMb));
  const double wall_s = cost.core_seconds / double(out.cpus_per_task);
  out.time_limit_min = std::max(
      kMinTimeLimitMin, std::int64_t(std::ceil(wall_s * kTimeLimitMargin / kSecondsPerMinute)));
  return out;
}

SlurmResources covering(const SlurmResources& a, const SlurmResources& b) {
  SlurmResources out;
  out.cpus_per_task = std::max(a.cpus_per_task, b.cpus_per_task);
  out.memory_mb = a.memory_mb == 0 || b.memory_mb == 0 ? 0 : std::max(a.memory_mb, b.memory_mb);
  out.time_limit_min = a.time_limit_min == 0 || b.time_limit_min == 0
                           ? 0
                           : std::max(a.time_limit_min, b.time_limit_min);
  return out;
}

}  // namespace twinmix::orchestrator
