// Admission control (issue 22): before a study is stored or anything of it runs, each run's
// particle count and memory are estimated from its geometry (run::estimate) and the study is
// refused, naming the run, its estimate and the limit, when a run would not fit the machine; a
// study of more runs than max_runs needs an explicit allow_large. Every submission path calls it:
// `twinmix study` (local and SLURM) and POST /api/studies.
#pragma once

#include <cstddef>
#include <vector>

#include "orchestrator/study.h"

namespace twinmix::orchestrator {

struct AdmissionLimits {
  static constexpr std::size_t kDefaultMaxRuns = 1000;
  double max_memory_bytes = 0;  // per run; 0: no limit
  std::size_t max_runs = kDefaultMaxRuns;
  bool allow_large = false;  // accept more than max_runs runs
};

// Half the machine's physical memory per run, kDefaultMaxRuns runs.
AdmissionLimits default_admission_limits();

// The reasons to refuse `study` (empty: admitted). One error per refused run, at its point.
std::vector<StudyError> admit(const ExpandedStudy& study, const AdmissionLimits& limits);

}  // namespace twinmix::orchestrator
