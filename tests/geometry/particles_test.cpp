// Particles of the extruder: fluid clear of every wall, wall particles at spacing dp covering the
// surfaces, partial fills, and the motion of the bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "solver/geometry/extruder.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/geometry/fill_level.h"
#include "solver/geometry/point_hash.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

using testing::paper;
using testing::on_lattice;
constexpr double kMm = 1e-3;

Eigen::Vector3d rest_position(const sph::Particles& ps, std::size_t w) {
  return {ps.x0[w], ps.y0[w], ps.z0[w]};
}

// Every fluid particle lies in the free space at least dp/2 from every wall (exact distance).
void expect_fluid_clear(const scene::Scene& s, const ExtruderParticles& ep) {
  const ExtruderGeometry g(s);
  const double dp = s.resolution.dp_mm * kMm;
  const sph::Particles& ps = ep.setup.particles;
  ASSERT_GT(ps.n_fluid, 0u);
  double closest = 1e300;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    closest = std::min(closest, g.signed_distance({ps.x[i], ps.y[i], ps.z[i]}, 0));
  }
  EXPECT_GE(closest, dp / 2 - 1e-12);
}

// Independent of the distance function: no fluid particle is nearer to a wall particle of the
// first layer than that layer's depth plus dp/2.
void expect_fluid_clear_of_wall_particles(const scene::Scene& s, const ExtruderParticles& ep) {
  const double dp = s.resolution.dp_mm * kMm;
  const sph::Particles& ps = ep.setup.particles;
  PointHash walls(dp, ep.setup.domain.hi[2]);
  for (std::size_t w = 0; w < ps.n_wall(); ++w) {
    if (ep.wall_layer[w] == 0) walls.insert(rest_position(ps, w));
  }
  const double expected = ep.wall_layer_depth_m[0] + dp / 2;
  double closest = 1e300;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    closest = std::min(closest, walls.distance_to_nearest({ps.x[i], ps.y[i], ps.z[i]}, 2 * dp));
  }
  EXPECT_GE(closest, expected - 1e-6 * dp);
}

// Nearest-neighbour spacing of the wall particles of each body and layer: within 10 % of dp.
void expect_wall_spacing(const scene::Scene& s, const ExtruderParticles& ep) {
  const double dp = s.resolution.dp_mm * kMm;
  const sph::Particles& ps = ep.setup.particles;
  for (int body = 0; body < kBodyCount; ++body) {
    for (std::size_t layer = 0; layer < ep.wall_layer_depth_m.size(); ++layer) {
      PointHash h(dp, ep.setup.domain.hi[2]);
      for (std::size_t w = 0; w < ps.n_wall(); ++w) {
        if (ps.body[w] == body && ep.wall_layer[w] == int(layer)) h.insert(rest_position(ps, w));
      }
      ASSERT_GT(h.points().size(), 0u);
      double lo = 1e300, sum = 0;
      for (std::size_t i = 0; i < h.points().size(); ++i) {
        const double d = h.nearest_distance(i, 3 * dp);
        lo = std::min(lo, d), sum += d;
      }
      const double mean = sum / h.points().size();
      EXPECT_GE(lo, 0.9 * dp) << "body " << body << " layer " << layer;
      EXPECT_NEAR(mean / dp, 1.0, 0.1) << "body " << body << " layer " << layer;
    }
  }
}

