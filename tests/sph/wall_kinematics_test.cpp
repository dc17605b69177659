// The walls' kinematics on demand (solver/sph/wall_kinematics.h): the acceleration and surface
// velocity of a wall particle, computed from the position and normal move_walls stored, are the
// rigid body's at the particle's unwrapped position, bit for bit, also where the periodic wrap
// moved it; and zero for walls held still.
#include "solver/sph/wall_kinematics.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "solver/sph/stages.h"

namespace twinmix::sph {
namespace {

struct Scene {
  Particles ps;
  Domain domain;
  std::vector<RigidMotion> bodies;
};

// Two wall particles of a body rotating about the z axis (spinning up), in a box periodic in z;
// the second's rest position lies beyond the box's end, so that move_walls wraps it.
Scene rotating_walls() {
  Scene s;
  s.domain.lo = {-0.05, -0.05, 0};
  s.domain.hi = {0.05, 0.05, 0.02};
  s.domain.periodic = {false, false, true};
  const double m = 1e-6, rho0 = 1000;
  s.ps.add_wall(0.021, 0.003, 0.005, 0.6, 0.8, 0, m, rho0, 0, 0.4e-3);
  s.ps.add_wall(-0.013, 0.017, 0.0213, 0, -1, 0, m, rho0, 0, 1.2e-3);
  s.ps.finalise();
  RigidMotion body;
  body.axis_point = Eigen::Vector3d(0.001, -0.002, 0);
  body.omega_rad_s = 6.3, body.spin_up_s = 0.5;
  s.bodies = {body};
  return s;
}

TEST(WallKinematics, GivesTheRigidBodysAccelerationAndSurfaceVelocityAtTheUnwrappedPosition) {
  Scene s = rotating_walls();
  const double t = 0.21;  // during the spin-up: an angular acceleration too
  const WallKinematics walls(s.bodies, t);
  move_walls(s.ps, walls, s.domain);
  EXPECT_LT(s.ps.z[1], 0.02);  // wrapped into the box
  const RigidMotion& body = s.bodies[0];
  const RigidMotion::State now = body.state(t);
  for (std::size_t w = 0; w < 2; ++w) {
    const WallKinematics::Placement p = walls.place(s.ps, w);  // unwrapped
    EXPECT_EQ(walls.acceleration(s.ps, w), body.acceleration(p.at, now)) << w;
    EXPECT_EQ(walls.surface_velocity(s.ps, w), body.velocity(p.at + s.ps.depth[w] * p.normal, now)) << w;
    EXPECT_GT(walls.acceleration(s.ps, w).norm(), 0) << w;
  }
  // The surface point is depth further out along the normal: its velocity differs from the
  // particle's own by omega x (depth n).
  const Eigen::Vector3d v0(s.ps.vx[0], s.ps.vy[0], s.ps.vz[0]);
  const Eigen::Vector3d n0(s.ps.nx[0], s.ps.ny[0], s.ps.nz[0]);
  const Eigen::Vector3d expected = v0 + now.omega_rad_s * body.axis.cross(s.ps.depth[0] * n0);
  EXPECT_NEAR((walls.surface_velocity(s.ps, 0) - expected).norm(), 0, 1e-15);
}

TEST(WallKinematics, WallsHeldStillHaveNoAccelerationAndASurfaceAtRest) {
  Scene s = rotating_walls();
  move_walls(s.ps, WallKinematics(s.bodies, 0.3), s.domain);
  hold_walls_still(s.ps);
  const WallKinematics still;
  EXPECT_TRUE(still.still());
  for (std::size_t w = 0; w < 2; ++w) {
    EXPECT_EQ(still.acceleration(s.ps, w), Eigen::Vector3d::Zero());
    EXPECT_EQ(still.surface_velocity(s.ps, w), Eigen::Vector3d::Zero());
    EXPECT_EQ(s.ps.vx[s.ps.n_fluid + w], 0);
  }
}

TEST(WallKinematics, RefusesABodyRotatingAboutAnAxisOtherThanThePeriodicOne) {
  Scene s = rotating_walls();
  EXPECT_NO_THROW(WallKinematics::check_bodies(s.bodies, s.domain));  // about z, periodic in z
  s.bodies[0].axis = Eigen::Vector3d(0, 0.6, 0.8);
  EXPECT_THROW(WallKinematics::check_bodies(s.bodies, s.domain), std::invalid_argument);
  s.bodies[0].omega_rad_s = 0;  // a body that does not rotate may have any axis
  EXPECT_NO_THROW(WallKinematics::check_bodies(s.bodies, s.domain));
  s.domain.periodic = {false, false, false};  // nothing wraps
  s.bodies[0].omega_rad_s = 1;
  EXPECT_NO_THROW(WallKinematics::check_bodies(s.bodies, s.domain));
}

}  // namespace
}  // namespace twinmix::sph
