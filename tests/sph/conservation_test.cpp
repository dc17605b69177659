// Conservation in a fully periodic box without walls, periodic wrap, and thread independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "tests/sph/test_setups.h"

using namespace twinmix;

namespace {

scene::Scene box_scene() {
  // dp = 0.1 mm, c = 10 x 1 mm/s, water-like viscosity.
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"fluid", {{"viscosity_pa_s", 1e-3}}},
                           {"resolution", {{"dp_mm", 0.1}}}});
  EXPECT_TRUE(r.ok());
  return r.scene;
}

struct Totals {
  double mass = 0;
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
};

Totals totals(const sph::Particles& ps) {
  Totals t;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    t.mass += ps.mass[i];
    t.momentum += ps.mass[i] * Eigen::Vector3d(ps.vx[i], ps.vy[i], ps.vz[i]);
  }
  return t;
}

}  // namespace

TEST(Conservation, MassIsExactAndMomentumToRoundOff) {
  const scene::Scene sc = box_scene();
  sph::Simulation sim(sc, test_setups::periodic_box(10, 1e-4, 0.2, 1e-3));
  const Totals before = totals(sim.particles());
  const std::size_t n = sim.particles().size();
  for (int s = 0; s < 100; ++s) sim.step(1e9);
  const Totals after = totals(sim.particles());
  EXPECT_EQ(sim.particles().size(), n);
  EXPECT_EQ(after.mass, before.mass);  // masses are constant and no particle is lost
  // Pressure and viscous pair forces are antisymmetric; the residual is floating-point round-off.
  double p_scale = 0;
  for (std::size_t i = 0; i < n; ++i) p_scale += sim.particles().mass[i] * 1e-3;
  EXPECT_LT((after.momentum - before.momentum).norm(), 1e-12 * p_scale);
  EXPECT_GT(sim.time(), 0);
}

// Kinetic plus elastic energy of the fluid. With the Cole equation of state the elastic energy per
// unit mass is e(rho) = int_rho0^rho P(s) / s^2 ds = B [rho^(g-1) / ((g-1) rho0^g) + 1 / rho] - e0,
// B = rho0 c^2 / g. Continuity (3) and the symmetric pressure term of (6) conserve the sum exactly
// in continuous time.
double total_energy(const sph::Particles& ps, const sph::Constants& k) {
  const double g = k.eos.gamma, rho0 = k.rho0_kg_m3, B = rho0 * k.c_m_s * k.c_m_s / g;
  auto e = [&](double rho) { return B * (std::pow(rho / rho0, g - 1) / ((g - 1) * rho0) + 1 / rho); };
  double E = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double v2 = ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i];
    E += ps.mass[i] * (0.5 * v2 + e(ps.rho[i]) - e(rho0));
  }
  return E;
}

// Without viscosity nothing damps the sound waves that the random start sets off, so an integrator
// that amplifies them (a Heun-type predictor-corrector does, by (omega dt)^4 / 8 per step) shows it
// as growing energy. The Stoermer-Verlet scheme conserves a nearby energy. Measured over 3000 steps
// (1500 h / c): the Heun-type scheme of the first version grew the energy of a 1000-particle box
// 2800-fold; this one keeps this 512-particle box within 1.3 % (the time step adapts, so the scheme
// is not exactly symplectic). The density diffusion is off here: it damps sound by design (with
// the default delta = 0.1 this box loses 99.6 % of its energy in the 3000 steps).
TEST(Integrator, AcousticEnergyIsConservedWithoutViscosity) {
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"fluid", {{"viscosity_pa_s", 0.0}}},
                           {"resolution", {{"dp_mm", 0.1}}},
                           {"physics", {{"density_diffusion_delta", 0.0}}}});
  ASSERT_TRUE(r.ok());
  sph::Simulation sim(r.scene, test_setups::periodic_box(8, 1e-4, 0.2, 1e-3));
  const double E0 = total_energy(sim.particles(), sim.constants());
  ASSERT_GT(E0, 0);
  double E_min = E0, E_max = E0;
  for (int s = 0; s < 3000; ++s) {
    sim.step(1e9);
    const double E = total_energy(sim.particles(), sim.constants());
    E_min = std::min(E_min, E), E_max = std::max(E_max, E);
  }
  EXPECT_LT((E_max - E_min) / E0, 0.05) << "E0 " << E0 << " min " << E_min << " max " << E_max;
}

