// Fill profile along z and the run's error indicators on hand-built particle sets.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/analysis/error_indicators.h"
#include "solver/analysis/fill_profile.h"
#include "tests/analysis/lattice.h"

using namespace twinmix;

namespace {

constexpr double kDp = 1e-3;

}  // namespace

TEST(FillProfile, LatticeFillsBinsOfAnyWidthEqually) {
  const test_lattice::Lattice l = test_lattice::cube(12, kDp, {true, true, true});
  const double total = analysis::fluid_volume(l.particles);
  for (int bins : {1, 5, 7, 12, 25}) {  // bin widths 12, 2.4, 1.71, 1 and 0.48 dp
    const std::vector<double> v = analysis::fluid_volume_per_bin(l.particles, l.domain, bins, kDp);
    for (double b : v) ASSERT_NEAR(b / (total / bins), 1, 1e-12) << bins << " bins";
  }
}

TEST(FillProfile, FluidPiledUpInHalfTheLength) {
  // Only the particles with z < 6 dp: bins over that half are full, the others empty.
  const test_lattice::Lattice full = test_lattice::cube(12, kDp, {true, true, true});
  sph::Particles half;
  for (std::size_t i = 0; i < full.particles.size(); ++i) {
    if (full.particles.z[i] < 6 * kDp) {
      half.add_fluid(full.particles.x[i], full.particles.y[i], full.particles.z[i],
                     full.particles.mass[i], full.particles.rho[i]);
    }
  }
  const double free_per_bin = analysis::fluid_volume(full.particles) / 4;
  const std::vector<double> v = analysis::fluid_volume_per_bin(half, full.domain, 4, kDp);
  EXPECT_NEAR(v[0] / free_per_bin, 1, 1e-12);
  EXPECT_NEAR(v[1] / free_per_bin, 1, 1e-12);
  EXPECT_NEAR(v[2] / free_per_bin, 0, 1e-12);
  EXPECT_NEAR(v[3] / free_per_bin, 0, 1e-12);
}

TEST(ErrorIndicators, DensityMassVolume) {
  test_lattice::Lattice l = test_lattice::cube(6, kDp, {true, true, true});
  l.particles.rho[3] = 1000 * 1.013, l.particles.rho[7] = 1000 * 0.98;
  EXPECT_NEAR(analysis::max_density_deviation(l.particles, 1000), 0.02, 1e-12);
  EXPECT_NEAR(analysis::fluid_mass(l.particles), 216 * 1000 * kDp * kDp * kDp, 1e-15);
  l.particles.x[5] = NAN;
  EXPECT_EQ(analysis::count_non_finite(l.particles), 1u);
}

TEST(ErrorIndicators, FluidBehindAWallCountsAsInsideTheSolid) {
  // Single-layer walls on y = 0 and y = 4 dp (normals into the fluid), fluid between them from
  // y = dp/2, periodic in x and z.
  const int n = 8;
  sph::Particles ps;
  const double m = 1000 * kDp * kDp * kDp;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < n; ++i)
        ps.add_fluid((i + 0.5) * kDp, (j + 0.5) * kDp, (k + 0.5) * kDp, m, 1000);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      ps.add_wall((i + 0.5) * kDp, 0, (k + 0.5) * kDp, 0, 1, 0, m, 1000, 0);
      ps.add_wall((i + 0.5) * kDp, 4 * kDp, (k + 0.5) * kDp, 0, -1, 0, m, 1000, 1);
    }
  ps.finalise();
  sph::Domain d;
  d.lo = {0, 0, 0};
  d.hi = {n * kDp, 0, n * kDp};
  d.periodic = {true, false, true};
  EXPECT_EQ(analysis::count_fluid_in_solids(ps, d, kDp).inside, 0u);

  ps.y[0] = 0.05 * kDp;  // close to the wall but on its fluid side
  ps.y[1] = -0.3 * kDp;  // behind the wall
  ps.x[2] = 3.1 * kDp, ps.y[2] = -0.4 * kDp, ps.z[2] = 2.4 * kDp;  // behind it, between particles
  ps.y[3] = -5 * kDp;     // far out of the box of the walls
  ps.y[4] = -0.15 * kDp;  // behind, but within the tolerance that clears wall corners
  const analysis::SolidPenetration p = analysis::count_fluid_in_solids(ps, d, kDp);
  EXPECT_EQ(p.inside, 2u);
  EXPECT_EQ(p.escaped, 1u);
}
