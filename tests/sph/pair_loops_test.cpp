// The step's pair loops (one neighbour list, float pair arithmetic, the wall model's hooks)
// against a brute-force O(N^2) double sum of the same terms of terms.h, on a few hundred fluid
// particles beside a rotating Adami wall and beside the paper's single layer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "solver/scene/scene.h"
#include "solver/sph/constants.h"
#include "solver/sph/stages.h"
#include "solver/sph/wall_depth.h"
#include "solver/sph/walls.h"

using namespace twinmix;
using sph::Vec3;

namespace {

constexpr double kDp = 1e-3, kRho0 = 1000;
constexpr int kNx = 8, kNy = 6, kNz = 8;

scene::Scene scene_with(const std::string& wall_model, double background_over_b = 0, bool faded = false) {
  nlohmann::json wall = {{"model", wall_model}};
  if (background_over_b > 0) wall["background_pressure_over_b"] = background_over_b;
  if (faded) wall["background_pressure_faded"] = true;
  const nlohmann::json user = {{"geometry", {{"element", "channel"}}},
                               {"wall", wall},
                               {"fluid", {{"viscosity_pa_s", 0.05}}},
                               {"resolution", {{"dp_mm", kDp * 1e3}}}};
  const scene::Resolution r = scene::resolve(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

// Which of the loops' specialisations a case reaches: the extruders' box is periodic along z
// only, a full fill has no body force (no hydrostatic part in (D1)), and a scene's fluid
// particles share one mass (no mass load).
struct Case {
  bool periodic_x = true;
  bool gravity = true;
  bool unequal_masses = false;
  double wall_background_over_b = 0;  // eq. (W1) in the Adami walls' pairs where > 0
  bool wall_background_faded = false;  // eq. (W2)
};

// Fluid on a jittered lattice above three layers of wall particles (y < 0), periodic in z (and x
// unless the case says not); the wall is one body rotating about the z axis through a point below
// it, mid-spin-up (so it has velocity and acceleration). Random fluid velocities and densities
// (and masses, within 5 %, where the case asks).
sph::Setup fluid_beside_a_rotating_wall(const Case& c) {
  sph::Setup s;
  s.domain.lo = {0, -4 * kDp, 0};
  s.domain.hi = {kNx * kDp, 0, kNz * kDp};
  s.domain.periodic = {c.periodic_x, false, true};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const double m = kRho0 * kDp * kDp * kDp;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const double m_i = c.unequal_masses ? m * (1 + 0.05 * u(rng)) : m;
        s.particles.add_fluid((i + 0.5 + 0.2 * u(rng)) * kDp, (j + 0.5 + 0.2 * u(rng)) * kDp,
                              (k + 0.5 + 0.2 * u(rng)) * kDp, m_i, kRho0 * (1 + 0.01 * u(rng)));
        const std::size_t a = s.particles.size() - 1;
        s.particles.vx[a] = 0.05 * u(rng), s.particles.vy[a] = 0.05 * u(rng);
        s.particles.vz[a] = 0.05 * u(rng);
      }
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < kNx; ++i)
        s.particles.add_wall((i + 0.5) * kDp, -(j + 0.5) * kDp, (k + 0.5) * kDp, 0, 1, 0, m, kRho0, 0,
                             (j + 0.5) * kDp);
  s.particles.finalise();
  sph::RigidMotion body;
  body.axis_point = Eigen::Vector3d(0.5 * kNx * kDp, -0.05, 0);
  body.omega_rad_s = 2, body.spin_up_s = 1;
  s.bodies.push_back(body);
  s.body_force_m_s2 = Eigen::Vector3d(0, c.gravity ? -9.81 : 0, 0);
  s.max_speed_m_s = 0.1;
  return s;
}

Vec3 separation(const sph::Particles& ps, const sph::Domain& d, std::size_t a, std::size_t b) {
  return {d.wrap_delta(0, ps.x[a] - ps.x[b]), d.wrap_delta(1, ps.y[a] - ps.y[b]),
          d.wrap_delta(2, ps.z[a] - ps.z[b])};
}
Vec3 velocity(const sph::Particles& ps, std::size_t i) { return {ps.vx[i], ps.vy[i], ps.vz[i]}; }

struct Prepared {
  sph::Setup setup;
  sph::Constants k;
  sph::WallKinematics walls;  // at t = 0.4 s
};

// The state the step's passes see: walls placed at t, pressure from density.
Prepared prepared(const std::string& wall_model, const Case& c = {}) {
  sph::Setup s = fluid_beside_a_rotating_wall(c);
  sph::Constants k = sph::derive_constants(
      scene_with(wall_model, c.wall_background_over_b, c.wall_background_faded), s);
  EXPECT_EQ(k.wall_background.on(), c.wall_background_over_b > 0);
  EXPECT_GT(k.density_diffusion.delta, 0);  // the default: (D1) is part of the rates checked
  EXPECT_EQ(k.hydrostatic_density_gradient_kg_m4.norm() > 0, c.gravity);
  EXPECT_EQ(s.particles.uniform_fluid_mass() > 0, !c.unequal_masses);
  Prepared p{std::move(s), k, {}};
  p.walls = sph::WallKinematics(p.setup.bodies, 0.4);
  sph::move_walls(p.setup.particles, p.walls, p.setup.domain);
  sph::update_pressure(p.setup.particles, p.k);
  return p;
}

void expect_rates_match_brute_force(const std::string& wall_model, const Case& c = {}) {
  Prepared p = prepared(wall_model, c);
  sph::Particles& ps = p.setup.particles;
  const sph::Constants& k = p.k;
  const bool adami = k.wall_model == sph::WallModel::Adami2012;
  sph::NeighbourGrid grid;
  grid.build(ps, p.setup.domain, k.kernel.support());
  sph::NeighbourList list;
  list.build(ps, grid, adami);

  sph::Rates rates;
  sph::PairFields fields;  // the momentum pass's records: the walls' ghost velocities
  sph::compute_fluid_rates(ps, list, k, p.walls, rates, fields);  // after the Adami extrapolation of the walls
  const double dt = 1e-5;
  std::vector<double> drho;
  sph::compute_density_rate(ps, list, k, dt, drho);  // with the walls' extrapolated density

  const double R = k.kernel.support(), mu = k.mu_pa_s;
  std::size_t wall_checked = 0;
  if (adami) {  // eq. (27)-(28), (22)-(23) by brute force
    for (std::size_t w = 0; w < ps.n_wall(); ++w) {
      const std::size_t i = ps.n_fluid + w;
      double sw = 0, spw = 0, scale = 0;
      Vec3 srr = Vec3::Zero(), sv = Vec3::Zero();
      const Vec3 g_minus_a = k.body_force_m_s2 - p.walls.acceleration(ps, w);
      for (std::size_t f = 0; f < ps.n_fluid; ++f) {
        const Vec3 r = separation(ps, p.setup.domain, i, f);
        if (r.norm() >= R) continue;
        const double W = k.kernel.value(r.norm());
        sw += W, spw += ps.p[f] * W, srr += ps.rho[f] * W * r, sv += W * velocity(ps, f);
        scale += W * (std::abs(ps.p[f]) + std::abs(g_minus_a.dot(ps.rho[f] * r)));
      }
      if (sw <= 0) continue;
      ++wall_checked;
      EXPECT_NEAR(ps.p[i], (spw + g_minus_a.dot(srr)) / sw, 1e-5 * scale / sw) << "wall " << w;
      EXPECT_NEAR(fields.records[i].v[0], 2 * p.walls.surface_velocity(ps, w).x() - sv.x() / sw, 1e-5 * 0.1)
          << "wall " << w;
    }
    EXPECT_GT(wall_checked, std::size_t(kNx * kNz));
  }

  std::size_t partly_faded = 0;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    double d = 0, d_scale = 0;
    // eq. (W2): a's share of chi from its depth behind the walls, over every wall particle
    double chi_a = k.wall_background.chi_pa;
    if (k.wall_background.faded) {
      const sph::WallDepth behind = sph::depth_behind_walls(ps, k.dp_m, [&](auto&& visit) {
        for (std::size_t j = ps.n_fluid; j < ps.size(); ++j) {
          const Vec3 r = separation(ps, p.setup.domain, a, j);
          visit(j, r.x(), r.y(), r.z(), r.squaredNorm());
        }
      });
      const double share = sph::WallBackgroundPressure::fade(behind.depth_m, k.dp_m);
      partly_faded += share > 0 && share < 1;
      chi_a *= share;
    }
    Vec3 acc = k.body_force_m_s2, acc_scale = Vec3::Zero();
    for (std::size_t b = 0; b < ps.size(); ++b) {
      if (b == a) continue;
      const Vec3 r = separation(ps, p.setup.domain, a, b);
      if (r.norm() >= R) continue;
      const bool wall = !ps.is_fluid(b);
      const std::size_t w = b - ps.n_fluid;
      const double F = k.kernel.gradient_factor(r.norm());
      const Vec3 v_ab = velocity(ps, a) - velocity(ps, b);
      Vec3 term = Vec3::Zero();
      if (!wall || adami) {
        const double m_b = wall ? ps.mass[b] * ps.rho[b] / k.rho0_kg_m3 : ps.mass[b];
        const Vec3 r_mid = r - dt / 2 * v_ab;
        const double F_mid = k.kernel.gradient_factor(r_mid.norm());
        const double c = sph::continuity(m_b, v_ab, r_mid, F_mid);
        // eq. (D1): V_b = m_b / rho_b, the hydrostatic part at the mid-step separation
        const double s_ab = 0.5 * (k.eos.hydrostatic_gradient_scale(ps.rho[a]) +
                                   k.eos.hydrostatic_gradient_scale(ps.rho[b]));
        const double diffusion = sph::DensityDiffusionMolteni2009::rate(
            k.density_diffusion.pair_factor(k.h_m, k.c_m_s), m_b / ps.rho[b], ps.rho[a] - ps.rho[b],
            k.hydrostatic_density_gradient_kg_m4.dot(r_mid) * s_ab, F_mid);
        d += c + diffusion, d_scale += std::abs(c) + std::abs(diffusion);
        const float* ghost = fields.records[b].v;  // checked against eqs. (22)-(23) above
        const Vec3 u_ab = wall ? Vec3(velocity(ps, a) - Vec3(ghost[0], ghost[1], ghost[2])) : v_ab;
        term = sph::pressure_acceleration(m_b, ps.p[a], ps.rho[a], ps.p[b], ps.rho[b], r, F) +
               k.viscosity.acceleration(m_b, mu, ps.rho[a], mu, ps.rho[b], u_ab, r, r.squaredNorm(), F);
        if (wall) {  // eq. (W1)
          term += m_b * F * sph::WallBackgroundPressure::coefficient(chi_a, 1 / ps.rho[a], 1 / ps.rho[b]) * r;
        }
      } else {
        term = k.viscosity.acceleration(ps.mass[b], mu, ps.rho[a], mu, k.rho0_kg_m3, v_ab, r,
                                        r.squaredNorm(), F) +
               k.boundary_force.acceleration(ps.mass[a], ps.mass[b], r, Vec3(ps.nx[w], ps.ny[w], ps.nz[w]));
      }
      acc += term, acc_scale += term.cwiseAbs();
    }
    EXPECT_NEAR(drho[a], d, 1e-5 * d_scale) << "particle " << a;
    EXPECT_NEAR(rates.ax[a], acc.x(), 1e-5 * acc_scale.x() + 1e-12) << "particle " << a;
    EXPECT_NEAR(rates.ay[a], acc.y(), 1e-5 * acc_scale.y() + 1e-12) << "particle " << a;
    EXPECT_NEAR(rates.az[a], acc.z(), 1e-5 * acc_scale.z() + 1e-12) << "particle " << a;
  }
  if (c.wall_background_faded) {
    EXPECT_GT(partly_faded, 0u);  // the fade is exercised: some shares strictly between 0 and 1
  }
}

}  // namespace

