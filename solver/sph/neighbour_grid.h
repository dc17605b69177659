// Cell-linked list with cells of half the interaction radius, numbered x-fastest, so that the
// 5 x 5 x 5 stencil around a particle is 25 runs of contiguous cells. Fluid and wall particles are
// sorted into two separate copies of the cells, each with its positions in cell order, which the
// distance tests stream through: a pass that needs only the fluid (the wall extrapolation) never
// tests a wall particle, and a gather fills each list from its own copy.
//
// Every particle visits the runs of its stencil in one fixed order and the particles of a run in
// cell order (ascending index within a cell), fluid before walls, so each particle's sums are
// accumulated in the same order whatever the number of threads: results are bit-for-bit
// reproducible.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

// Thrown by NeighbourGrid::build when the particles have spread too far for a grid of bounded
// size: a particle has escaped (or is not finite). A run reports it as unstable.
struct ParticlesSpreadTooFar : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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
  std::vector<std::uint32_t> hits;  // scratch: slots of the candidates within the radius
};

class NeighbourGrid {
 public:
  static constexpr int kReach = 2;  // cells per radius: the stencil spans -2..2 cells per axis
  static constexpr std::int64_t kMaxCellsPerParticle = 64;
  static constexpr std::int64_t kMinCellCap = std::int64_t(1) << 24;  // 3 x 64 MiB of cell starts

  // Sorts all particles into cells. Throws ParticlesSpreadTooFar when the cells would number more
  // than kMaxCellsPerParticle per particle (and more than kMinCellCap), which only escaped
  // particles do: a scene's grid has fewer cells than particles (the box of the walls, cells of
  // h). Throws std::invalid_argument if a periodic axis holds fewer
  // than 2 kReach + 1 cells (the stencil would then visit an image twice).
  void build(const Particles& particles, const Domain& domain, double radius);

  // Calls f(j, dx, dy, dz, r2) for every particle j != i within the radius of particle i, where
  // (dx, dy, dz) = r_i - r_j (minimum image) and r2 its squared length: the fluid first, then
  // the walls.
  template <class F>
  void for_each_neighbour(const Particles& ps, std::size_t i, F&& f) const {
    for_each_fluid_neighbour(ps, i, f);
    visit(wall_, ps, i, f, radius2_);
  }
  // The same, over the fluid neighbours only.
  template <class F>
  void for_each_fluid_neighbour(const Particles& ps, std::size_t i, F&& f) const {
    visit(fluid_, ps, i, f, radius2_);
  }

  // The same, over the wall particles within half the radius only (the 3 x 3 x 3 cells around
  // particle i): a fifth of the stencil, for a wall particle known to be near.
  template <class F>
  void for_each_wall_within_half_radius(const Particles& ps, std::size_t i, F&& f) const {
    visit<1>(wall_, ps, i, f, radius2_ / 4);
  }

  // Fills `out` with the neighbours of particle i, in the order for_each_neighbour visits them.
  void gather(const Particles& ps, std::size_t i, NeighbourList& out) const {
    gather_part(fluid_, ps, i, out.fluid, out.hits);
    gather_part(wall_, ps, i, out.wall, out.hits);
  }

  std::array<std::int32_t, 3> cells() const { return n_; }
  // Fluid particle indices in cell order.
  const std::vector<std::uint32_t>& fluid_cell_order() const { return fluid_.order; }

 private:
  struct Segment {
    std::int32_t first, last;  // cell range along x within the row, inclusive
    double shift;              // periodic image offset added to x_i
  };
  // One kind of particle (fluid or wall) sorted by cell.
  struct SortedCells {
    std::vector<std::int32_t> start;   // first slot of each cell, plus an end marker
    std::vector<std::uint32_t> order;  // particle indices sorted by cell, stable
    std::vector<double> sx, sy, sz;    // positions in cell order
  };

  void sort_into(SortedCells& cells, std::size_t first, std::size_t last, const Particles& ps);

