#include <Eigen/Dense>

#include "solver/sph/stages.h"

namespace twinmix::sph {

void move_walls(Particles& ps, const std::vector<RigidMotion>& bodies, const Domain& domain,
                double t) {
  const std::size_t nw = ps.n_wall();
  std::vector<RigidMotion::State> state(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) state[b] = bodies[b].state(t);
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < nw; ++w) {
    const RigidMotion& body = bodies[ps.body[w]];
    const RigidMotion::State& now = state[ps.body[w]];
    const Eigen::Vector3d rest(ps.x0[w], ps.y0[w], ps.z0[w]);
    const Eigen::Vector3d at = body.axis_point + now.rotation * (rest - body.axis_point) +
                               body.velocity_m_s * t;
    const Eigen::Vector3d v = body.velocity(at, now);
    const Eigen::Vector3d a = body.acceleration(at, now);
    const Eigen::Vector3d n = now.rotation * Eigen::Vector3d(ps.nx0[w], ps.ny0[w], ps.nz0[w]);
    const std::size_t i = ps.n_fluid + w;
    ps.x[i] = domain.wrap_position(0, at.x());
    ps.y[i] = domain.wrap_position(1, at.y());
    ps.z[i] = domain.wrap_position(2, at.z());
    ps.vx[i] = v.x(), ps.vy[i] = v.y(), ps.vz[i] = v.z();
    ps.wax[w] = a.x(), ps.way[w] = a.y(), ps.waz[w] = a.z();
    ps.nx[w] = n.x(), ps.ny[w] = n.y(), ps.nz[w] = n.z();
    // The no-slip ghost velocity mirrors about the velocity of the surface, which for a rotating
    // body differs from the particle's own rigid velocity by omega x (depth n).
    const Eigen::Vector3d vs = body.velocity(at + ps.depth[w] * n, now);
    ps.svx[w] = vs.x(), ps.svy[w] = vs.y(), ps.svz[w] = vs.z();
  }
}

void hold_walls_still(Particles& ps) {
  const std::size_t nw = ps.n_wall();
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < nw; ++w) {
    const std::size_t i = ps.n_fluid + w;
    ps.vx[i] = ps.vy[i] = ps.vz[i] = 0;
    ps.wax[w] = ps.way[w] = ps.waz[w] = 0;
    ps.svx[w] = ps.svy[w] = ps.svz[w] = 0;
  }
}

void update_pressure(Particles& ps, const Constants& k) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) ps.p[i] = k.eos.pressure(ps.rho[i]);
}

}  // namespace twinmix::sph
