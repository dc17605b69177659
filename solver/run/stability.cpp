#include "solver/run/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/analysis/error_indicators.h"

namespace twinmix::run {

nlohmann::json Instability::to_json() const {
  return {{"t_s", t_s}, {"step", step}, {"particle", particle},
          {"position_m", {x_m, y_m, z_m}}, {"what", what}};
}

std::optional<Instability> check_stability(const sph::Simulation& sim,
                                           const scene::StabilityParams& bounds,
                                           const ExactDepth& exact_depth) {
  const sph::Particles& ps = sim.particles();
  const double rho0 = sim.constants().rho0_kg_m3, c = sim.constants().c_m_s;
  const double dp = sim.constants().dp_m;
  const double max_depth = bounds.max_wall_penetration_dp * dp;
  const analysis::WallPenetration walls(ps, sim.grid(), dp);
  const auto speed = [&](std::size_t i) {
    return std::sqrt(ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i]);
  };
  const auto finite = [&](std::size_t i) {
    return std::isfinite(ps.x[i] + ps.y[i] + ps.z[i] + speed(i) + ps.rho[i]);
  };
  const auto deviation = [&](std::size_t i) { return std::abs(ps.rho[i] / rho0 - 1); };
  const auto depth = [&](std::size_t i) {
    const double screened = walls.depth_behind_surface_m(i);
    if (screened <= max_depth || !exact_depth) return screened;
    return exact_depth(Eigen::Vector3d(ps.x[i], ps.y[i], ps.z[i]), sim.time());
  };
  std::size_t first = std::numeric_limits<std::size_t>::max();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    // Cheap tests first; the wall test (a search of the walls within dp) only where they pass.
    if (!finite(i) || deviation(i) > bounds.max_density_deviation || speed(i) > c ||
        walls.escaped(i) || depth(i) > max_depth) {
      first = std::min(first, i);
    }
  }
  if (first == std::numeric_limits<std::size_t>::max()) return std::nullopt;
  const std::size_t i = first;
  std::ostringstream what;
  if (!finite(i)) {
    what << "non-finite state (position, velocity or density is NaN or Inf)";
  } else if (deviation(i) > bounds.max_density_deviation) {
    what << "density deviation " << deviation(i) << " exceeds " << bounds.max_density_deviation;
  } else if (speed(i) > c) {
    what << "speed " << speed(i) << " m/s exceeds the speed of sound " << c << " m/s";
  } else if (walls.escaped(i)) {
    what << "fluid particle escaped: more than dp outside the walls";
  } else {
    what << "fluid particle inside a solid: " << depth(i) / dp
         << " dp behind the wall surface exceeds " << bounds.max_wall_penetration_dp << " dp";
  }
  return Instability{sim.time(), sim.steps(), ps.id[i], ps.x[i], ps.y[i], ps.z[i], what.str()};
}

Instability spread_too_far(const sph::Simulation& sim, const std::string& why) {
  const sph::Particles& ps = sim.particles();
  double centre[3] = {0, 0, 0};
  const std::vector<double>* coord[3] = {&ps.x, &ps.y, &ps.z};
  for (int a = 0; a < 3; ++a) {
    const auto begin = (*coord[a]).begin() + ps.n_fluid, end = (*coord[a]).end();
    if (begin != end) centre[a] = 0.5 * (*std::min_element(begin, end) + *std::max_element(begin, end));
  }
  std::size_t worst = 0;
  double farthest = -1;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double dx = ps.x[i] - centre[0], dy = ps.y[i] - centre[1], dz = ps.z[i] - centre[2];
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (!std::isfinite(r2)) {
      worst = i;
      break;
    }
    if (r2 > farthest) farthest = r2, worst = i;
  }
  return Instability{sim.time(), sim.steps(), ps.id[worst], ps.x[worst], ps.y[worst], ps.z[worst],
                     "fluid particle escaped far from the walls: " + why};
}

Instability crowded(const sph::Simulation& sim, const sph::ParticlesCrowded& e) {
  const sph::Particles& ps = sim.particles();
  const std::size_t i = e.particle;
  return Instability{sim.time(), sim.steps(), ps.id[i], ps.x[i], ps.y[i], ps.z[i],
                     std::string("fluid particles crowded: ") + e.what()};
}

}  // namespace twinmix::run
