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
    grid.for_each_fluid_neighbour(ps, i, [&](std::size_t f, double dx, double dy, double dz, double r2) {
      const double W = k.kernel.value(std::sqrt(r2));
      sum_w += W;
      sum_pw += ps.p[f] * W;
      sum_rho_r_w += ps.rho[f] * W * Vec3(dx, dy, dz);  // r_wf = r_w - r_f
      sum_v_w += W * Vec3(ps.vx[f], ps.vy[f], ps.vz[f]);
    });
    if (sum_w <= 0) {  // no fluid near: a neutral wall particle
      ps.p[i] = 0;
      ps.rho[i] = k.rho0_kg_m3;
      ps.ux[w] = ps.svx[w], ps.uy[w] = ps.svy[w], ps.uz[w] = ps.svz[w];
      continue;
    }
    const Vec3 a_w(ps.wax[w], ps.way[w], ps.waz[w]);
    ps.p[i] = (sum_pw + (g - a_w).dot(sum_rho_r_w)) / sum_w;  // eq. (27)
    ps.rho[i] = k.eos.density(ps.p[i]);                       // eq. (28)
    // eq. (22)-(23): ghost velocity 2 v_surface - u_extrapolated, so that the velocity interpolated
    // across the surface is the surface's own.
    const Vec3 ghost = 2 * Vec3(ps.svx[w], ps.svy[w], ps.svz[w]) - sum_v_w / sum_w;
    ps.ux[w] = ghost.x(), ps.uy[w] = ghost.y(), ps.uz[w] = ghost.z();
  }
}

}  // namespace twinmix::sph
