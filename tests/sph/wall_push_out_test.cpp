// The walls' push-out (wall.push_out, solver/sph/wall_push_out.cpp): fluid found more than a
// quarter spacing behind a wall surface is put back on it, without its velocity into the wall.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "solver/sph/stages.h"

using namespace twinmix;

namespace {

constexpr double kDp_m = 1e-3, kRho0 = 1000;

// Three Adami layers below the plane y = 0 (normal +y, depths dp/2, 3dp/2, 5dp/2), periodic in x
// and z, and the given fluid particles (x, y, z, vy) with vx = 0.1 and vz = 0.2 m/s.
constexpr int kCells = 8;  // the box's width in x and z, in spacings
constexpr double kMass = kRho0 * kDp_m * kDp_m * kDp_m;

// An empty box, periodic in x and z, +-10 dp in y.
sph::Setup periodic_box() {
  sph::Setup s;
  const double L = kCells * kDp_m;
  s.domain.lo = {0, -10 * kDp_m, 0};
  s.domain.hi = {L, 10 * kDp_m, L};
  s.domain.periodic = {true, false, true};
  return s;
}

sph::Setup wall_and(const std::vector<std::array<double, 4>>& fluid) {
  sph::Setup s = periodic_box();
  const int n = kCells;
  const double m = kMass;
  for (const auto& f : fluid) s.particles.add_fluid(f[0], f[1], f[2], m, kRho0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < n; ++i)
        s.particles.add_wall((i + 0.5) * kDp_m, -(j + 0.5) * kDp_m, (k + 0.5) * kDp_m, 0, 1, 0, m,
                             kRho0, 0, (j + 0.5) * kDp_m);
  s.particles.finalise();
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    s.particles.vx[i] = 0.1, s.particles.vy[i] = fluid[i][3], s.particles.vz[i] = 0.2;
  }
  return s;
}

// The walls at rest, or translating at surface_vy along y (their surface's velocity).
std::size_t push(sph::Setup& s, double surface_vy = 0) {
  sph::NeighbourGrid grid;
  grid.build(s.particles, s.domain, 3 * kDp_m);
  sph::NeighbourList list;
  list.build(s.particles, grid, false);
  sph::RigidMotion body;
  body.velocity_m_s = Eigen::Vector3d(0, surface_vy, 0);
  s.bodies = {body};
  return sph::push_fluid_out_of_walls(s.particles, list, sph::WallKinematics(s.bodies, 0), kDp_m);
}

}  // namespace

TEST(WallPushOut, PutsAParticleBehindTheSurfaceBackOnItWithoutItsVelocityIntoTheWall) {
  // 0.6 dp behind the surface, moving into the wall at 2 m/s.
  sph::Setup s = wall_and({{3.3e-3, -0.6e-3, 4.1e-3, -2.0}});
  EXPECT_EQ(push(s), 1u);
  const sph::Particles& ps = s.particles;
  EXPECT_NEAR(ps.y[0], 0, 1e-15);
  EXPECT_DOUBLE_EQ(ps.x[0], 3.3e-3);  // moved along the normal only
  EXPECT_DOUBLE_EQ(ps.z[0], 4.1e-3);
  EXPECT_NEAR(ps.vy[0], 0, 1e-15);     // the wall is at rest: no normal velocity left
  EXPECT_DOUBLE_EQ(ps.vx[0], 0.1);     // the tangential velocity is kept
  EXPECT_DOUBLE_EQ(ps.vz[0], 0.2);
}

TEST(WallPushOut, LeavesParticlesInFrontOfTheSurfaceOrWithinAQuarterSpacingBehindIt) {
  // 0.2 dp behind (inside the tolerance that clears the corners of the walls), on the surface,
  // and in front of it; each moving into the wall.
  sph::Setup s = wall_and({{1e-3, -0.2e-3, 1e-3, -1.0}, {4e-3, 0, 4e-3, -1.0},
                           {6e-3, 1.5e-3, 6e-3, -1.0}});
  const sph::Particles before = s.particles;
  EXPECT_EQ(push(s), 0u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s.particles.y[i], before.y[i]) << i;
    EXPECT_EQ(s.particles.vy[i], before.vy[i]) << i;
  }
}

