// Cell-linked list with cells of half the interaction radius, numbered x-fastest, so that the
// 5 x 5 x 5 stencil around a particle is 25 runs of contiguous cells. The grid keeps a copy of the
// positions in cell order, which the distance tests stream through.
//
// Every particle visits the runs of its stencil in one fixed order and the particles of a run in
// cell order (ascending index within a cell), so each particle's sums are accumulated in the same
// order whatever the number of threads: results are bit-for-bit reproducible.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

// The neighbours of one particle, split into fluid and wall particles, in structure-of-arrays form
// so that the pair terms run as tight loops. One list per thread, reused from particle to particle;
// its arrays only grow.
struct NeighbourList {
  struct Part {
    std::vector<std::uint32_t> j;
    std::vector<double> dx, dy, dz, r2;  // r_i - r_j (minimum image) and its squared length
    std::size_t n = 0;
    std::size_t size() const { return n; }
    void push(std::uint32_t index, double x, double y, double z, double rr) {
      if (n == j.size()) grow();
      j[n] = index, dx[n] = x, dy[n] = y, dz[n] = z, r2[n] = rr;
      ++n;
    }
    void grow() {
      const std::size_t c = std::max<std::size_t>(64, 2 * j.size());
      j.resize(c), dx.resize(c), dy.resize(c), dz.resize(c), r2.resize(c);
    }
  };
  Part fluid, wall;
};

class NeighbourGrid {
 public:
  static constexpr int kReach = 2;  // cells per radius: the stencil spans -2..2 cells per axis

  // Sorts all particles into cells. Throws std::invalid_argument if a periodic axis holds fewer
  // than 2 kReach + 1 cells (the stencil would then visit an image twice).
  void build(const Particles& particles, const Domain& domain, double radius);

