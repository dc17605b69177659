// The analyses give bit-for-bit the same results whatever the number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "solver/analysis/ftle.h"
#include "solver/analysis/mixing_measure.h"
#include "tests/analysis/lattice.h"

using namespace twinmix;

TEST(Determinism, MixingAndFtleDoNotDependOnThreads) {
  const double dp = 1e-3, radius = 3 * dp;
  const test_lattice::Lattice l = test_lattice::cube(24, dp, {true, true, true}, 0.3);
  const std::size_t n = l.particles.size();
  std::mt19937 rng(17);
  std::vector<std::uint8_t> member(n);
  std::vector<double> dx(n), dy(n), dz(n);
  for (std::size_t i = 0; i < n; ++i) {
    member[i] = static_cast<std::uint8_t>(test_lattice::coin(rng, 0.4) |
                                          (test_lattice::coin(rng, 0.2) << 1));
    const double x = l.particles.x[i], y = l.particles.y[i];
    dx[i] = 0.3 * std::sin(300 * y) * dp, dy[i] = 0.2 * std::cos(200 * x) * dp, dz[i] = 0;
  }
  sph::NeighbourGrid grid;
  grid.build(l.particles, l.domain, analysis::mixing_search_radius(radius));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto m1 = analysis::local_mixing_volumes(l.particles, grid, member, 2);
  const auto f1 = analysis::ftle_field(l.particles, l.domain, dx, dy, dz, 1.0, radius);
  omp_set_num_threads(std::max(2, threads));
  const auto m2 = analysis::local_mixing_volumes(l.particles, grid, member, 2);
  const auto f2 = analysis::ftle_field(l.particles, l.domain, dx, dy, dz, 1.0, radius);
  omp_set_num_threads(threads);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(m1[k].m, m2[k].m);
  EXPECT_EQ(f1.sigma, f2.sigma);
  EXPECT_EQ(f1.sigma_eq11, f2.sigma_eq11);
}
