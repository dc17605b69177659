#include "orchestrator/study/admission.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include "orchestrator/study/cost_model.h"
#include "solver/run/run.h"

namespace twinmix::orchestrator {
namespace {

constexpr double kMiB = 1 << 20;
constexpr double kShareOfMachinePerRun = 0.5;
constexpr double kSecondsPerDay = 86400;
constexpr double kSecondsPerHour = 3600;

std::string mib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MiB", bytes / kMiB);
  return text;
}

std::string core_hours(double core_seconds) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g core-hours", core_seconds / kSecondsPerHour);
  return text;
}

std::string figure(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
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
  const double cores = std::max(1u, std::thread::hardware_concurrency());
  limits.max_core_seconds = AdmissionLimits::kDefaultMaxRunMachineDays * kSecondsPerDay * cores;
  return limits;
}

double run_memory_limit_bytes(const run::RunEstimate& e, int threads) {
  return kRunMemoryLimitOverEstimate * e.memory_bytes + kRunAddressSpaceBaseBytes +
         kRunAddressSpacePerThreadBytes * std::max(1, threads);
}

double run_memory_limit_bytes(const nlohmann::json& resolved_scene, int threads) {
  if (!kDefaultRunMemoryLimits) return 0;
  const scene::Resolution resolution = run::validate_scene(resolved_scene);
  if (!resolution.ok()) return 0;
  try {
    return run_memory_limit_bytes(run::estimate(resolution.scene), threads);
  } catch (const std::exception&) {
    return 0;  // the run itself fails with the reason
  }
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
  if (limits.max_memory_bytes <= 0 && limits.max_core_seconds <= 0) return errors;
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
    const std::string run = "run " + point.run_id.substr(0, 16) + " would need about " +
                            count(e.fluid_particles) + " fluid and " + count(e.wall_particles) +
                            " wall particles, ";
    if (limits.max_memory_bytes > 0 && e.memory_bytes > limits.max_memory_bytes) {
      errors.push_back({"points[" + std::to_string(i) + "]", "resolution.dp_mm",
                        run + mib(e.memory_bytes) + " of memory, beyond the " +
                            mib(limits.max_memory_bytes) + " a run may use here",
                        {i}});
      continue;
    }
    const double core_seconds = estimate_core_seconds(std::size_t(e.fluid_particles),
                                                      std::size_t(e.wall_particles), e.steps,
                                                      resolution.scene.wall.model);
    if (limits.max_core_seconds > 0 && core_seconds > limits.max_core_seconds) {
      errors.push_back({"points[" + std::to_string(i) + "]", "time.end_s",
                        run + count(e.steps) + " steps of " + figure(e.time_step_s * 1e6) +
                            " us to t = " + figure(resolution.scene.time.end_s) + " s, " +
                            core_hours(core_seconds) + ", beyond the " +
                            core_hours(limits.max_core_seconds) + " a run may take here",
                        {i}});
    }
  }
  return errors;
}

}  // namespace twinmix::orchestrator
