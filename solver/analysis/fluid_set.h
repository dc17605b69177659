// Light particle sets for the analyses: the fluid particles alone (positions, mass, density),
// ordered by index or by identity. NeighbourGrid reads only x, y, z, so a set with those filled
// is enough for a neighbour search.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/sph/particles.h"

namespace twinmix::analysis {

// The fluid particles of `ps` in index order, with x, y, z, mass and rho (other fields empty).
sph::Particles fluid_positions(const sph::Particles& ps);

// For each fluid particle index i, the slot of its identity: slot[i] = ps.id[i]. Throws
// std::logic_error unless the fluid identities are exactly 0 .. n_fluid - 1 (as created).
std::vector<std::uint32_t> fluid_slots(const sph::Particles& ps);

}  // namespace twinmix::analysis
