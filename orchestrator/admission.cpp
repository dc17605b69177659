#include "orchestrator/admission.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>

#include "solver/run/estimate.h"
#include "solver/run/run.h"

namespace twinmix::orchestrator {
namespace {

constexpr double kMiB = 1 << 20;
constexpr double kShareOfMachinePerRun = 0.5;

std::string mib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MiB", bytes / kMiB);
  return text;
}

std::string count(double n) {
  char text[32];
  std::snprintf(text, sizeof text, n < 1e7 ? "%.0f" : "%.3g", n);
  return text;
}

}  // namespace

AdmissionLimits default_admission_limits() {
  AdmissionLimits limits;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) limits.max_memory_bytes = kShareOfMachinePerRun * double(pages) * double(page);
  return limits;
}

std::vector<StudyError> admit(const ExpandedStudy& study, const AdmissionLimits& limits) {
  std::vector<StudyError> errors;
  if (study.points.size() > limits.max_runs && !limits.allow_large) {
    errors.push_back({"axes", "",
                      "the study has " + std::to_string(study.points.size()) +
                          " points, more than the limit of " + std::to_string(limits.max_runs) +
                          "; submit it with allow_large (HTTP: ?allow_large=true; CLI: "
                          "--allow-large-study) if that is meant",
                      {}});
    return errors;
  }
  if (limits.max_memory_bytes <= 0) return errors;
  for (std::size_t i = 0; i < study.points.size(); ++i) {
    const StudyPoint& point = study.points[i];
    const scene::Resolution resolution = run::validate_scene(point.scene);
    if (!resolution.ok()) continue;  // expand_study reported it already
    run::RunEstimate e;
    try {
      e = run::estimate(resolution.scene);
    } catch (const std::exception&) {
      continue;  // an impossible geometry: the run itself fails with the reason
    }
    if (e.memory_bytes <= limits.max_memory_bytes) continue;
    errors.push_back({"points[" + std::to_string(i) + "]", "resolution.dp_mm",
                      "run " + point.run_id.substr(0, 16) + " would need about " +
                          count(e.fluid_particles) + " fluid and " + count(e.wall_particles) +
                          " wall particles, " + mib(e.memory_bytes) + " of memory, beyond the " +
                          mib(limits.max_memory_bytes) + " a run may use here",
                      {i}});
  }
  return errors;
}

}  // namespace twinmix::orchestrator