TEST(Periodic, WrapAndMinimumImage) {
  sph::Domain d;
  d.lo = {0, 0, -1};
  d.hi = {2, 1, 1};
  d.periodic = {true, false, true};
  EXPECT_DOUBLE_EQ(d.wrap_position(0, 2.25), 0.25);
  EXPECT_DOUBLE_EQ(d.wrap_position(0, -0.25), 1.75);
  EXPECT_DOUBLE_EQ(d.wrap_position(2, 1.5), -0.5);
  EXPECT_EQ(d.wrap_position(1, 7.0), 7.0);  // not periodic
  EXPECT_NEAR(d.wrap_delta(0, 1.9), -0.1, 1e-15);
  EXPECT_NEAR(d.wrap_delta(0, -1.9), 0.1, 1e-15);
  EXPECT_EQ(d.wrap_delta(0, 1.9), -d.wrap_delta(0, -1.9));  // antisymmetric to the bit
  const double w = d.wrap_position(0, 2.0 - 1e-17);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, 2.0);
}

TEST(Periodic, NeighboursAcrossTheBoundary) {
  // Two particles near opposite faces of a periodic box are neighbours through the boundary.
  sph::Particles ps;
  ps.add_fluid(0.05, 0.5, 0.5, 1, 1000);
  ps.add_fluid(0.95, 0.5, 0.5, 1, 1000);
  ps.add_fluid(0.5, 0.5, 0.5, 1, 1000);
  ps.finalise();
  sph::Domain d;
  d.hi = {1, 1, 1};
  d.periodic = {true, true, true};
  sph::NeighbourGrid grid;
  grid.build(ps, d, 0.3);
  int found = 0;
  grid.for_each_neighbour(ps, 0, [&](std::size_t j, double dx, double, double, double r2) {
    EXPECT_EQ(j, 1u);
    EXPECT_NEAR(dx, 0.1, 1e-12);
    EXPECT_NEAR(r2, 0.01, 1e-12);
    ++found;
  });
  EXPECT_EQ(found, 1);
  // A period just over twice the radius: two cells along each axis, which the 3-cell stencil
  // sees through two images, and still each pair once, as its minimum image.
  grid.build(ps, d, 0.48);
  std::vector<int> seen(3, 0);
  grid.for_each_neighbour(ps, 0, [&](std::size_t j, double dx, double, double, double) {
    ++seen[j];
    EXPECT_NEAR(dx, j == 1 ? 0.1 : -0.45, 1e-12) << j;
  });
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 1}));
  EXPECT_THROW(grid.build(ps, d, 0.5), std::invalid_argument);  // a period of twice the radius
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameBits) {
  const scene::Scene sc = box_scene();
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    sph::Simulation sim(sc, test_setups::periodic_box(12, 1e-4, 0.3, 1e-3));
    for (int s = 0; s < 40; ++s) sim.step(1e9);
    return sim.particles();
  };
  const int saved = omp_get_max_threads();
  const sph::Particles one = run(1), two = run(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one.x[i], two.x[i]) << i;
    ASSERT_EQ(one.y[i], two.y[i]) << i;
    ASSERT_EQ(one.z[i], two.z[i]) << i;
    ASSERT_EQ(one.vx[i], two.vx[i]) << i;
    ASSERT_EQ(one.vy[i], two.vy[i]) << i;
    ASSERT_EQ(one.vz[i], two.vz[i]) << i;
    ASSERT_EQ(one.rho[i], two.rho[i]) << i;
  }
}
