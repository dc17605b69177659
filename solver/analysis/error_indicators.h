// A run's own error indicators: how far the weakly compressible fluid strays from its reference
// density, whether mass and volume are conserved, and whether fluid has got into a solid.
#pragma once

#include <cstddef>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

// max over the fluid of |rho / rho0 - 1| (non-finite densities are skipped).
double max_density_deviation(const sph::Particles& ps, double rho0_kg_m3);

// Sum of the fluid masses, kg.
double fluid_mass(const sph::Particles& ps);

// Fluid particles that have got into a solid:
//  inside: the nearest wall particle within dp lies in front of the fluid particle by more than
//          kInsideToleranceDp dp along its normal (the normal points into the fluid), that is
//          (x_f - x_w) . n_w < -kInsideToleranceDp dp;
//  escaped: more than dp outside the box of the wall particles along an axis that is not
//           periodic (out of reach of the test above).
// The tolerance clears the corners of the wall: beside the step between two kneading discs the
// nearest wall particle can sit on the next disc with a radial normal, and fluid particles in the
// free space then lie up to 0.13 dp behind its tangent plane (the paper's base case at t = 0,
// checked against the exact distance function of solver/geometry). With multi-layer (Adami) walls
// the nearest particle is a dummy layer half a spacing behind the surface, so a penetration
// counts from about 0.75 dp deep; with single-layer (Monaghan) walls from 0.25 dp.
constexpr double kInsideToleranceDp = 0.25;

struct SolidPenetration {
  std::size_t inside = 0;
  std::size_t escaped = 0;
};

SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const sph::Domain& domain,
                                       double dp_m);

// Fluid particles with a non-finite position, velocity or density.
std::size_t count_non_finite(const sph::Particles& ps);

}  // namespace twinmix::analysis
