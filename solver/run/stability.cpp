#include "solver/run/stability.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace twinmix::run {

nlohmann::json Instability::to_json() const {
  return {{"t_s", t_s}, {"step", step}, {"particle", particle},
          {"position_m", {x_m, y_m, z_m}}, {"what", what}};
}

std::optional<Instability> check_stability(const sph::Simulation& sim, double max_density_deviation) {
  const sph::Particles& ps = sim.particles();
  const double rho0 = sim.constants().rho0_kg_m3, c = sim.constants().c_m_s;
  std::size_t first = std::numeric_limits<std::size_t>::max();
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double v2 = ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i];
    const bool finite = std::isfinite(ps.x[i] + ps.y[i] + ps.z[i] + v2 + ps.rho[i]);
    if (!finite || std::abs(ps.rho[i] / rho0 - 1) > max_density_deviation || v2 > c * c) {
      first = std::min(first, i);
    }
  }
  if (first == std::numeric_limits<std::size_t>::max()) return std::nullopt;
  const std::size_t i = first;
  std::ostringstream what;
  const double v = std::sqrt(ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i]);
  if (!std::isfinite(ps.x[i] + ps.y[i] + ps.z[i] + v + ps.rho[i])) {
    what << "non-finite state (position, velocity or density is NaN or Inf)";
  } else if (std::abs(ps.rho[i] / rho0 - 1) > max_density_deviation) {
    what << "density deviation " << std::abs(ps.rho[i] / rho0 - 1) << " exceeds "
         << max_density_deviation;
  } else {
    what << "speed " << v << " m/s exceeds the speed of sound " << c << " m/s";
  }
  return Instability{sim.time(), sim.steps(), ps.id[i], ps.x[i], ps.y[i], ps.z[i], what.str()};
}

}  // namespace twinmix::run