TEST(PairLoops, RatesMatchABruteForceSumBesideARotatingAdamiWall) {
  expect_rates_match_brute_force("adami");
}

TEST(PairLoops, RatesMatchABruteForceSumBesideTheSingleLayerWall) {
  expect_rates_match_brute_force("monaghan");
}

// The extruders' loops: periodic along z only, with and without a body force, one fluid mass or
// several.
TEST(PairLoops, RatesMatchABruteForceSumOnTheExtrudersAxes) {
  for (const bool gravity : {true, false}) {
    for (const bool unequal : {false, true}) {
      SCOPED_TRACE(std::string(gravity ? "with" : "without") + " gravity, " +
                   (unequal ? "unequal" : "equal") + " masses");
      expect_rates_match_brute_force("adami", Case{false, gravity, unequal});
    }
  }
  expect_rates_match_brute_force("monaghan", Case{false, false, false});
}

// The wall background pressure of eq. (W1), on both kinds of axes.
TEST(PairLoops, RatesWithTheWallBackgroundPressureMatchABruteForceSum) {
  for (const bool periodic_x : {true, false}) {
    SCOPED_TRACE(periodic_x ? "periodic in x and z" : "periodic in z");
    expect_rates_match_brute_force("adami", Case{periodic_x, false, false, 0.2});
  }
}

