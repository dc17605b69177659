#include "orchestrator/study/cost_model.h"

#include <cmath>

#include "solver/run/estimate.h"
#include "solver/run/run.h"

namespace twinmix::orchestrator {

double estimate_core_seconds(std::size_t fluid_particles, std::size_t wall_particles, double steps,
                             scene::WallModel walls) {
  const StepCost cost = step_cost(walls);
  const double per_step = double(fluid_particles) * cost.per_fluid_particle_s +
                          double(wall_particles) * cost.per_wall_particle_s;
  return steps * per_step * kRunOverBenchStepCost +
         double(fluid_particles + wall_particles) * kCoreSecondsPerParticleSetup;
}

CostEstimate estimate_cost(const nlohmann::json& resolved_scene) {
  CostEstimate out;
  const scene::Resolution resolution = run::validate_scene(resolved_scene);
  if (!resolution.ok()) {
    out.error = scene::format_errors(resolution.errors);
    return out;
  }
  try {
    const run::RunEstimate e = run::estimate_built(resolution.scene);
    out.particles_fluid = std::size_t(e.fluid_particles);
    out.particles_wall = std::size_t(e.wall_particles);
    out.time_step_s = e.time_step_s;
    out.steps = e.steps;
    out.core_seconds = estimate_core_seconds(out.particles_fluid, out.particles_wall, out.steps,
                                             resolution.scene.wall.model);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace twinmix::orchestrator
