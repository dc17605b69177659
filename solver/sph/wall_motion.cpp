#include "solver/sph/stages.h"

namespace twinmix::sph {

void move_walls(Particles& ps, const WallKinematics& walls, const Domain& domain) {
  const std::size_t nw = ps.n_wall();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < nw; ++w) {
    const WallKinematics::Placement p = walls.place(ps, w);
    const Eigen::Vector3d v = walls.velocity(ps, w, p);
    const std::size_t i = ps.n_fluid + w;
    ps.x[i] = domain.wrap_position(0, p.at.x());
    ps.y[i] = domain.wrap_position(1, p.at.y());
    ps.z[i] = domain.wrap_position(2, p.at.z());
    ps.vx[i] = v.x(), ps.vy[i] = v.y(), ps.vz[i] = v.z();
    ps.nx[w] = p.normal.x(), ps.ny[w] = p.normal.y(), ps.nz[w] = p.normal.z();
  }
}

void hold_walls_still(Particles& ps) {
  const std::size_t nw = ps.n_wall();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < nw; ++w) {
    const std::size_t i = ps.n_fluid + w;
    ps.vx[i] = ps.vy[i] = ps.vz[i] = 0;
  }
}

void update_pressure(Particles& ps, const Constants& k) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) ps.p[i] = k.eos.pressure(ps.rho[i]);
}

}  // namespace twinmix::sph