// Eq. (W2): the same term faded by each fluid particle's depth behind the walls, on the jittered
// lattice whose first row lies about 0.3-0.7 dp in front of the (turning) surface, so that some of
// its particles feel part of the term and the rest none.
TEST(PairLoops, RatesWithTheFadedWallBackgroundPressureMatchABruteForceSum) {
  expect_rates_match_brute_force("adami", Case{false, false, false, 0.2, true});
}

TEST(WallBackgroundPressure, FadesFromNoneAtTheLatticeDistanceToAllOnTheSurface) {
  const double dp = 2e-3;
  EXPECT_EQ(sph::WallBackgroundPressure::fade(-std::numeric_limits<double>::infinity(), dp), 0.0);
  EXPECT_EQ(sph::WallBackgroundPressure::fade(-dp, dp), 0.0);
  EXPECT_EQ(sph::WallBackgroundPressure::fade(-0.5 * dp, dp), 0.0);
  EXPECT_DOUBLE_EQ(sph::WallBackgroundPressure::fade(-0.25 * dp, dp), 0.5);
  EXPECT_EQ(sph::WallBackgroundPressure::fade(0.0, dp), 1.0);
  EXPECT_EQ(sph::WallBackgroundPressure::fade(dp, dp), 1.0);
}

// The list holds every pair within the radius, each once, and (for the periodic image) the
// pair's two halves agree.
TEST(NeighbourList, HoldsEveryPairWithinTheRadiusOnce) {
  Prepared p = prepared("adami");
  const sph::Particles& ps = p.setup.particles;
  const double R = p.k.kernel.support();
  sph::NeighbourGrid grid;
  grid.build(ps, p.setup.domain, R);
  sph::NeighbourList list;
  list.build(ps, grid, true);
  for (std::size_t a = 0; a < ps.size(); ++a) {
    std::vector<int> seen(ps.size(), 0);
    for (std::uint32_t b : list.fluid_of(a)) ++seen[b];
    if (ps.is_fluid(a)) for (std::uint32_t b : list.walls_of(a)) ++seen[b];
    for (std::size_t b = 0; b < ps.size(); ++b) {
      const bool counted = ps.is_fluid(a) || ps.is_fluid(b);
      const double r = separation(ps, p.setup.domain, a, b).norm();
      if (b == a || !counted) {
        EXPECT_EQ(seen[b], 0) << a << " " << b;
      } else if (r < R * (1 - 1e-6)) {
        EXPECT_EQ(seen[b], 1) << a << " " << b << " r/R " << r / R;
      } else if (r > R * (1 + 1e-4)) {
        EXPECT_EQ(seen[b], 0) << a << " " << b << " r/R " << r / R;
      }
    }
  }
}