  // Calls f(j, dx, dy, dz, r2) for every particle j != i within the radius of particle i, where
  // (dx, dy, dz) = r_i - r_j (minimum image) and r2 its squared length.
  template <class F>
  void for_each_neighbour(const Particles& ps, std::size_t i, F&& f) const {
    const double xi = ps.x[i], yi = ps.y[i], zi = ps.z[i];
    const std::int32_t c = cell_of_[i];
    const std::int32_t cx = c % n_[0], cy = (c / n_[0]) % n_[1], cz = c / (n_[0] * n_[1]);
    for (int oz = -kReach; oz <= kReach; ++oz) {
      double shift_z;
      const std::int32_t kz = neighbour_index(2, cz + oz, shift_z);
      if (kz < 0) continue;
      for (int oy = -kReach; oy <= kReach; ++oy) {
        double shift_y;
        const std::int32_t ky = neighbour_index(1, cy + oy, shift_y);
        if (ky < 0) continue;
        const std::int32_t row = n_[0] * (ky + n_[1] * kz);
        Segment seg[2];
        const int segments = row_segments(cx, seg);
        const double ry = yi + shift_y, rz = zi + shift_z;
        for (int s = 0; s < segments; ++s) {
          const double rx = xi + seg[s].shift;
          const std::int32_t end = start_[row + seg[s].last + 1];
          for (std::int32_t k = start_[row + seg[s].first]; k < end; ++k) {
            const double dx = rx - sx_[k], dy = ry - sy_[k], dz = rz - sz_[k];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < radius2_ && order_[k] != i) f(std::size_t(order_[k]), dx, dy, dz, r2);
          }
        }
      }
    }
  }

  // Fills `out` with the neighbours of particle i, in the order for_each_neighbour visits them.
  // Branch-free compaction: every candidate is written, and the counts advance only on a hit, so
  // the 27 % hit rate of the stencil costs no branch mispredictions.
  void gather(const Particles& ps, std::size_t i, NeighbourList& out) const {
    NeighbourList::Part& fl = out.fluid;
    NeighbourList::Part& wl = out.wall;
    fl.n = 0, wl.n = 0;
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    const std::uint32_t n_fluid = static_cast<std::uint32_t>(ps.n_fluid);
    const double xi = ps.x[i], yi = ps.y[i], zi = ps.z[i];
    const std::int32_t c = cell_of_[i];
    const std::int32_t cx = c % n_[0], cy = (c / n_[0]) % n_[1], cz = c / (n_[0] * n_[1]);
    for (int oz = -kReach; oz <= kReach; ++oz) {
      double shift_z;
      const std::int32_t kz = neighbour_index(2, cz + oz, shift_z);
      if (kz < 0) continue;
      for (int oy = -kReach; oy <= kReach; ++oy) {
        double shift_y;
        const std::int32_t ky = neighbour_index(1, cy + oy, shift_y);
        if (ky < 0) continue;
        const std::int32_t row = n_[0] * (ky + n_[1] * kz);
        Segment seg[2];
        const int segments = row_segments(cx, seg);
        const double ry = yi + shift_y, rz = zi + shift_z;
        for (int s = 0; s < segments; ++s) {
          const double rx = xi + seg[s].shift;
          const std::int32_t begin = start_[row + seg[s].first], end = start_[row + seg[s].last + 1];
          const std::size_t span = static_cast<std::size_t>(end - begin);
          while (fl.n + span > fl.j.size()) fl.grow();
          while (wl.n + span > wl.j.size()) wl.grow();
          std::size_t nf = fl.n, nw = wl.n;
          for (std::int32_t k = begin; k < end; ++k) {
            const double dx = rx - sx_[k], dy = ry - sy_[k], dz = rz - sz_[k];
            const double r2 = dx * dx + dy * dy + dz * dz;
            const std::uint32_t j = order_[k];
            const bool hit = (r2 < radius2_) & (j != self);
            const bool is_fluid = j < n_fluid;
            fl.j[nf] = j, fl.dx[nf] = dx, fl.dy[nf] = dy, fl.dz[nf] = dz, fl.r2[nf] = r2;
            wl.j[nw] = j, wl.dx[nw] = dx, wl.dy[nw] = dy, wl.dz[nw] = dz, wl.r2[nw] = r2;
            nf += hit & is_fluid;
            nw += hit & !is_fluid;
          }
          fl.n = nf, wl.n = nw;
        }
      }
    }
  }

  std::array<std::int32_t, 3> cells() const { return n_; }
  // Particle indices in cell order (fluid and walls mixed).
  const std::vector<std::uint32_t>& cell_order() const { return order_; }

 private:
  struct Segment {
    std::int32_t first, last;  // cell range along x within the row, inclusive
    double shift;              // periodic image offset added to x_i
  };

  // Cell index along an axis for a stencil offset, and the periodic image shift; -1 if outside.
  std::int32_t neighbour_index(int axis, std::int32_t k, double& shift) const {
    shift = 0;
    if (k >= 0 && k < n_[axis]) return k;
    if (!domain_.periodic[axis]) return -1;
    shift = k < 0 ? domain_.length(axis) : -domain_.length(axis);
    return k < 0 ? k + n_[axis] : k - n_[axis];
  }

  // The x range cx - kReach .. cx + kReach as at most two contiguous runs of cells.
  int row_segments(std::int32_t cx, Segment seg[2]) const {
    std::int32_t lo = cx - kReach, hi = cx + kReach;
    if (!domain_.periodic[0]) {
      seg[0] = {std::max(lo, 0), std::min(hi, n_[0] - 1), 0.0};
      return 1;
    }
    const double L = domain_.length(0);
    if (lo < 0) {
      seg[0] = {lo + n_[0], n_[0] - 1, L};
      seg[1] = {0, hi, 0.0};
      return 2;
    }
    if (hi >= n_[0]) {
      seg[0] = {lo, n_[0] - 1, 0.0};
      seg[1] = {0, hi - n_[0], -L};
      return 2;
    }
    seg[0] = {lo, hi, 0.0};
    return 1;
  }

  Domain domain_;
  std::array<double, 3> lo_{};
  std::array<double, 3> cell_size_{};
  std::array<std::int32_t, 3> n_{1, 1, 1};
  double radius2_ = 0;
  std::vector<std::int32_t> cell_of_;  // cell of each particle
  std::vector<std::int32_t> start_;    // first slot of each cell in order_, plus an end marker
  std::vector<std::uint32_t> order_;   // particle indices sorted by cell, stable
  std::vector<double> sx_, sy_, sz_;   // positions in cell order
};

}  // namespace twinmix::sph
