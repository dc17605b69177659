#include "orchestrator/cost_model.h"

#include <cmath>

#include "solver/run/run.h"
#include "solver/sph/constants.h"
#include "solver/sph/stages.h"

namespace twinmix::orchestrator {

double estimate_core_seconds(std::size_t fluid_particles, std::size_t wall_particles, double steps) {
  const double per_step = double(fluid_particles) * kCoreSecondsPerFluidParticleStep +
                          double(wall_particles) * kCoreSecondsPerWallParticleStep;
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
    // The packed start unrelaxed: its particle count and time step are the relaxed one's.
    geometry::StartOptions unrelaxed;
    unrelaxed.relax = false;
    sph::Setup setup = run::build_setup(resolution.scene, unrelaxed);
    setup.particles.finalise();  // the per-kind arrays the time step reads (as Simulation does)
    const sph::Constants constants = sph::derive_constants(resolution.scene, setup);
    out.particles_fluid = setup.particles.n_fluid;
    out.particles_wall = setup.particles.n_wall();
    out.time_step_s = sph::stable_time_step(setup.particles, constants);
    if (out.time_step_s > 0) out.steps = std::ceil(resolution.scene.time.end_s / out.time_step_s);
    out.core_seconds = estimate_core_seconds(out.particles_fluid, out.particles_wall, out.steps);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace twinmix::orchestrator