// The scan's result is the same on every CPU: on this machine's (AVX-512's compress where it has
// it, else the portable loop) it equals a plain one-candidate-at-a-time test of the same float
// expression, for lengths that leave tails of every size, with self and candidates exactly at the
// radius among them.
TEST(NeighbourScan, KeepsExactlyTheCandidatesWithinTheRadiusInOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  const float qx = 0.25f, qy = -0.5f, qz = 1.0f, r2max = 1.0f;
  for (std::size_t count = 0; count <= 70; ++count) {
    std::vector<float> fx(count), fy(count), fz(count);
    std::vector<std::uint32_t> order(count);
    for (std::size_t k = 0; k < count; ++k) {
      fx[k] = qx + u(rng), fy[k] = qy + u(rng), fz[k] = qz + u(rng);
      order[k] = static_cast<std::uint32_t>(1000 + 3 * k);
      if (k % 7 == 3) fx[k] = qx + 1.0f, fy[k] = qy, fz[k] = qz;  // r2 exactly r2max: out
      if (k % 11 == 5) fx[k] = qx + 0.5f, fy[k] = qy, fz[k] = qz;  // well inside
    }
    const std::uint32_t self = count > 20 ? order[20] : 999;
    if (count > 20) fx[20] = qx, fy[20] = qy, fz[20] = qz;
    std::vector<std::uint32_t> expected;
    for (std::size_t k = 0; k < count; ++k) {
      const float dx = qx - fx[k], dy = qy - fy[k], dz = qz - fz[k];
      if (dx * dx + dy * dy + dz * dz < r2max && order[k] != self) expected.push_back(order[k]);
    }
    for (std::size_t begin : {std::size_t(0), std::size_t(count / 3)}) {
      std::vector<std::uint32_t> got(count + 1, 0);
      const std::size_t n = sph::scan_candidates(fx.data(), fy.data(), fz.data(), order.data(), begin,
                                                 count, qx, qy, qz, r2max, self, got.data());
      got.resize(n);
      std::vector<std::uint32_t> want;
      for (std::uint32_t j : expected) if (j >= 1000 + 3 * begin) want.push_back(j);
      EXPECT_EQ(got, want) << "count " << count << " begin " << begin;
    }
  }
}
