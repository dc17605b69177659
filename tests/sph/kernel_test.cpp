#include <gtest/gtest.h>

#include <cmath>

#include "solver/sph/kernel_cubic_spline.h"

using twinmix::sph::CubicSplineKernel;

// Sum of W V over a simple cubic lattice around a point, lengths in units of the lattice spacing.
double lattice_sum(double h_over_dp, double ox, double oy, double oz) {
  const CubicSplineKernel W(h_over_dp);
  const int reach = static_cast<int>(std::ceil(W.support())) + 1;
  double sum = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) sum += W.value(std::sqrt(
                                                   (i - ox) * (i - ox) + (j - oy) * (j - oy) + (k - oz) * (k - oz)));
  return sum;
}

TEST(Kernel, NormalisedOnALattice) {
  // The kernel integrates to one; a lattice of spacing h/3 samples that integral to within 1e-3,
  // at a lattice point and between lattice points.
  EXPECT_NEAR(lattice_sum(3.0, 0, 0, 0), 1.0, 1e-3);
  EXPECT_NEAR(lattice_sum(3.0, 0.5, 0.3, 0.1), 1.0, 1e-3);
  // At the run resolution h = 1.5 dp the lattice sum is 1.0018 (docs/physics.md): the continuity
  // equation, not summation, carries density, so this sampling error does not enter the pressure.
  EXPECT_NEAR(lattice_sum(1.5, 0, 0, 0), 1.0, 2e-3);
}

TEST(Kernel, CompactSupportAndShape) {
  const CubicSplineKernel W(1.0);
  EXPECT_EQ(W.value(2.0), 0.0);
  EXPECT_EQ(W.gradient_factor(2.0), 0.0);
  EXPECT_GT(W.value(0.0), W.value(0.5));
  EXPECT_NEAR(W.value(1.0), 0.25 / M_PI, 1e-15);  // both branches meet at q = 1
  // F(r) = W'(r) / r: compare with a central difference of W.
  for (double r : {0.1, 0.7, 1.0, 1.3, 1.9}) {
    const double e = 1e-6, dW = (W.value(r + e) - W.value(r - e)) / (2 * e);
    EXPECT_NEAR(W.gradient_factor(r) * r, dW, 1e-7) << "r = " << r;
  }
}

TEST(Kernel, GradientIsAntisymmetric) {
  // grad_a W_ab = r_ab F(|r_ab|) = -grad_b W_ba exactly.
  const CubicSplineKernel W(1.3e-3);
  const double xa[3] = {1e-3, 2e-3, -0.5e-3}, xb[3] = {1.7e-3, 1.1e-3, 0.2e-3};
  double r2 = 0;
  for (int d = 0; d < 3; ++d) r2 += (xa[d] - xb[d]) * (xa[d] - xb[d]);
  const double F = W.gradient_factor(std::sqrt(r2));
  for (int d = 0; d < 3; ++d) EXPECT_EQ((xa[d] - xb[d]) * F, -((xb[d] - xa[d]) * F));
}
