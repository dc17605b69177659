#include "solver/sph/stages.h"

namespace twinmix::sph {
namespace {

Vec3 velocity(const Particles& ps, std::size_t i) { return {ps.vx[i], ps.vy[i], ps.vz[i]}; }

// Pressure gradient and Cleary viscosity (6) over the fluid neighbours of a, as one loop over the
// neighbour arrays: the same terms as terms.h, with the per-particle factors P/rho^2 and 1/rho
// taken from arrays prepared once per step.
Vec3 fluid_fluid(const Particles& ps, std::size_t a, const NeighbourList::Part& nb,
                      const Constants& k, const std::vector<double>& p_over_rho2,
                      const std::vector<double>& inv_rho) {
  const double vxa = ps.vx[a], vya = ps.vy[a], vza = ps.vz[a];
  const double pa = p_over_rho2[a], inv_rho_a = inv_rho[a];
  // 4 mu mu / (mu + mu) = 2 mu for a single fluid.
  const double visc = k.viscosity.xi * 2 * k.mu_pa_s * inv_rho_a, eta2 = k.viscosity.eta2_m2;
  double ax = 0, ay = 0, az = 0;
  const std::size_t n = nb.size();
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t b = nb.j[s];
    const double dx = nb.dx[s], dy = nb.dy[s], dz = nb.dz[s], r2 = nb.r2[s];
    const double F = k.kernel.gradient_factor(std::sqrt(r2));
    const double v_dot_r = (vxa - ps.vx[b]) * dx + (vya - ps.vy[b]) * dy + (vza - ps.vz[b]) * dz;
    const double m_b = ps.mass[b];
    const double coef = m_b * F * (visc * inv_rho[b] * v_dot_r / (r2 + eta2) - (pa + p_over_rho2[b]));
    ax += coef * dx, ay += coef * dy, az += coef * dz;
  }
  return {ax, ay, az};
}

// Momentum from the wall neighbours of a, with the model the scene chose.
Vec3 fluid_wall(const Particles& ps, std::size_t a, const NeighbourList::Part& nb,
                     const Constants& k) {
  const bool adami = k.wall_model == WallModel::Adami2012;
  const double mu = k.mu_pa_s, rho_a = ps.rho[a], p_a = ps.p[a], m_a = ps.mass[a];
  const Vec3 v_a = velocity(ps, a);
  Vec3 acc = Vec3::Zero();
  for (std::size_t s = 0; s < nb.size(); ++s) {
    const std::size_t b = nb.j[s], w = b - ps.n_fluid;
    const Vec3 r_ab(nb.dx[s], nb.dy[s], nb.dz[s]);
    const double r2 = nb.r2[s], F = k.kernel.gradient_factor(std::sqrt(r2));
    const Vec3 v_wall = velocity(ps, b);
    if (adami) {
      // Dummy particle: mass from its rest volume and extrapolated density; no-slip through the
      // ghost velocity 2 v_surface - u_extrapolated (Adami et al. 2012, eq. 23).
      const double m_b = ps.mass[b] * ps.rho[b] / k.rho0_kg_m3;
      const Vec3 v_noslip(ps.ux[w], ps.uy[w], ps.uz[w]);
      acc += pressure_acceleration(m_b, p_a, rho_a, ps.p[b], ps.rho[b], r_ab, F);
      acc += k.viscosity.acceleration(m_b, mu, rho_a, mu, ps.rho[b], v_a - v_noslip, r_ab, r2, F);
      continue;
    }
    // The paper's single layer: repulsion along the wall normal, no-slip through the viscous term.
    acc += k.viscosity.acceleration(ps.mass[b], mu, rho_a, mu, k.rho0_kg_m3, v_a - v_wall, r_ab, r2, F);
    acc += k.boundary_force.acceleration(m_a, ps.mass[b], r_ab, Vec3(ps.nx[w], ps.ny[w], ps.nz[w]));
  }
  return acc;
}

// Continuity (3) for particle a with every pair taken at its mid-step separation
// r_ab - dt/2 v_ab (the velocities are the half-step ones), so that the density update is the
// midpoint rule. Dummy wall particles count with their extrapolated density (adami); the paper's
// single wall layer takes no part in the density.
double continuity_sum(const Particles& ps, std::size_t a, const NeighbourList& nb,
                      const Constants& k, double half_dt) {
  const Vec3 v_a = velocity(ps, a);
  double drho = 0;
  auto pair = [&](double m_b, std::size_t b, std::size_t s, const NeighbourList::Part& part) {
    const Vec3 v_ab = v_a - velocity(ps, b);
    const Vec3 r_mid = Vec3(part.dx[s], part.dy[s], part.dz[s]) - half_dt * v_ab;
    return continuity(m_b, v_ab, r_mid, k.kernel.gradient_factor(r_mid.norm()));
  };
  for (std::size_t s = 0; s < nb.fluid.size(); ++s) {
    const std::size_t b = nb.fluid.j[s];
    drho += pair(ps.mass[b], b, s, nb.fluid);
  }
  if (k.wall_model != WallModel::Adami2012) return drho;
  for (std::size_t s = 0; s < nb.wall.size(); ++s) {
    const std::size_t b = nb.wall.j[s];
    drho += pair(ps.mass[b] * ps.rho[b] / k.rho0_kg_m3, b, s, nb.wall);
  }
  return drho;
}

}  // namespace

void compute_fluid_rates(const Particles& ps, const NeighbourGrid& grid, const Constants& k,
                         Rates& out) {
  out.resize(ps.n_fluid);
  // P / rho^2 and 1 / rho of the fluid, once per step instead of once per pair.
  std::vector<double> p_over_rho2(ps.n_fluid), inv_rho(ps.n_fluid);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      inv_rho[i] = 1 / ps.rho[i];
      p_over_rho2[i] = ps.p[i] * inv_rho[i] * inv_rho[i];
    }
    NeighbourList nb;
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      grid.gather(ps, a, nb);
      const Vec3 acc = k.body_force_m_s2 + fluid_fluid(ps, a, nb.fluid, k, p_over_rho2, inv_rho) +
                       fluid_wall(ps, a, nb.wall, k);
      out.ax[a] = acc.x(), out.ay[a] = acc.y(), out.az[a] = acc.z();
    }
  }
}

void compute_density_rate(const Particles& ps, const NeighbourGrid& grid, const Constants& k,
                          double dt, std::vector<double>& drho) {
  drho.resize(ps.n_fluid);
#pragma omp parallel
  {
    NeighbourList nb;
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      grid.gather(ps, a, nb);
      drho[a] = continuity_sum(ps, a, nb, k, dt / 2);
    }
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
