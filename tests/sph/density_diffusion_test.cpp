// The density diffusion term (D1) of the continuity equation (solver/sph/density_diffusion.h):
// its diffusivity against the analytic decay of a density wave, what it conserves, and its
// hydrostatic correction on a pool at rest.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/scene/scene.h"
#include "solver/sph/constants.h"
#include "solver/sph/simulation.h"
#include "solver/sph/stages.h"
#include "tests/sph/test_setups.h"

using namespace twinmix;

namespace {

constexpr double kDp_m = 1e-3, kRho0 = 1000, kPi = 3.14159265358979323846;

scene::Scene scene_with(double delta, const std::string& wall_model = "adami") {
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"wall", {{"model", wall_model}}},
                           {"fluid", {{"viscosity_pa_s", 1e-3}}},
                           {"resolution", {{"dp_mm", kDp_m * 1e3}}},
                           {"physics", {{"density_diffusion_delta", delta}}}});
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

// d rho / dt of every fluid particle at rest (so that continuity (3) itself gives nothing),
// after the wall model's own work (the Adami extrapolation).
std::vector<double> density_rates_at_rest(sph::Setup& s, const sph::Constants& k) {
  sph::NeighbourGrid grid;
  grid.build(s.particles, s.domain, k.kernel.support());
  sph::NeighbourList list;
  list.build(s.particles, grid, k.wall_model == sph::WallModel::Adami2012);
  sph::update_pressure(s.particles, k);
  sph::Rates rates;
  sph::compute_fluid_rates(s.particles, list, k, sph::WallKinematics(), rates);  // walls at rest
  std::vector<double> drho;
  sph::compute_density_rate(s.particles, list, k, 1e-6, drho);
  return drho;
}

}  // namespace

// A density wave rho0 (1 + eps sin(k x)) on the lattice decays as a diffusion with diffusivity
// delta h c: d rho / dt = -delta h c k^2 (rho - rho0). Brookshaw's Laplacian on the h = 1.5 dp
// lattice misses the continuum second moment by about 1 % and the wave (30 dp, k h = 0.31) adds
// O((k h)^2 / 12); 3 % is allowed.
TEST(DensityDiffusion, DecaysADensityWaveAtTheDiffusivityDeltaHC) {
  const int n = 30;
  sph::Setup s = test_setups::periodic_box(n, kDp_m, 0, 0);
  s.max_speed_m_s = 1;
  const double L = n * kDp_m, wave = 2 * kPi / L, eps = 1e-3;
  for (std::size_t a = 0; a < s.particles.n_fluid; ++a) {
    s.particles.rho[a] = kRho0 * (1 + eps * std::sin(wave * s.particles.x[a]));
  }
  const sph::Constants k = sph::derive_constants(scene_with(0.1), s);
  const std::vector<double> drho = density_rates_at_rest(s, k);
  double num = 0, den = 0;  // least-squares amplitude of the rate's sine
  for (std::size_t a = 0; a < s.particles.n_fluid; ++a) {
    const double sn = std::sin(wave * s.particles.x[a]);
    num += drho[a] * sn, den += sn * sn;
  }
  const double expected = -k.density_diffusion.delta * k.h_m * k.c_m_s * wave * wave * eps * kRho0;
  EXPECT_NEAR(num / den, expected, 0.03 * std::abs(expected));
}

// Antisymmetric in a and b: the total volume-weighted rate sum_a V_a D_a vanishes (to float
// rounding), and the term works against the density's noise: sum_a V_a (rho_a - mean) D_a < 0.
// With delta = 0 the particles at rest see no density rate at all.
TEST(DensityDiffusion, ConservesTheVolumeWeightedDensityAndSmoothsNoise) {
  sph::Setup s = test_setups::periodic_box(12, kDp_m, 0.2, 0);
  s.max_speed_m_s = 1;
  const sph::Constants k = sph::derive_constants(scene_with(0.1), s);
  const std::vector<double> drho = density_rates_at_rest(s, k);
  const sph::Particles& ps = s.particles;
  double mean = 0;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) mean += ps.rho[a];
  mean /= double(ps.n_fluid);
  double total = 0, scale = 0, against_noise = 0;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    const double V = ps.mass[a] / ps.rho[a];
    total += V * drho[a], scale += V * std::abs(drho[a]);
    against_noise += V * (ps.rho[a] - mean) * drho[a];
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(std::abs(total), 1e-5 * scale);
  EXPECT_LT(against_noise, 0);

  sph::Setup off = test_setups::periodic_box(12, kDp_m, 0.2, 0);
  off.max_speed_m_s = 1;
  const std::vector<double> none = density_rates_at_rest(off, sph::derive_constants(scene_with(0), off));
  for (double d : none) ASSERT_EQ(d, 0.0);
}

