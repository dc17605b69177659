#include "solver/sph/stages.h"

namespace twinmix::sph {
namespace {

Vec3 velocity(const Particles& ps, std::size_t i) { return {ps.vx[i], ps.vy[i], ps.vz[i]}; }

}  // namespace

void compute_fluid_rates(const Particles& ps, const NeighbourGrid& grid, const Constants& k,
                         Rates& out) {
  const bool adami = k.wall_model == WallModel::Adami2012;
  const double mu = k.mu_pa_s;
  out.resize(ps.n_fluid);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    const Vec3 v_a = velocity(ps, a);
    const double rho_a = ps.rho[a], p_a = ps.p[a], m_a = ps.mass[a];
    double drho = 0;
    Vec3 acc = k.body_force_m_s2;
    grid.for_each_neighbour(ps, a, [&](std::size_t b, double dx, double dy, double dz, double r2) {
      const Vec3 r_ab(dx, dy, dz);
      const double F = k.kernel.gradient_factor(std::sqrt(r2));
      if (ps.is_fluid(b)) {
        const Vec3 v_ab = v_a - velocity(ps, b);
        drho += continuity(ps.mass[b], v_ab, r_ab, F);
        acc += pressure_acceleration(ps.mass[b], p_a, rho_a, ps.p[b], ps.rho[b], r_ab, F);
        acc += k.viscosity.acceleration(ps.mass[b], mu, rho_a, mu, ps.rho[b], v_ab, r_ab, r2, F);
        return;
      }
      const std::size_t w = b - ps.n_fluid;
      const Vec3 v_wall = velocity(ps, b);
      if (adami) {
        // Dummy particle: mass from its rest volume and extrapolated density; no-slip through the
        // mirrored velocity 2 v_wall - u_extrapolated (Adami et al. 2012, eq. 23).
        const double m_b = ps.mass[b] * ps.rho[b] / k.rho0_kg_m3;
        const Vec3 v_noslip = 2 * v_wall - Vec3(ps.ux[w], ps.uy[w], ps.uz[w]);
        drho += continuity(m_b, v_a - v_wall, r_ab, F);
        acc += pressure_acceleration(m_b, p_a, rho_a, ps.p[b], ps.rho[b], r_ab, F);
        acc += k.viscosity.acceleration(m_b, mu, rho_a, mu, ps.rho[b], v_a - v_noslip, r_ab, r2, F);
        return;
      }
      // The paper's single layer: repulsion along the wall normal, no-slip through the viscous term.
      acc += k.viscosity.acceleration(ps.mass[b], mu, rho_a, mu, k.rho0_kg_m3, v_a - v_wall, r_ab,
                                      r2, F);
      acc += k.boundary_force.acceleration(m_a, ps.mass[b], r_ab, Vec3(ps.nx[w], ps.ny[w], ps.nz[w]));
    });
    out.ax[a] = acc.x(), out.ay[a] = acc.y(), out.az[a] = acc.z(), out.drho[a] = drho;
  }
}

double stable_time_step(const Particles& ps, const Constants& k) {
  double rho_min = k.rho0_kg_m3, a2_max = 0;
#pragma omp parallel for schedule(static) reduction(min : rho_min) reduction(max : a2_max)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    rho_min = std::min(rho_min, ps.rho[i]);
    a2_max = std::max(a2_max, ps.ax[i] * ps.ax[i] + ps.ay[i] * ps.ay[i] + ps.az[i] * ps.az[i]);
  }
  const double h = k.h_m;
  // eq. (7): dt = 0.5 h / (c + 2 xi mu / (h rho)); the factor 0.5 is time.cfl.
  const double dt_courant = k.cfl * h / (k.c_m_s + 2 * k.viscosity.xi * k.mu_pa_s / (h * rho_min));
  const double a_max = std::sqrt(a2_max);
  const double dt_force = a_max > 0 ? k.force_cfl * std::sqrt(h / a_max) : dt_courant;
  return std::min(dt_courant, dt_force);
}

}  // namespace twinmix::sph
