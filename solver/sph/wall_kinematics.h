// The rigid kinematics of the wall particles at the time their bodies were last placed. A wall
// particle stores its position, velocity and normal (every pass reads them); what only a wall
// model asks of it (its acceleration, for the Adami pressure extrapolation, eq. 27, and the
// velocity of the surface point above it, for the no-slip ghost velocity, eqs. 22-23, and the
// push-out) is computed here when asked, from its rest position and its body's state, instead of
// being stored: 6 doubles a wall particle less (docs/performance.md, "The walls' kinematics on
// demand"). The values are those move_walls computed and stored before, bit for bit.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"
#include "solver/sph/rigid_motion.h"

namespace twinmix::sph {

class WallKinematics {
 public:
  // Walls held still (the settled start): no acceleration, every surface at rest.
  WallKinematics() = default;
  // Every body's motion at time t_s (a copy of the bodies: a few numbers each).
  WallKinematics(const std::vector<RigidMotion>& bodies, double t_s);

  // Throws std::invalid_argument unless every rotating body turns about the domain's periodic
  // axis, where it has one (no rotating body with two): what lets acceleration() and
  // surface_velocity() use the wrapped positions.
  static void check_bodies(const std::vector<RigidMotion>& bodies, const Domain& domain);

  bool still() const { return bodies_.empty(); }
  double time_s() const { return t_s_; }

  // Wall particle w (index among the walls) where its body puts it at the time: unwrapped
  // position and unit normal. Moving walls only.
  struct Placement {
    Eigen::Vector3d at, normal;
  };
  Placement place(const Particles& ps, std::size_t w) const;
  // Its rigid-body velocity at the time. Moving walls only.
  Eigen::Vector3d velocity(const Particles& ps, std::size_t w, const Placement& p) const;
  // Its acceleration, m/s^2, and the velocity of the surface point above it, depth w along its
  // normal, m/s (for a rotating body it differs from the particle's own rigid velocity by
  // omega x (depth n)); zero for walls held still. Both from the position and normal that
  // move_walls stored at the same time: the position is wrapped into the periodic box, which
  // moves it along the periodic axis only, and a body's rotation axis is that axis (or it does
  // not rotate), so the velocity and acceleration do not depend on the wrap, bit for bit (the
  // axis' other components are exact zeros).
  Eigen::Vector3d acceleration(const Particles& ps, std::size_t w) const;
  Eigen::Vector3d surface_velocity(const Particles& ps, std::size_t w) const;

 private:
  const RigidMotion& body(const Particles& ps, std::size_t w) const { return bodies_[ps.body[w]]; }
  const RigidMotion::State& state(const Particles& ps, std::size_t w) const { return state_[ps.body[w]]; }

  std::vector<RigidMotion> bodies_;  // none: held still
  std::vector<RigidMotion::State> state_;
  double t_s_ = 0;
};

}  // namespace twinmix::sph
