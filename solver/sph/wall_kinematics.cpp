#include "solver/sph/wall_kinematics.h"

#include <stdexcept>
#include <string>

namespace twinmix::sph {

WallKinematics::WallKinematics(const std::vector<RigidMotion>& bodies, double t_s)
    : bodies_(bodies), state_(bodies.size()), t_s_(t_s) {
  for (std::size_t b = 0; b < bodies.size(); ++b) state_[b] = bodies[b].state(t_s);
}

void WallKinematics::check_bodies(const std::vector<RigidMotion>& bodies, const Domain& domain) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].omega_rad_s == 0) continue;
    for (int a = 0; a < 3; ++a) {
      if (!domain.periodic[a]) continue;
      for (int other = 0; other < 3; ++other) {
        if (other != a && bodies[b].axis[other] != 0) {
          throw std::invalid_argument("wall body " + std::to_string(b) +
                                      " rotates about an axis that is not the domain's periodic axis " +
                                      std::string(1, char('x' + a)));
        }
      }
    }
  }
}

WallKinematics::Placement WallKinematics::place(const Particles& ps, std::size_t w) const {
  const RigidMotion& b = body(ps, w);
  const RigidMotion::State& now = state(ps, w);
  const Eigen::Vector3d rest(ps.x0[w], ps.y0[w], ps.z0[w]);
  return {b.axis_point + now.rotation * (rest - b.axis_point) + b.velocity_m_s * t_s_,
          now.rotation * Eigen::Vector3d(ps.nx0[w], ps.ny0[w], ps.nz0[w])};
}

Eigen::Vector3d WallKinematics::velocity(const Particles& ps, std::size_t w, const Placement& p) const {
  return body(ps, w).velocity(p.at, state(ps, w));
}

Eigen::Vector3d WallKinematics::acceleration(const Particles& ps, std::size_t w) const {
  if (still()) return Eigen::Vector3d::Zero();
  const std::size_t i = ps.n_fluid + w;
  return body(ps, w).acceleration(Eigen::Vector3d(ps.x[i], ps.y[i], ps.z[i]), state(ps, w));
}

Eigen::Vector3d WallKinematics::surface_velocity(const Particles& ps, std::size_t w) const {
  if (still()) return Eigen::Vector3d::Zero();
  const std::size_t i = ps.n_fluid + w;
  const Eigen::Vector3d at(ps.x[i], ps.y[i], ps.z[i]), n(ps.nx[w], ps.ny[w], ps.nz[w]);
  return body(ps, w).velocity(at + ps.depth[w] * n, state(ps, w));
}

}  // namespace twinmix::sph
