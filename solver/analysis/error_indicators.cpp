#include "solver/analysis/error_indicators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "solver/sph/neighbour_grid.h"

namespace twinmix::analysis {

double max_density_deviation(const sph::Particles& ps, double rho0_kg_m3) {
  double worst = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double d = std::abs(ps.rho[i] / rho0_kg_m3 - 1);
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  return worst;
}

double fluid_mass(const sph::Particles& ps) {
  double m = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) m += ps.mass[i];
  return m;
}

SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const sph::Domain& domain,
                                       double dp_m) {
  SolidPenetration out;
  if (ps.n_wall() == 0) return out;
  std::array<double, 3> lo, hi;
  const std::vector<double>* coord[3] = {&ps.x, &ps.y, &ps.z};
  for (int a = 0; a < 3; ++a) {
    const auto [mn, mx] = std::minmax_element((*coord[a]).begin() + ps.n_fluid, (*coord[a]).end());
    lo[a] = *mn, hi[a] = *mx;
  }
  sph::NeighbourGrid grid;
  grid.build(ps, domain, dp_m);
  std::vector<std::uint8_t> inside(ps.n_fluid, 0), escaped(ps.n_fluid, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double v = (*coord[a])[i];
      if (!domain.periodic[a] && (v < lo[a] - dp_m || v > hi[a] + dp_m)) escaped[i] = 1;
    }
    double nearest2 = std::numeric_limits<double>::max();
    double depth = 0;  // (x_f - x_w) . n_w of the nearest wall particle
    grid.for_each_neighbour(ps, i, [&](std::size_t j, double dx, double dy, double dz, double r2) {
      if (ps.is_fluid(j) || r2 >= nearest2) return;
      const std::size_t w = j - ps.n_fluid;
      nearest2 = r2;
      depth = dx * ps.nx[w] + dy * ps.ny[w] + dz * ps.nz[w];
    });
    inside[i] = depth < -kInsideToleranceDp * dp_m;
  }
  for (std::size_t i = 0; i < ps.n_fluid; ++i) out.inside += inside[i], out.escaped += escaped[i];
  return out;
}

std::size_t count_non_finite(const sph::Particles& ps) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    n += !(std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(ps.z[i]) &&
           std::isfinite(ps.vx[i]) && std::isfinite(ps.vy[i]) && std::isfinite(ps.vz[i]) &&
           std::isfinite(ps.rho[i]));
  }
  return n;
}

}  // namespace twinmix::analysis
