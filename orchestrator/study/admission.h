// Admission control (issue 22): before a study is stored or anything of it runs, each run's
// particle count, memory and core-seconds are estimated from its geometry and time step
// (run::estimate, the cost model's cost per particle-step) and the study is refused, naming the
// run, its estimate and the limit, when a run would not fit the machine; a study of more runs
// than max_runs needs an explicit allow_large. Every submission path calls it: `twinmix study`
// (local and SLURM) and POST /api/studies. The runs it admits are then launched with a memory
// limit from the same estimate (run_memory_limit_bytes).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "orchestrator/study/study.h"
#include "solver/run/estimate.h"

namespace twinmix::orchestrator {

struct AdmissionLimits {
  static constexpr std::size_t kDefaultMaxRuns = 1000;
  // A run estimated beyond a week of every core of the machine is refused by default.
  static constexpr double kDefaultMaxRunMachineDays = 7;
  double max_memory_bytes = 0;  // per run; 0: no limit
  double max_core_seconds = 0;  // per run; 0: no limit
  std::size_t max_runs = kDefaultMaxRuns;
  bool allow_large = false;  // accept more than max_runs runs
};

// Half the machine's physical memory per run, a week of all its cores per run, kDefaultMaxRuns
// runs.
AdmissionLimits default_admission_limits();

// The address-space limit (RLIMIT_AS) a run is launched with when none is configured: twice its
// estimated resident memory, plus what the program maps beyond its resident pages (libraries,
// thread stacks, one malloc arena of 64 MiB reserved per thread). Measured with 1, 2 and 16
// threads: VmPeak 40 / 174 / 1145 MB against VmHWM 23 / 23 / 24 MB at 14.6k particles
// (docs/reliability.md). 0 when the scene cannot be estimated.
// A build with AddressSanitizer launches its runs without one: ASan reserves terabytes of
// address space for its shadow memory at start, so any RLIMIT_AS stops an instrumented run
// before its first step (an explicit --memory-limit-mb still applies).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kDefaultRunMemoryLimits = false;
#else
inline constexpr bool kDefaultRunMemoryLimits = true;
#endif
constexpr double kRunAddressSpaceBaseBytes = 256.0 * (1 << 20);
constexpr double kRunAddressSpacePerThreadBytes = 192.0 * (1 << 20);
constexpr double kRunMemoryLimitOverEstimate = 2;
double run_memory_limit_bytes(const run::RunEstimate& estimate, int threads);
// The limit a run of this scene is launched with when none is configured: the one above, 0 when
// the scene cannot be estimated or under kDefaultRunMemoryLimits = false.
double run_memory_limit_bytes(const nlohmann::json& resolved_scene, int threads);

// The reasons to refuse `study` (empty: admitted). One error per refused run, at its point.
std::vector<StudyError> admit(const ExpandedStudy& study, const AdmissionLimits& limits);

}  // namespace twinmix::orchestrator
