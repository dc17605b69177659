// The analytic solutions of the validation cases checked against limits they must reach: the
// Taylor-Couette start-up series (solver/validation/analytic.h) at rest before its start, steady
// long after, and beside the wall at early times as Stokes' first problem on a curved wall.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/validation/analytic.h"

using twinmix::validation::TaylorCouetteStartUp;
using twinmix::validation::taylor_couette_u_theta;

namespace {

constexpr double R1 = 13.75e-3, R2 = 26.5e-3, kOmega = 1.0, kNu = 8.9e-7;
const double kViscousTime_s = (R2 - R1) * (R2 - R1) / kNu;

TEST(TaylorCouetteStartUp, AtRestJustAfterTheStartAwayFromTheWall) {
  const TaylorCouetteStartUp s(R1, R2, kOmega, kNu);
  // The earliest time the 80 modes resolve (analytic.h); the layer sqrt(nu t) is 3 % of the gap,
  // so from 0.3 of the gap on the fluid is at rest to round-off (erfc(4.8) = 1e-11).
  const double t = 1e-3 * kViscousTime_s;
  for (double f : {0.3, 0.5, 0.9}) {
    EXPECT_LT(std::abs(s.u_theta(R1 + f * (R2 - R1), t)), 1e-3 * kOmega * R1) << f;
  }
}

TEST(TaylorCouetteStartUp, SteadyLongAfter) {
  const TaylorCouetteStartUp s(R1, R2, kOmega, kNu);
  for (double f : {0.05, 0.3, 0.7, 0.95}) {
    const double r = R1 + f * (R2 - R1);
    EXPECT_NEAR(s.u_theta(r, 5 * kViscousTime_s), taylor_couette_u_theta(r, R1, R2, kOmega),
                1e-9 * kOmega * R1) << f;
  }
}

// For a layer thin against R1, u = omega R1 sqrt(R1 / r) erfc((r - R1) / (2 sqrt(nu t))) to
// leading order in the curvature (the first correction is of order sqrt(nu t) / R1, 1 % here).
TEST(TaylorCouetteStartUp, EarlyLayerIsStokesFirstProblem) {
  const TaylorCouetteStartUp s(R1, R2, kOmega, kNu);
  const double t = 1e-3 * kViscousTime_s, delta = std::sqrt(kNu * t);  // 0.4 mm
  ASSERT_LT(delta / R1, 0.03);
  for (double y_over_delta : {0.25, 0.5, 1.0, 2.0}) {
    const double r = R1 + y_over_delta * delta;
    const double layer = kOmega * R1 * std::sqrt(R1 / r) * std::erfc(y_over_delta / 2);
    EXPECT_NEAR(s.u_theta(r, t), layer, 0.03 * kOmega * R1) << y_over_delta;
  }
}

}  // namespace
