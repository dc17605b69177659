// Cell-linked list with cells of the interaction radius, numbered x-fastest, so that the 3 x 3 x 3
// stencil around a particle is 9 runs of contiguous cells (cells of half the radius, 25 runs of a
// 5 x 5 x 5 stencil, scanned 42 % fewer candidates but gathered them per cell of 3.4 particles
// instead of 27: the step took 1.3 x as long, docs/performance.md). Fluid and wall particles are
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
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/index_buffer.h"
#include "solver/sph/pair_loops.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

// Thrown by NeighbourGrid::build when the particles have spread too far for a grid of bounded
// size: a particle has escaped (or is not finite). A run reports it as unstable.
struct ParticlesSpreadTooFar : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Thrown by NeighbourGrid::build when more fluid particles share a cell than the bound it was
// given: a collapse, whose neighbour lists would grow as the square of the crowd. `particle` is
// the first fluid particle of the most crowded cell.
struct ParticlesCrowded : ParticlesSpreadTooFar {
  ParticlesCrowded(const std::string& what, std::size_t particle_index)
      : ParticlesSpreadTooFar(what), particle(particle_index) {}
  std::size_t particle;
};

class NeighbourGrid {
 public:
  static constexpr int kReach = 1;  // cells per radius: the stencil spans -1..1 cells per axis
  static constexpr double kFloatScanMargin = 1e-4;  // of the squared radius (append_*)
  static constexpr std::size_t kScanSlice = 128;    // candidates scanned at a time (append_*)
  // The bounds on the grid's size, as a volume: they were 64 cells a particle and 2^24 cells with
  // cells of h, and the cells are now 8 times their volume.
  static constexpr std::int64_t kMaxCellsPerParticle = 8;
  static constexpr std::int64_t kMinCellCap = std::int64_t(1) << 21;  // 3 x 8 MiB of cell starts

  // Sorts all particles into cells. Throws ParticlesSpreadTooFar when the cells would number more
  // than kMaxCellsPerParticle per particle (and more than kMinCellCap), which only escaped
  // particles do: a scene's grid has fewer cells than particles (the box of the walls, cells of
  // 2h). Throws std::invalid_argument if a periodic axis is not longer than twice the radius
  // (a particle could then see another through two images). Throws ParticlesCrowded when a
  // cell holds more than max_fluid_per_cell fluid particles (0: no bound).
  void build(const Particles& particles, const Domain& domain, double radius,
             std::size_t max_fluid_per_cell = 0);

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
  // The same, over the wall neighbours only.
  template <class F>
  void for_each_wall_neighbour(const Particles& ps, std::size_t i, F&& f) const {
    visit(wall_, ps, i, f, radius2_);
  }

  // The candidates of one cell's stencil, gathered once for all the particles of the cell: their
  // float positions relative to the grid's origin, moved to the image the stencil sees, and their
  // indices, in the order for_each_neighbour visits them. One per thread and kind of particle.
  struct Candidates {
    std::vector<float> x, y, z;
    std::vector<std::uint32_t> j;
    std::size_t n = 0;
    std::int32_t cell = -1;
    std::uint64_t build = 0;  // the grid build the candidates were gathered from
  };

  // Appends to `out` the indices of the fluid (wall) particles j != i within the radius of
  // particle i (and, within kFloatScanMargin of it, perhaps a few beyond), in the order
  // for_each_neighbour visits them. `cache` holds the candidates of the last cell asked for.
  void append_fluid_neighbours(const Particles& ps, std::size_t i, Candidates& cache,
                               IndexBuffer& out) const {
    append(fluid_, ps, i, cache, out);
  }
  void append_wall_neighbours(const Particles& ps, std::size_t i, Candidates& cache,
                              IndexBuffer& out) const {
    append(wall_, ps, i, cache, out);
  }

  std::array<std::int32_t, 3> cells() const { return n_; }
  const Domain& domain() const { return domain_; }
  double radius() const { return std::sqrt(radius2_); }
  // Fluid (wall) particle indices in cell order.
  const std::vector<std::uint32_t>& fluid_cell_order() const { return fluid_.order; }
  const std::vector<std::uint32_t>& wall_cell_order() const { return wall_.order; }

 private:
  struct Segment {
    std::int32_t first, last;  // cell range along x within the row, inclusive
    double shift;              // periodic image offset added to x_i
  };
  // One kind of particle (fluid or wall) sorted by cell.
  struct SortedCells {
    std::vector<std::int32_t> start;   // first slot of each cell, plus an end marker
    std::vector<std::uint32_t> order;  // particle indices sorted by cell, stable
    std::vector<float> fx, fy, fz;     // positions in cell order, relative to the grid's origin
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
        const std::uint32_t j = cells.order[k];
        const double dx = rx - ps.x[j], dy = ry - ps.y[j], dz = rz - ps.z[j];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 < within2 && j != i) f(std::size_t(j), dx, dy, dz, r2);
      }
    });
  }

  // The float scan of pair_loops.h over the cell's candidates, against the radius widened by
  // kFloatScanMargin: float positions relative to the grid's origin are within a few 1e-8 m of
  // the true ones, so no pair within the radius is missed; the few beyond it that come too are
  // pairs the kernel gives exactly zero.
  void append(const SortedCells& cells, const Particles& ps, std::size_t i, Candidates& cache,
              IndexBuffer& out) const {
    if (cache.cell != cell_of_[i] || cache.build != build_count_) gather_candidates(cells, ps, i, cache);
    const float qx = float(ps.x[i] - lo_[0]), qy = float(ps.y[i] - lo_[1]), qz = float(ps.z[i] - lo_[2]);
    const float r2max = float(radius2_ * (1 + kFloatScanMargin));
    // In slices, so that the list needs room for a slice beyond what it holds, not for every
    // candidate.
    for (std::size_t first = 0; first < cache.n; first += kScanSlice) {
      const std::size_t last = std::min(cache.n, first + kScanSlice);
      out.n += scan_candidates(cache.x.data(), cache.y.data(), cache.z.data(), cache.j.data(),
                               first, last, qx, qy, qz, r2max, static_cast<std::uint32_t>(i),
                               out.room(last - first));
    }
  }

  void gather_candidates(const SortedCells& cells, const Particles& ps, std::size_t i,
                         Candidates& cache) const {
    cache.cell = cell_of_[i], cache.build = build_count_, cache.n = 0;
    for_each_run(cells, ps, i, [&](std::int32_t begin, std::int32_t end, double rx, double ry, double rz) {
      const std::size_t count = static_cast<std::size_t>(end - begin), at = cache.n;
      if (at + count > cache.j.size()) {
        const std::size_t c = std::max<std::size_t>(2 * (at + count), 512);
        cache.x.resize(c), cache.y.resize(c), cache.z.resize(c), cache.j.resize(c);
      }
      // The image shift moves the candidates instead of the particle.
      const float sx = float(rx - ps.x[i]), sy = float(ry - ps.y[i]), sz = float(rz - ps.z[i]);
      copy_candidates(cells.fx.data(), cells.fy.data(), cells.fz.data(), cells.order.data(),
                      std::size_t(begin), count, sx, sy, sz, cache.x.data() + at,
                      cache.y.data() + at, cache.z.data() + at, cache.j.data() + at);
      cache.n += count;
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
  std::uint64_t build_count_ = 0;      // builds so far (Candidates caches refer to one)
  SortedCells fluid_, wall_;
};

}  // namespace twinmix::sph
