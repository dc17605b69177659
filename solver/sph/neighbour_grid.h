// Cell-linked list with cells no smaller than the interaction radius 2h (x-fastest numbering).
// Every particle visits its 27 surrounding cells in one fixed order and the particles of a cell
// in ascending index, so each particle's sums are accumulated in the same order whatever the
// number of threads: results are bit-for-bit reproducible.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

class NeighbourGrid {
 public:
  // Sorts all particles into cells. Throws std::invalid_argument if a periodic axis holds fewer
  // than three cells (the 27-cell stencil would then visit an image twice).
  void build(const Particles& particles, const Domain& domain, double radius);

  // Calls f(j, dx, dy, dz, r2) for every particle j != i within the radius of particle i, where
  // (dx, dy, dz) = r_i - r_j (minimum image) and r2 its squared length.
  template <class F>
  void for_each_neighbour(const Particles& ps, std::size_t i, F&& f) const {
    const double xi = ps.x[i], yi = ps.y[i], zi = ps.z[i];
    const std::int32_t c = cell_of_[i];
    const std::int32_t cx = c % n_[0], cy = (c / n_[0]) % n_[1], cz = c / (n_[0] * n_[1]);
    for (int oz = -1; oz <= 1; ++oz) {
      const std::int32_t kz = neighbour_index(2, cz + oz);
      if (kz < 0) continue;
      for (int oy = -1; oy <= 1; ++oy) {
        const std::int32_t ky = neighbour_index(1, cy + oy);
        if (ky < 0) continue;
        for (int ox = -1; ox <= 1; ++ox) {
          const std::int32_t kx = neighbour_index(0, cx + ox);
          if (kx < 0) continue;
          const std::int32_t cell = kx + n_[0] * (ky + n_[1] * kz);
          for (std::int32_t s = start_[cell]; s < start_[cell + 1]; ++s) {
            const std::uint32_t j = order_[s];
            if (j == i) continue;
            const double dx = domain_.wrap_delta(0, xi - ps.x[j]);
            const double dy = domain_.wrap_delta(1, yi - ps.y[j]);
            const double dz = domain_.wrap_delta(2, zi - ps.z[j]);
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < radius2_) f(j, dx, dy, dz, r2);
          }
        }
      }
    }
  }

  std::array<std::int32_t, 3> cells() const { return n_; }

 private:
  std::int32_t neighbour_index(int axis, std::int32_t k) const {
    if (k >= 0 && k < n_[axis]) return k;
    if (!domain_.periodic[axis]) return -1;
    return k < 0 ? k + n_[axis] : k - n_[axis];
  }

  Domain domain_;
  std::array<double, 3> lo_{};
  std::array<double, 3> cell_size_{};
  std::array<std::int32_t, 3> n_{1, 1, 1};
  double radius2_ = 0;
  std::vector<std::int32_t> cell_of_;  // cell of each particle
  std::vector<std::int32_t> start_;    // first slot of each cell in order_, plus an end marker
  std::vector<std::uint32_t> order_;   // particle indices sorted by cell, stable
};

}  // namespace twinmix::sph
