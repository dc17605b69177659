#include "solver/sph/neighbour_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace twinmix::sph {

void NeighbourGrid::build(const Particles& ps, const Domain& domain, double radius,
                         std::size_t max_fluid_per_cell) {
  domain_ = domain;
  radius2_ = radius * radius;
  const std::size_t n = ps.size();
  const std::vector<double>* coord[3] = {&ps.x, &ps.y, &ps.z};
  constexpr char kAxis[3] = {'x', 'y', 'z'};
  for (int a = 0; a < 3; ++a) {
    if (domain.periodic[a]) {
      lo_[a] = domain.lo[a];
      // Beyond twice the radius (and the float scan's margin), one image of a particle at most
      // lies within the radius of another, so a stencil that sees a cell through two images
      // (fewer than 2 kReach + 1 cells along the axis) still finds each pair once.
      if (!(domain.length(a) > 2 * radius * (1 + kFloatScanMargin))) {
        throw std::invalid_argument(std::string("periodic length along ") + kAxis[a] +
                                    " must be more than twice the interaction radius 2h");
      }
      n_[a] = static_cast<std::int32_t>(std::floor(domain.length(a) * kReach / radius));
      cell_size_[a] = domain.length(a) / n_[a];
      continue;
    }
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (double v : *coord[a]) lo = std::min(lo, v), hi = std::max(hi, v);
    if (n == 0) lo = hi = 0;
    lo_[a] = lo;
    cell_size_[a] = radius / kReach;
    const double cells = std::floor((hi - lo) / cell_size_[a]) + 1;
    constexpr double kMaxCellsPerAxis = 1 << 20;
    if (!(cells <= kMaxCellsPerAxis)) {
      throw ParticlesSpreadTooFar(std::string("particles spread too far along ") + kAxis[a] +
                                  " for the neighbour grid (non-finite or escaped positions)");
    }
    n_[a] = static_cast<std::int32_t>(cells);
  }
  const std::int64_t ncell = std::int64_t(n_[0]) * n_[1] * n_[2];
  const std::int64_t cap = std::max(kMinCellCap, kMaxCellsPerParticle * std::int64_t(n));
  if (ncell > cap) {
    throw ParticlesSpreadTooFar("particles spread too far for the neighbour grid: " +
                                std::to_string(ncell) + " cells for " + std::to_string(n) +
                                " particles (escaped positions)");
  }

  n_cells_ = ncell;
  ++build_count_;
  cell_of_.resize(n);
  // A non-finite coordinate has no cell (the bounds above pass over it, and its cast is
  // undefined): it would land in cell 0 with every other such particle, whose lists then grow as
  // their count squared until the memory runs out.
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(&& : finite)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t k[3];
    for (int a = 0; a < 3; ++a) {
      const double v = (*coord[a])[i];
      const double c = std::floor((v - lo_[a]) / cell_size_[a]);
      finite = finite && std::isfinite(c);
      k[a] = std::isfinite(c) ? static_cast<std::int32_t>(std::clamp(c, 0.0, double(n_[a] - 1))) : 0;
    }
    cell_of_[i] = k[0] + n_[0] * (k[1] + n_[1] * k[2]);
  }
  if (!finite) throw ParticlesSpreadTooFar("a particle's position is not finite (NaN or Inf)");
  sort_into(fluid_, 0, ps.n_fluid, ps);
  if (max_fluid_per_cell > 0) {
    std::int64_t most = 0, crowded = 0;
    for (std::int64_t c = 0; c < n_cells_; ++c) {
      const std::int64_t count = fluid_.start[c + 1] - fluid_.start[c];
      if (count > most) most = count, crowded = c;
    }
    if (most > std::int64_t(max_fluid_per_cell)) {
      throw ParticlesCrowded(std::to_string(most) + " fluid particles in one cell of the neighbour grid, more than " +
                                 std::to_string(max_fluid_per_cell) + " (a collapse)",
                             fluid_.order[fluid_.start[crowded]]);
    }
  }
  sort_into(wall_, ps.n_fluid, n, ps);
}

// Counting sort of particles first..last-1 by cell, stable.
void NeighbourGrid::sort_into(SortedCells& cells, std::size_t first, std::size_t last,
                              const Particles& ps) {
  cells.start.assign(static_cast<std::size_t>(n_cells_) + 1, 0);
  for (std::size_t i = first; i < last; ++i) ++cells.start[cell_of_[i] + 1];
  for (std::int64_t c = 0; c < n_cells_; ++c) cells.start[c + 1] += cells.start[c];
  const std::size_t n = last - first;
  cells.order.resize(n);
  std::vector<std::int32_t> fill(cells.start.begin(), cells.start.end() - 1);
  for (std::size_t i = first; i < last; ++i) {
    cells.order[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }
  cells.fx.resize(n), cells.fy.resize(n), cells.fz.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = cells.order[k];
    cells.fx[k] = float(ps.x[i] - lo_[0]), cells.fy[k] = float(ps.y[i] - lo_[1]);
    cells.fz[k] = float(ps.z[i] - lo_[2]);
  }
}

}  // namespace twinmix::sph
