#include "solver/sph/stages.h"

namespace twinmix::sph {

void extrapolate_walls_adami(Particles& ps, const NeighbourGrid& grid, const Constants& k) {
  const std::size_t nw = ps.n_wall();
  const Vec3 g = k.body_force_m_s2;
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < nw; ++w) {
    const std::size_t i = ps.n_fluid + w;
    double sum_w = 0, sum_pw = 0;
    Vec3 sum_rho_r_w = Vec3::Zero(), sum_v_w = Vec3::Zero();
    grid.for_each_neighbour(ps, i, [&](std::size_t f, double dx, double dy, double dz, double r2) {
      if (!ps.is_fluid(f)) return;
      const double W = k.kernel.value(std::sqrt(r2));
      sum_w += W;
      sum_pw += ps.p[f] * W;
      sum_rho_r_w += ps.rho[f] * W * Vec3(dx, dy, dz);  // r_wf = r_w - r_f
      sum_v_w += W * Vec3(ps.vx[f], ps.vy[f], ps.vz[f]);
    });
    if (sum_w <= 0) {  // no fluid near: a neutral wall particle
      ps.p[i] = 0;
      ps.rho[i] = k.rho0_kg_m3;
      ps.ux[w] = ps.vx[i], ps.uy[w] = ps.vy[i], ps.uz[w] = ps.vz[i];
      continue;
    }
    const Vec3 a_w(ps.wax[w], ps.way[w], ps.waz[w]);
    ps.p[i] = (sum_pw + (g - a_w).dot(sum_rho_r_w)) / sum_w;  // eq. (27)
    ps.rho[i] = k.eos.density(ps.p[i]);                       // eq. (28)
    const Vec3 u = sum_v_w / sum_w;                            // eq. (22)
    ps.ux[w] = u.x(), ps.uy[w] = u.y(), ps.uz[w] = u.z();
  }
}

}  // namespace twinmix::sph
