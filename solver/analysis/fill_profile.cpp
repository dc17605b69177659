#include "solver/analysis/fill_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace twinmix::analysis {

std::vector<double> fluid_volume_per_bin(const sph::Particles& ps, const sph::Domain& domain,
                                         int bins, double slab_m) {
  if (!domain.periodic[2]) throw std::invalid_argument("fill profile: z must be periodic");
  if (bins <= 0 || !(slab_m > 0)) throw std::invalid_argument("fill profile: bins and slab > 0");
  const double lo = domain.lo[2], length = domain.length(2), width = length / bins;
  std::vector<double> volume(bins, 0.0);
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double v = ps.mass[i] / ps.rho[i];
    if (!std::isfinite(v) || !std::isfinite(ps.z[i])) continue;
    // The slab [a, b) in bin coordinates, a in [0, bins); it may wrap past the end.
    double a = (domain.wrap_position(2, ps.z[i] - 0.5 * slab_m) - lo) / width;
    double rest = slab_m / width;  // slab length still to deposit, in bins
    while (rest > 0) {
      const int k = std::min(bins - 1, static_cast<int>(std::floor(a)));
      const double piece = std::min(rest, (k + 1) - a);
      volume[k] += v * piece / (slab_m / width);
      rest -= piece;
      a = k + 1 >= bins ? 0.0 : double(k + 1);
    }
  }
  return volume;
}

double fluid_volume(const sph::Particles& ps) {
  double v = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) v += ps.mass[i] / ps.rho[i];
  return v;
}

}  // namespace twinmix::analysis