// Random points on an impeller's surface at t = 0 (its swept sides, and the exposed faces between
// staggered discs) lie within dp of one of its surface particles: no hole through which fluid
// could pass (the Monaghan force reaches dp along the wall).
void expect_impeller_covered(const scene::Scene& s, const ExtruderParticles& ep, int index) {
  const ExtruderGeometry g(s);
  const Impeller& imp = g.impeller(index);
  const double dp = s.resolution.dp_mm * kMm, L = g.length_m();
  const sph::Particles& ps = ep.setup.particles;
  PointHash walls(dp, L);
  for (std::size_t w = 0; w < ps.n_wall(); ++w) {
    if (ps.body[w] == kLeftImpellerBody + index && ep.wall_layer[w] == 0)
      walls.insert(rest_position(ps, w));
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  double perimeter = imp.profile().perimeter_m();
  const auto& arcs = imp.profile().arcs();
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    double s_pick = u(rng) * perimeter;
    std::size_t k = 0;
    while (s_pick > arcs[k].length()) s_pick -= arcs[k++].length();
    const Arc& a = arcs[k];
    const Vec2 c = a.point(a.start_rad + a.sweep_rad * s_pick / a.length());
    const double z = u(rng) * L;
    const Vec2 at = imp.axis() + rotate(c, imp.slice_angle_rad(z, 0));
    worst = std::max(worst, walls.distance_to_nearest({at.x(), at.y(), z}, 3 * dp));
  }
  // Faces: points of the planes between pieces that lie on the surface.
  for (const AxialPiece& piece : imp.layout().pieces()) {
    for (int n = 0; n < 2000; ++n) {
      const Vec2 q =
          imp.axis() + imp.profile().tip_radius_m() * Vec2(2 * u(rng) - 1, 2 * u(rng) - 1);
      const Eigen::Vector3d p(q.x(), q.y(), piece.z0_m);
      if (std::abs(imp.signed_distance(p, 0)) > 1e-9) continue;
      worst = std::max(worst, walls.distance_to_nearest(p, 3 * dp));
    }
  }
  EXPECT_LT(worst, dp) << "impeller " << index;
}

// The normal of every first-layer wall particle points into the fluid: along it the distance to
// the wall grows at least half as fast as along the wall's own normal (within 60 deg of it, with
// room for the bisectors on edges).
void expect_normals_into_fluid(const scene::Scene& s, const ExtruderParticles& ep) {
  const ExtruderGeometry g(s);
  const double dp = s.resolution.dp_mm * kMm;
  const sph::Particles& ps = ep.setup.particles;
  const double depth = ep.wall_layer_depth_m[0], step = depth + 0.1 * dp;
  for (std::size_t w = 0; w < ps.n_wall(); ++w) {
    if (ep.wall_layer[w] != 0) continue;
    const Eigen::Vector3d n(ps.nx0[w], ps.ny0[w], ps.nz0[w]);
    ASSERT_NEAR(n.norm(), 1, 1e-12);
    const Eigen::Vector3d p = rest_position(ps, w);
    const double before = g.body_signed_distance(ps.body[w], p, 0);
    ASSERT_GT(g.body_signed_distance(ps.body[w], p + step * n, 0) - before, 0.5 * step)
        << "wall particle " << w << " of body " << ps.body[w] << " at " << p.transpose()
        << " normal " << n.transpose();
  }
}

void expect_sound(const scene::Scene& s) {
  const ExtruderParticles ep = build_extruder_particles(s);
  expect_normals_into_fluid(s, ep);
  expect_fluid_clear(s, ep);
  expect_fluid_clear_of_wall_particles(s, ep);
  expect_wall_spacing(s, ep);
  if (s.wall.model == scene::WallModel::Monaghan2003) {
    expect_impeller_covered(s, ep, 0);
    expect_impeller_covered(s, ep, 1);
  }
}

TEST(ExtruderParticles, KneadingBlockIsSound) { expect_sound(paper("kneading", 1.5, "monaghan", false)); }
TEST(ExtruderParticles, ScrewIsSound) { expect_sound(paper("screw", 1.5, "monaghan", false)); }
TEST(ExtruderParticles, CombinedImpellerIsSound) { expect_sound(paper("combined", 2.0, "monaghan", false)); }
TEST(ExtruderParticles, AdamiLayersAreSound) {
  expect_sound(paper("screw", 1.5, "adami", false));
  expect_sound(paper("kneading", 1.5, "adami", false));
}
TEST(ExtruderParticles, ReversedKneadingBlockIsSound) {
  expect_sound(on_lattice({{"geometry", {{"element", "kneading"}, {"stagger_deg", -30}}},
                         {"resolution", {{"dp_mm", 1.5}}},
                         {"wall", {{"model", "monaghan"}}}}));
}

