// What a run will cost, for `twinmix study --dry-run` and the SLURM time limits.
// The particle counts and the time step come from the solver itself (run::estimate_built: the
// set-up built, the stable step at t = 0); the cost per particle-step was measured with `twinmix bench --threads 1` on this
// machine (docs/performance.md, "Cost model"). Building the setup of a paper-resolution scene
// takes seconds, so this is for dry runs, not for every submission.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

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
// extrapolation), and per particle for building the setup (geometry, sampling, layers): relative
// least squares over `twinmix bench --threads 1` at dp 4 to 0.6 mm on the kneading block, 7k to
// 1.0M particles (2026-12-24, the records' step; residuals -1.8 % to +2.5 %,
// docs/performance.md). Read the pair as a model, not as the cost of a wall particle.
constexpr double kCoreSecondsPerFluidParticleStep = 0.726e-6;
constexpr double kCoreSecondsPerWallParticleStep = 0.158e-6;
constexpr double kCoreSecondsPerParticleSetup = 13.3e-6;
// A whole run's step against the bench's bare step from rest (its outputs, the stability check
// every 50 steps, a developed flow). Measured back to back on 2026-12-21: the fig09 smoke runs
// took 0.90-0.92 times the bench's step at their dp, within the machine's noise of 1; so 1
// (it was 1.11 with the double step, whose outputs were the same: docs/performance.md).
constexpr double kRunOverBenchStepCost = 1.0;

// steps x (fluid and wall particle costs) x run overhead + setup, in seconds of one core.
double estimate_core_seconds(std::size_t fluid_particles, std::size_t wall_particles, double steps);

CostEstimate estimate_cost(const nlohmann::json& resolved_scene);

}  // namespace twinmix::orchestrator