  // Calls run(begin, end, rx, ry, rz) for the runs of slots of `cells` in the stencil of
  // particle i (Reach cells either side along each axis), with (rx, ry, rz) the position of i
  // shifted to the run's periodic image.
  template <int Reach = kReach, class Run>
  void for_each_run(const SortedCells& cells, const Particles& ps, std::size_t i, Run&& run) const {
    const std::int32_t c = cell_of_[i];
    const std::int32_t cx = c % n_[0], cy = (c / n_[0]) % n_[1], cz = c / (n_[0] * n_[1]);
    for (int oz = -Reach; oz <= Reach; ++oz) {
      double shift_z;
      const std::int32_t kz = neighbour_index(2, cz + oz, shift_z);
      if (kz < 0) continue;
      for (int oy = -Reach; oy <= Reach; ++oy) {
        double shift_y;
        const std::int32_t ky = neighbour_index(1, cy + oy, shift_y);
        if (ky < 0) continue;
        const std::int32_t row = n_[0] * (ky + n_[1] * kz);
        Segment seg[2];
        const int segments = row_segments(cx, Reach, seg);
        for (int s = 0; s < segments; ++s) {
          run(cells.start[row + seg[s].first], cells.start[row + seg[s].last + 1],
              ps.x[i] + seg[s].shift, ps.y[i] + shift_y, ps.z[i] + shift_z);
        }
      }
    }
  }

  template <int Reach = kReach, class F>
  void visit(const SortedCells& cells, const Particles& ps, std::size_t i, F& f,
             double within2) const {
    for_each_run<Reach>(cells, ps, i, [&](std::int32_t begin, std::int32_t end, double rx, double ry, double rz) {
      for (std::int32_t k = begin; k < end; ++k) {
        const double dx = rx - cells.sx[k], dy = ry - cells.sy[k], dz = rz - cells.sz[k];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 < within2 && cells.order[k] != i) f(std::size_t(cells.order[k]), dx, dy, dz, r2);
      }
    });
  }

  // Two phases per run: a branch-free scan that writes every candidate's slot and advances only
  // on a hit (the 27 % hit rate of the stencil costs no branch mispredictions and one store per
  // candidate), then the hits' separations into the list.
  void gather_part(const SortedCells& cells, const Particles& ps, std::size_t i,
                   NeighbourList::Part& out, std::vector<std::uint32_t>& hits) const {
    out.n = 0;
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    for_each_run(cells, ps, i, [&](std::int32_t begin, std::int32_t end, double rx, double ry, double rz) {
      const std::size_t span = static_cast<std::size_t>(end - begin);
      if (hits.size() < span) hits.resize(std::max<std::size_t>(2 * span, 64));
      std::size_t n = 0;
      for (std::int32_t k = begin; k < end; ++k) {
        const double dx = rx - cells.sx[k], dy = ry - cells.sy[k], dz = rz - cells.sz[k];
        const double r2 = dx * dx + dy * dy + dz * dz;
        hits[n] = static_cast<std::uint32_t>(k);
        n += (r2 < radius2_) & (cells.order[k] != self);
      }
      while (out.n + n > out.j.size()) out.grow();
      for (std::size_t h = 0; h < n; ++h) {
        const std::uint32_t k = hits[h];
        const double dx = rx - cells.sx[k], dy = ry - cells.sy[k], dz = rz - cells.sz[k];
        const std::size_t m = out.n++;
        out.j[m] = cells.order[k], out.dx[m] = dx, out.dy[m] = dy, out.dz[m] = dz;
        out.r2[m] = dx * dx + dy * dy + dz * dz;
      }
    });
  }

  // Cell index along an axis for a stencil offset, and the periodic image shift; -1 if outside.
  std::int32_t neighbour_index(int axis, std::int32_t k, double& shift) const {
    shift = 0;
    if (k >= 0 && k < n_[axis]) return k;
    if (!domain_.periodic[axis]) return -1;
    shift = k < 0 ? domain_.length(axis) : -domain_.length(axis);
    return k < 0 ? k + n_[axis] : k - n_[axis];
  }

  // The x range cx - reach .. cx + reach as at most two contiguous runs of cells.
  int row_segments(std::int32_t cx, int reach, Segment seg[2]) const {
    std::int32_t lo = cx - reach, hi = cx + reach;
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
  std::int64_t n_cells_ = 0;
  double radius2_ = 0;
  std::vector<std::int32_t> cell_of_;  // cell of each particle
  SortedCells fluid_, wall_;
};

}  // namespace twinmix::sph