TEST(ExtruderParticles, BodiesTurnAboutTheirAxes) {
  const scene::Scene s = paper("kneading", 2.5, "monaghan", false);
  const sph::Setup setup = build_extruder(s);
  ASSERT_EQ(setup.bodies.size(), 3u);
  EXPECT_EQ(setup.bodies[0].omega_rad_s, 0);
  const double half_c = (25 + 13.75 + 1.5) / 2 * kMm;
  EXPECT_NEAR(setup.bodies[1].axis_point.x(), -half_c, 1e-15);
  EXPECT_NEAR(setup.bodies[2].axis_point.x(), half_c, 1e-15);
  for (int b = 1; b <= 2; ++b) {
    EXPECT_EQ(setup.bodies[b].omega_rad_s, 1.0);
    EXPECT_EQ(setup.bodies[b].axis, Eigen::Vector3d::UnitZ());
  }
  EXPECT_TRUE(setup.domain.periodic[2]);
  EXPECT_FALSE(setup.domain.periodic[0] || setup.domain.periodic[1]);
  EXPECT_NEAR(setup.domain.length(2), 75 * kMm, 1e-15);
  // Full fill: no gravity, V = omega R_t.
  EXPECT_EQ(setup.body_force_m_s2, Eigen::Vector3d::Zero());
  EXPECT_NEAR(setup.max_speed_m_s, 0.025, 1e-15);
  EXPECT_FALSE(setup.free_surface);
}

// A wall particle moved by its body's rotation stays on that body's surface at the later time.
TEST(ExtruderParticles, WallParticlesFollowTheTurningSurface) {
  const scene::Scene s = paper("screw", 2.5, "monaghan", false);
  const ExtruderGeometry g(s);
  const sph::Setup setup = build_extruder(s);
  const sph::Particles& ps = setup.particles;
  const double t = 0.7;
  for (std::size_t w = 0; w < ps.n_wall(); w += 7) {
    const int body = ps.body[w];
    const Eigen::Vector3d at = setup.bodies[body].position(rest_position(ps, w), t);
    ASSERT_NEAR(g.body_signed_distance(body, at, t), 0, 1e-9) << w;
  }
}

TEST(ExtruderParticles, FullFillStartsOverDense) {
  const scene::Scene s = on_lattice({{"geometry", {{"element", "kneading"}}},
                                   {"resolution", {{"dp_mm", 2.5}}},
                                   {"fluid", {{"initial_overdensity", 0.01}}}});
  const sph::Setup setup = build_extruder(s);
  for (std::size_t i = 0; i < setup.particles.n_fluid; ++i) {
    ASSERT_NEAR(setup.particles.rho[i], 1010, 1e-9);
  }
}

