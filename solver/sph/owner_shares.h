// The threads' shares of a loop over particles. Every parallel pass splits the fluid [0, n_fluid)
// and the walls [n_fluid, n) separately into OpenMP's static shares, so that the thread that
// writes a particle's data in one pass (its records, its rates, its list) is the one that reads
// it in the next: on a machine of this kind a cache line written by one core and then read or
// written by the other costs several times a line of one's own (docs/performance.md, "One owner
// per line"). The loops over the fluid alone (`schedule(static)` over [0, n_fluid)) get the same
// shares as the fluid part here.
#pragma once

#include <algorithm>
#include <cstddef>

namespace twinmix::sph {

// body(i) for every i in [first, last), the fluid's and the walls' indices each in static shares.
template <class Body>
void for_each_in_owner_shares(std::size_t n_fluid, std::size_t first, std::size_t last, Body&& body) {
  const std::size_t fluid_end = std::min(last, n_fluid), wall_begin = std::max(first, n_fluid);
#pragma omp parallel
  {
#pragma omp for schedule(static) nowait
    for (std::size_t i = first; i < fluid_end; ++i) body(i);
#pragma omp for schedule(static)
    for (std::size_t i = wall_begin; i < last; ++i) body(i);
  }
}

}  // namespace twinmix::sph
