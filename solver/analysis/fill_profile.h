// The fill profile along z: the fraction of the free cross-section that holds fluid, per axial
// bin (the build-up of fluid in reverse-handed kneading blocks, the paper's Figures 18-19).
#pragma once

#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

// Fluid volume m/rho per axial bin of the periodic z range [lo, hi). Each particle's volume is
// spread uniformly over the slab [z - slab/2, z + slab/2) that it fills on the initial lattice
// (slab = dp), so a lattice fills every bin equally whatever the bin width.
std::vector<double> fluid_volume_per_bin(const sph::Particles& ps, const sph::Domain& domain,
                                         int bins, double slab_m);

// Sum of m/rho over the fluid.
double fluid_volume(const sph::Particles& ps);

}  // namespace twinmix::analysis
