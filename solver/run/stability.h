// Instability detection during a run: the run stops with status "unstable" and says when, where
// and what went out of bounds.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "solver/analysis/error_indicators.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"

namespace twinmix::run {

struct Instability {
  double t_s;
  std::size_t step;
  std::uint32_t particle;  // id of the particle at creation
  double x_m, y_m, z_m;
  std::string what;  // e.g. "density deviation 0.13 exceeds 0.1"

  nlohmann::json to_json() const;
};

using analysis::ExactDepth;

// Bounds (scene group `stability`): every fluid value finite; |rho / rho0 - 1| below
// max_density_deviation; speed below the speed of sound; no fluid particle deeper than
// max_wall_penetration_dp behind a wall surface (analysis::WallPenetration, from the wall
// particles; where it flags a particle and exact_depth is given, the exact geometry decides:
// the wall particles' tangent planes put particles in a clearance narrower than dp, or beside a
// flight's tip, a spacing and more behind a surface they are in front of) or escaped from the
// box of the walls. Returns the first fluid particle (lowest index) that breaks a bound, so the
// report does not depend on the thread count.
std::optional<Instability> check_stability(const sph::Simulation& sim,
                                           const scene::StabilityParams& bounds,
                                           const ExactDepth& exact_depth = {});

// The report for a step that stopped because the particles spread too far for the neighbour grid
// (sph::ParticlesSpreadTooFar, between two checks): the first non-finite fluid particle, else
// the one farthest from the centre of the walls' box; `why` is the grid's message.
Instability spread_too_far(const sph::Simulation& sim, const std::string& why);

// The report of a step stopped by a collapse (sph::ParticlesCrowded): its particle, and why.
Instability crowded(const sph::Simulation& sim, const sph::ParticlesCrowded& e);

}  // namespace twinmix::run
