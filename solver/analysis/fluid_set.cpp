#include "solver/analysis/fluid_set.h"

#include <stdexcept>

namespace twinmix::analysis {

sph::Particles fluid_positions(const sph::Particles& ps) {
  const std::size_t n = ps.n_fluid;
  sph::Particles f;
  f.x.assign(ps.x.begin(), ps.x.begin() + n);
  f.y.assign(ps.y.begin(), ps.y.begin() + n);
  f.z.assign(ps.z.begin(), ps.z.begin() + n);
  f.mass.assign(ps.mass.begin(), ps.mass.begin() + n);
  f.rho.assign(ps.rho.begin(), ps.rho.begin() + n);
  f.n_fluid = n;
  return f;
}

std::vector<std::uint32_t> fluid_slots(const sph::Particles& ps) {
  const std::size_t n = ps.n_fluid;
  std::vector<std::uint32_t> slot(n);
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t id = ps.id[i];
    if (id >= n || seen[id]) {
      throw std::logic_error("analysis: fluid particle identities must be 0 .. n_fluid - 1");
    }
    seen[id] = true;
    slot[i] = id;
  }
  return slot;
}

}  // namespace twinmix::analysis
