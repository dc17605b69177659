#include "solver/analysis/error_indicators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/sph/wall_depth.h"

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

WallPenetration::WallPenetration(const sph::Particles& ps, const sph::Domain& domain, double dp_m)
    : ps_(ps), dp_m_(dp_m), grid_(nullptr), domain_(domain) {
  if (ps.n_wall() == 0) return;
  own_grid_ = std::make_unique<sph::NeighbourGrid>();
  own_grid_->build(ps, domain, kOwnGridRadiusDp * dp_m);
  grid_ = own_grid_.get();
  find_wall_box();
}

WallPenetration::WallPenetration(const sph::Particles& ps, const sph::NeighbourGrid& grid, double dp_m)
    : ps_(ps), dp_m_(dp_m), grid_(&grid), domain_(grid.domain()) {
  if (!(grid.radius() >= dp_m)) {
    throw std::invalid_argument("WallPenetration: the grid's radius " + std::to_string(grid.radius()) +
                                " m is below dp " + std::to_string(dp_m) + " m");
  }
  if (ps.n_wall() > 0) find_wall_box();
}

void WallPenetration::find_wall_box() {
  const std::vector<double>* coord[3] = {&ps_.x, &ps_.y, &ps_.z};
  for (int a = 0; a < 3; ++a) {
    const auto [mn, mx] = std::minmax_element((*coord[a]).begin() + ps_.n_fluid, (*coord[a]).end());
    lo_[a] = *mn, hi_[a] = *mx;
  }
  shallowest_layer_m_ = *std::min_element(ps_.depth.begin(), ps_.depth.end());
}

double WallPenetration::depth_behind_surface_m(std::size_t i) const {
  if (ps_.n_wall() == 0) return -std::numeric_limits<double>::infinity();
  return sph::depth_behind_walls(ps_, dp_m_, [&](auto&& f) {
           grid_->for_each_wall_neighbour(ps_, i, f);
         }).depth_m;
}

bool WallPenetration::escaped(std::size_t i) const {
  if (ps_.n_wall() == 0) return false;
  const double v[3] = {ps_.x[i], ps_.y[i], ps_.z[i]};
  for (int a = 0; a < 3; ++a) {
    if (!domain_.periodic[a] && (v[a] < lo_[a] - dp_m_ || v[a] > hi_[a] + dp_m_)) return true;
  }
  return false;
}

SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const sph::Domain& domain,
                                       double dp_m, const ExactDepth& exact_depth, double t_s) {
  if (ps.n_wall() == 0) return {};
  return count_fluid_in_solids(ps, WallPenetration(ps, domain, dp_m), exact_depth, t_s);
}

SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const WallPenetration& test,
                                       const ExactDepth& exact_depth, double t_s) {
  SolidPenetration out;
  if (ps.n_wall() == 0) return out;
  std::vector<std::uint8_t> inside(ps.n_fluid, 0), escaped(ps.n_fluid, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    escaped[i] = test.escaped(i);
    inside[i] = test.inside(test.depth_behind_surface_m(i)) &&
                (!exact_depth || test.inside(exact_depth({ps.x[i], ps.y[i], ps.z[i]}, t_s)));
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