// A pool at rest under gravity, its fluid at the hydrostatic density of the Cole equation and its
// Adami dummies extrapolated from it: with the hydrostatic correction the term leaves it alone
// (what is left is the profile's curvature and float rounding); without it, each particle near
// the free surface, whose kernel is one-sided, sees Brookshaw's Laplacian of the hydrostatic
// gradient, of order delta c rho0 g / c^2. At least 100 times less is asserted. (Measured first
// with the fluid at the linearised density rho0 (1 + g d / c^2) and the correction linearised too,
// the pairs with the dummies kept 1.9 % of the uncorrected worst: the dummies' density comes
// through the full equation of state, which the correction now follows, density_diffusion.h.)
TEST(DensityDiffusion, HydrostaticCorrectionLeavesAPoolAtRest) {
  constexpr double kG = 9.81, kSpeed = 0.5;
  const int layers = 8;
  sph::Setup s = test_setups::slab(10, layers, kDp_m, kRho0, 3, kRho0);
  s.body_force_m_s2 = Eigen::Vector3d(0, -kG, 0);
  s.max_speed_m_s = kSpeed;
  const sph::Constants k = sph::derive_constants(scene_with(0.1), s);
  const double top = layers * kDp_m, c = k.c_m_s;
  for (std::size_t a = 0; a < s.particles.n_fluid; ++a) {
    s.particles.rho[a] = k.eos.hydrostatic_density(kG * (top - s.particles.y[a]));
  }
  sph::Setup uncorrected_setup = s;
  const std::vector<double> corrected = density_rates_at_rest(s, k);
  sph::Constants uncorrected_k = k;
  uncorrected_k.hydrostatic_density_gradient_kg_m4.setZero();
  const std::vector<double> uncorrected = density_rates_at_rest(uncorrected_setup, uncorrected_k);
  double worst = 0, worst_uncorrected = 0;
  for (std::size_t a = 0; a < corrected.size(); ++a) {
    worst = std::max(worst, std::abs(corrected[a]));
    worst_uncorrected = std::max(worst_uncorrected, std::abs(uncorrected[a]));
  }
  EXPECT_GT(worst_uncorrected, 0.1 * k.density_diffusion.delta * c * kRho0 * kG / (c * c));
  EXPECT_LT(worst, 1e-2 * worst_uncorrected);
}

// The same pool run by the time step with every default (density diffusion on): after 0.25 s,
// about eight gravity-wave periods of the pool (sqrt(H / g) = 0.03 s), it is still at rest: its
// largest speed stays below 1 % of the speed of sound and its density within 1 % of rho0 (the
// hydrostatic span is rho0 g H / c^2 = 0.3 %).
TEST(DensityDiffusion, APoolUnderGravityStaysAtRestWithTheDefaults) {
  constexpr double kG = 9.81, kSpeed = 0.5;
  const int layers = 8;
  sph::Setup s = test_setups::slab(8, layers, kDp_m, kRho0, 3, kRho0);
  s.bodies.push_back(sph::RigidMotion{});  // the floor, at rest
  s.body_force_m_s2 = Eigen::Vector3d(0, -kG, 0);
  s.max_speed_m_s = kSpeed;
  const double c = 10 * kSpeed, top = layers * kDp_m;
  const sph::EquationOfStateCole eos{kRho0, c};
  for (std::size_t a = 0; a < s.particles.n_fluid; ++a) {
    s.particles.rho[a] = eos.hydrostatic_density(kG * (top - s.particles.y[a]));
  }
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"fluid", {{"viscosity_pa_s", 8.9e-4}}},
                           {"resolution", {{"dp_mm", kDp_m * 1e3}}}});
  ASSERT_TRUE(r.ok());
  sph::Simulation sim(r.scene, std::move(s));
  ASSERT_EQ(sim.constants().c_m_s, c);
  ASSERT_GT(sim.constants().density_diffusion.delta, 0);
  while (sim.time() < 0.25) sim.step(0.25);
  const sph::Particles& ps = sim.particles();
  double v2 = 0, deviation = 0;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    v2 = std::max(v2, ps.vx[a] * ps.vx[a] + ps.vy[a] * ps.vy[a] + ps.vz[a] * ps.vz[a]);
    deviation = std::max(deviation, std::abs(ps.rho[a] / kRho0 - 1));
  }
  EXPECT_LT(std::sqrt(v2), 0.01 * c);
  EXPECT_LT(deviation, 0.01);
}
