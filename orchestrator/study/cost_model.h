// What a run will cost, for `twinmix study --dry-run` and the SLURM time limits.
// The particle counts and the time step come from the solver itself (run::estimate_built: the
// set-up built, the stable step at t = 0); the cost per particle-step was measured with `twinmix bench --threads 1` on this
// machine (docs/performance.md, "Cost model"). Building the setup of a paper-resolution scene
// takes seconds, so this is for dry runs, not for every submission.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/scene/scene.h"

namespace twinmix::orchestrator {

struct CostEstimate {
  std::size_t particles_fluid = 0, particles_wall = 0;
  double time_step_s = 0;   // the solver's stable step at t = 0
  double steps = 0;         // end time / time step
  double core_seconds = 0;  // estimate_core_seconds(particles, steps)
  std::string error;        // when the setup could not be built
};

// One core's seconds per step, per fluid particle (the list's fluid scan, continuity and momentum
// passes, integration) and per wall particle (placement, the walls' fluid lists, the adami
// extrapolation or the single layer's boundary force), and per particle for building the setup
// (geometry, sampling, layers): relative least squares over `twinmix bench --threads 1` at dp 4
// to 0.6 mm on the kneading block, 7k to 1.0M particles (2026-12-24, the records' step;
// residuals -1.8 % to +2.5 %), and for the single layer over `twinmix bench --scene` of the
// kneading block with `wall.model` monaghan at dp 3 to 0.75 mm (2026-12-25; residuals -1.9 % to
// +1.5 %; docs/performance.md, "Cost model"). Read each pair as a model, not as the cost of a
// wall particle.
struct StepCost {
  double per_fluid_particle_s, per_wall_particle_s;
};
constexpr StepCost kAdamiStepCost{0.726e-6, 0.158e-6};
constexpr StepCost kSingleLayerStepCost{0.645e-6, 0.902e-6};
constexpr StepCost step_cost(scene::WallModel model) {
  return model == scene::WallModel::Monaghan2003 ? kSingleLayerStepCost : kAdamiStepCost;
}
constexpr double kCoreSecondsPerParticleSetup = 13.3e-6;
// A whole run's step against the bench's bare step from rest (its outputs, the stability check
// every 50 steps, a developed flow). Measured back to back on 2026-12-21: the fig09 smoke runs
// took 0.90-0.92 times the bench's step at their dp, within the machine's noise of 1; so 1
// (it was 1.11 with the double step, whose outputs were the same: docs/performance.md).
constexpr double kRunOverBenchStepCost = 1.0;

// steps x (fluid and wall particle costs of the wall model) x run overhead + setup, in seconds of
// one core.
double estimate_core_seconds(std::size_t fluid_particles, std::size_t wall_particles, double steps,
                             scene::WallModel walls);

CostEstimate estimate_cost(const nlohmann::json& resolved_scene);

}  // namespace twinmix::orchestrator
