// The Shepard filter of the density (solver/sph/density_filter_shepard.cpp) and its schedule in the
// time step (physics.density_filter_every_steps).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/scene/scene.h"
#include "solver/sph/constants.h"
#include "solver/sph/simulation.h"
#include "tests/sph/test_setups.h"

using namespace twinmix;

namespace {

constexpr double kDp_m = 1e-4, kRho0 = 1000;

scene::Scene scene_with_filter(int every) {
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"fluid", {{"viscosity_pa_s", 1e-3}}},
                           {"resolution", {{"dp_mm", kDp_m * 1e3}}},
                           {"physics", {{"density_filter_every_steps", every}}}});
  EXPECT_TRUE(r.ok());
  return r.scene;
}

sph::Setup slab(int n, int layers, double rho, int wall_layers, double rho_wall) {
  return test_setups::slab(n, layers, kDp_m, rho, wall_layers, rho_wall);
}

// Applies the filter once to the setup's particles.
sph::Particles filtered(const scene::Scene& sc, sph::Setup s) {
  const sph::Constants k = sph::derive_constants(sc, s);
  sph::NeighbourGrid grid;
  grid.build(s.particles, s.domain, k.kernel.support());
  sph::NeighbourList list;
  list.build(s.particles, grid, false);
  std::vector<double> scratch;
  sph::filter_density_shepard(s.particles, list, k, scratch);
  return s.particles;
}

double standard_deviation(const std::vector<double>& v, std::size_t n) {
  double mean = 0, sq = 0;
  for (std::size_t i = 0; i < n; ++i) mean += v[i];
  mean /= n;
  for (std::size_t i = 0; i < n; ++i) sq += (v[i] - mean) * (v[i] - mean);
  return std::sqrt(sq / n);
}

}  // namespace

// The normalisation: a uniform density stays uniform to round-off, at the free surfaces too, where
// a summation density would fall to about half (the reason it is the Shepard form and not sum m W).
TEST(DensityFilterShepard, KeepsAUniformDensityAtAFreeSurface) {
  const sph::Particles ps = filtered(scene_with_filter(20), slab(10, 6, 1003.0, 0, 0));
  for (std::size_t a = 0; a < ps.n_fluid; ++a) EXPECT_NEAR(ps.rho[a], 1003.0, 1e-9) << a;
}

// Dummy wall particles count with their volume m / rho0 and their (extrapolated) density: fluid and
// walls at one density stay at it; walls at another density pull the fluid beside them toward it,
// and only within the kernel's reach (2h = 3 dp).
TEST(DensityFilterShepard, TakesTheDummyWallParticlesWithTheirDensity) {
  const scene::Scene sc = scene_with_filter(20);
  const sph::Particles same = filtered(sc, slab(10, 6, kRho0, 3, kRho0));
  for (std::size_t a = 0; a < same.n_fluid; ++a) EXPECT_NEAR(same.rho[a], kRho0, 1e-9) << a;
  const sph::Particles denser = filtered(sc, slab(10, 6, kRho0, 3, 1010.0));
  for (std::size_t a = 0; a < denser.n_fluid; ++a) {
    if (denser.y[a] < 0.6 * kDp_m) {
      EXPECT_GT(denser.rho[a], kRho0 + 1) << a;
    }
    if (denser.y[a] > 3.3 * kDp_m) {
      EXPECT_NEAR(denser.rho[a], kRho0, 1e-9) << a;
    }
    EXPECT_LT(denser.rho[a], 1010.0) << a;  // a weighted mean stays within the values it averages
  }
}

// Under gravity the filter keeps a hydrostatic pool as it is: fluid and dummy particles with the
// linearised hydrostatic density rho0 (1 + g (H - y) / c^2) stay at it (each neighbour is
// referred to the particle's height first). Without that reference the same pool is not kept: the
// particles near its free surface and its bottom are pulled toward their neighbours' mean, the
// ratchet that drove a 10 % fill's density up by 3.4 % in 1 s when filtered every step.
TEST(DensityFilterShepard, KeepsAHydrostaticPoolAsItIs) {
  constexpr double kG = 9.81, kSpeed = 0.5, kC = 10 * kSpeed;
  const int layers = 6;
  const double top = layers * kDp_m;
  auto pool = [&](bool gravity) {
    sph::Setup s = slab(10, layers, kRho0, 3, kRho0);
    for (std::size_t a = 0; a < s.particles.size(); ++a) {
      s.particles.rho[a] = kRho0 * (1 + kG * (top - s.particles.y[a]) / (kC * kC));
    }
    s.max_speed_m_s = kSpeed;
    if (gravity) s.body_force_m_s2 = Eigen::Vector3d(0, -kG, 0);
    return s;
  };
  const scene::Scene sc = scene_with_filter(20);
  const sph::Setup before = pool(true);
  const sph::Particles kept = filtered(sc, pool(true));
  const sph::Particles unreferenced = filtered(sc, pool(false));
  double worst_kept = 0, worst_unreferenced = 0;
  for (std::size_t a = 0; a < kept.n_fluid; ++a) {
    worst_kept = std::max(worst_kept, std::abs(kept.rho[a] - before.particles.rho[a]));
    worst_unreferenced =
        std::max(worst_unreferenced, std::abs(unreferenced.rho[a] - before.particles.rho[a]));
  }
  EXPECT_LT(worst_kept, 1e-9);
  // The pool's hydrostatic span is rho0 g H / c^2 = 0.235 kg/m^3 (H = 6 dp); the unreferenced
  // filter raises the particles below the free surface by several per cent of it (0.020 kg/m^3
  // measured), in one application.
  EXPECT_GT(worst_unreferenced, 0.01);
}

// Noise at the particle scale is averaged out: the kernel spans about 30 neighbours, so the
// standard deviation of independent noise falls by several times; at least 2 is asserted.
TEST(DensityFilterShepard, SmoothsParticleScaleNoise) {
  sph::Setup s = test_setups::periodic_box(10, kDp_m, 0.2, 0);
  const double before = standard_deviation(s.particles.rho, s.particles.n_fluid);
  const sph::Particles ps = filtered(scene_with_filter(20), std::move(s));
  const double after = standard_deviation(ps.rho, ps.n_fluid);
  EXPECT_GT(before, 0.5);  // the setup's +-0.2 % noise, about 1.15 kg/m^3
  EXPECT_LT(after, before / 2);
}

// The schedule: with N = 3 the first two steps are those of the unfiltered run, bit for bit, and the
// third differs; with 0 nothing is filtered.
TEST(DensityFilterShepard, RunsOnEveryNthStepOnly) {
  auto run = [](int every, int steps) {
    sph::Simulation sim(scene_with_filter(every), test_setups::periodic_box(10, kDp_m, 0.2, 1e-3));
    for (int s = 0; s < steps; ++s) sim.step(1e9);
    return sim.particles().rho;
  };
  EXPECT_EQ(run(3, 2), run(0, 2));
  EXPECT_NE(run(3, 3), run(0, 3));
}
