// What a run will cost, for `twinmix study --dry-run` (and later for cluster time limits).
// The particle count and the time step come from the solver itself (run::build_setup, the stable
// step at t = 0); the cost per particle-step is a PLACEHOLDER constant: the performance engineer
// replaces estimate_core_seconds() with a measured model. Building the setup of a paper-resolution
// scene takes seconds, so this is for dry runs, not for every submission.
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

// Placeholder: seconds of one core per particle per step.
constexpr double kPlaceholderSecondsPerParticleStep = 1e-6;

double estimate_core_seconds(std::size_t particles, double steps);

CostEstimate estimate_cost(const nlohmann::json& resolved_scene);

}  // namespace twinmix::orchestrator