TEST(WallPushOut, RemovesOnlyTheVelocityIntoTheWallRelativeToTheSurface) {
  // The surface moves at +1 m/s (into the fluid): a particle at -2 m/s leaves at +1 m/s, the
  // wall's; one at -0.5 m/s when the surface moves at -3 m/s (away) keeps its velocity.
  for (const auto& [surface_vy, vy, expected_vy] :
       {std::array<double, 3>{1.0, -2.0, 1.0}, std::array<double, 3>{-3.0, -0.5, -0.5}}) {
    sph::Setup s = wall_and({{2.2e-3, -1.1e-3, 5.3e-3, vy}});
    EXPECT_EQ(push(s, surface_vy), 1u);
    EXPECT_NEAR(s.particles.y[0], 0, 1e-15);
    EXPECT_NEAR(s.particles.vy[0], expected_vy, 1e-15) << "surface at " << surface_vy;
  }
}

// The nearest wall particle counts only within dp (as in analysis::WallPenetration): beside a
// convex edge a farther wall particle's tangent plane can put a particle of the free space behind
// it. Here a lone wall particle 1.19 dp away (within h = 1.5 dp) whose plane the fluid particle is
// 0.3 dp behind: it is left alone; moved within dp, it is put back.
TEST(WallPushOut, TrustsOnlyAWallParticleWithinOneSpacing) {
  for (const auto& [x_dp, expected_moved] :
       {std::pair<double, std::size_t>{1.15, 0}, std::pair<double, std::size_t>{0.9, 1}}) {
    sph::Setup s;
    const double m = kRho0 * kDp_m * kDp_m * kDp_m;
    s.particles.add_fluid(x_dp * kDp_m, -0.3 * kDp_m, 0, m, kRho0);
    s.particles.add_wall(0, 0, 0, 0, 1, 0, m, kRho0, 0, 0);
    s.particles.finalise();
    EXPECT_EQ(push(s), expected_moved) << "fluid particle at x = " << x_dp << " dp";
  }
}

// A plate one spacing thick (the tip of a flight at dp = 3 mm): the first layers of its two faces,
// half a spacing below each, lie together. A particle lying on the top face right above a
// bottom-face particle has that particle nearest, whose plane puts it a whole spacing "behind" the
// bottom face; the top face's opposed plane says it is on the surface, and it is left alone
// (sph::depth_behind_walls). A particle inside the plate, half a spacing from both faces, is
// still put back, onto the plane of the face it is found behind.
TEST(WallPushOut, LeavesAParticleOnEitherFaceOfAPlateThinnerThanTwoSpacings) {
  sph::Setup s = periodic_box();
  const int n = kCells;
  const double m = kMass;
  s.particles.add_fluid(4.0e-3, 0.0, 4.5e-3, m, kRho0);      // on the top face, above a bottom one
  s.particles.add_fluid(4.0e-3, -1.0e-3, 4.5e-3, m, kRho0);  // on the bottom face
  s.particles.add_fluid(4.3e-3, -0.5e-3, 6.5e-3, m, kRho0);  // inside, between the faces
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      s.particles.add_wall((i + 0.5) * kDp_m, -0.5 * kDp_m, (k + 0.5) * kDp_m, 0, 1, 0, m, kRho0, 0,
                           0.5 * kDp_m);  // top face y = 0, normal +y
      s.particles.add_wall(i * kDp_m, -0.5 * kDp_m, (k + 0.5) * kDp_m, 0, -1, 0, m, kRho0, 0,
                           0.5 * kDp_m);  // bottom face y = -dp, normal -y
    }
  s.particles.finalise();
  EXPECT_EQ(push(s), 1u);
  const sph::Particles& ps = s.particles;
  EXPECT_DOUBLE_EQ(ps.y[0], 0.0);
  EXPECT_DOUBLE_EQ(ps.y[1], -1.0e-3);
  EXPECT_TRUE(std::abs(ps.y[2]) < 1e-12 || std::abs(ps.y[2] + 1.0e-3) < 1e-12) << ps.y[2];
}