TEST(ExtruderParticles, PartialFillTakesTheLowestPartUnderGravity) {
  for (double fraction : {0.25, 0.5, 0.75}) {
    const scene::Scene s = on_lattice({{"geometry", {{"element", "screw"}}},
                                     {"resolution", {{"dp_mm", 1.5}}},
                                     {"fluid", {{"fill_fraction", fraction}}}});
    const ExtruderParticles ep = build_extruder_particles(s);
    const sph::Setup& setup = ep.setup;
    EXPECT_TRUE(setup.free_surface);
    EXPECT_EQ(setup.body_force_m_s2, Eigen::Vector3d(0, -9.81, 0));
    // V: the paper's 0.5 m/s or the fall over the pool's depth H, whichever is larger, so that
    // c = 10 V keeps the hydrostatic compression g H / c^2 within 0.5 %.
    const double depth = ep.fill_level_m + 26.5 * kMm;
    EXPECT_DOUBLE_EQ(setup.max_speed_m_s, std::max(0.5, std::sqrt(2 * 9.81 * depth)));
    EXPECT_LE(9.81 * depth / std::pow(10 * setup.max_speed_m_s, 2), 0.005 * (1 + 1e-12));
    // The level holds the fraction of the exact free volume.
    const ExtruderGeometry g(s);
    EXPECT_NEAR(free_volume_below_m3(g, ep.fill_level_m) / free_volume_m3(g), fraction, 1e-9);
    const sph::Particles& ps = setup.particles;
    double top = -1, rho_top = 0, rho_bottom = 0, bottom = 1;
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      ASSERT_LT(ps.y[i], ep.fill_level_m);
      if (ps.y[i] > top) top = ps.y[i], rho_top = ps.rho[i];
      if (ps.y[i] < bottom) bottom = ps.y[i], rho_bottom = ps.rho[i];
    }
    EXPECT_GT(rho_bottom, rho_top);  // hydrostatic
    // The lattice rows stop within dp/2 of the level: the achieved fraction can differ by at most
    // that band across the barrel's width, over the free volume.
    const double dp = 1.5 * kMm, width = 2 * (26.5 * kMm) + g.centre_distance_m();
    const double band = dp / 2 * width * g.length_m() / free_volume_m3(g);
    EXPECT_NEAR(ep.fill_fraction_achieved, fraction, band) << fraction;
    expect_fluid_clear(s, ep);
  }
}

// Whether the set-up of `user` with fluid.sound_speed_m_s = c_m_s warns about that field with a
// message containing `about`.
bool sound_speed_warned(nlohmann::json user, double c_m_s, const std::string& about = "") {
  user["resolution"]["dp_mm"] = 3.0;
  user["fluid"]["sound_speed_m_s"] = c_m_s;
  for (const auto& w : build_extruder(on_lattice(user)).warnings) {
    if (w.rfind("fluid.sound_speed_m_s", 0) == 0 && w.find(about) != std::string::npos) return true;
  }
  return false;
}

TEST(ExtruderParticles, ASoundSpeedTooLowForTheHydrostaticPressureIsWarned) {
  const auto warned = [](double c_m_s) {
    return sound_speed_warned({{"geometry", {{"element", "screw"}}}, {"fluid", {{"fill_fraction", 0.9}}}},
                              c_m_s);
  };
  EXPECT_TRUE(warned(1.0));   // the old smoke tiers: about 40 % compression at 90 % fill
  EXPECT_FALSE(warned(0.0));  // c = 10 V
}

// The base kneading block at mu = 1 Pa s: its clearance bound on c is 2.37 m/s
// (docs/physics.md, "The speed of sound of viscous flows"); the default c is that bound.
TEST(ExtruderParticles, ASoundSpeedBelowTheViscousBoundOfTheClearancesIsWarned) {
  const auto warned = [](double c_m_s) {
    return sound_speed_warned({{"geometry", {{"element", "kneading"}}}, {"fluid", {{"viscosity_pa_s", 1.0}}}},
                              c_m_s, "narrowest clearance");
  };
  EXPECT_TRUE(warned(1.0));
  EXPECT_TRUE(warned(2.3));
  EXPECT_FALSE(warned(2.5));
  EXPECT_FALSE(warned(0.0));  // the default
}

TEST(ExtruderParticles, GapBelowOneParticleSpacingIsAcceptedWithAWarning) {
  const sph::Setup setup = build_extruder(paper("kneading", 3.0, "monaghan", false));
  ASSERT_FALSE(setup.warnings.empty());
  bool gap = false;
  for (const auto& w : setup.warnings) gap = gap || w.rfind("geometry.gap_mm", 0) == 0;
  EXPECT_TRUE(gap);
  EXPECT_TRUE(build_extruder(paper("kneading", 0.75 * 2, "monaghan", false)).warnings.empty() ||
              build_extruder(paper("kneading", 1.5, "monaghan", false)).warnings.size() <= 1);
}

}  // namespace
}  // namespace twinmix::geometry
