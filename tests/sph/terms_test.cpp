// Each term of the formulation on a hand-built particle pair, against the formula worked by hand.
#include <gtest/gtest.h>

#include "solver/sph/equation_of_state_cole.h"
#include "solver/sph/kernel_cubic_spline.h"
#include "solver/sph/terms.h"
#include "solver/sph/viscosity_xi.h"

using namespace twinmix::sph;

namespace {
// Two particles on the x axis, a at x = r, b at the origin, h = 1 mm, r = 1.5 mm (q = 1.5):
// F = W'(r)/r = -(sigma/h^2) 0.75 (2 - q)^2 / q with sigma = 1 / (pi h^3).
constexpr double kH = 1e-3, kR = 1.5e-3;
const double kSigma = 1 / (M_PI * kH * kH * kH);
const double kF = -(kSigma / (kH * kH)) * 0.75 * 0.25 / 1.5;
const Vec3 kRab(kR, 0, 0);
}  // namespace

TEST(EquationOfState, ColeEq4) {
  const EquationOfStateCole eos{1000, 0.25};
  EXPECT_EQ(eos.pressure(1000), 0.0);
  // P = c^2 rho0 / 7 (1.01^7 - 1)
  EXPECT_NEAR(eos.pressure(1010), 0.0625 * 1000 / 7 * (std::pow(1.01, 7) - 1), 1e-12);
  EXPECT_LT(eos.pressure(990), 0.0);
  for (double rho : {980.0, 1000.0, 1013.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9);
}

TEST(Terms, GradientFactorMatchesHand) {
  const CubicSplineKernel W(kH);
  EXPECT_NEAR(W.gradient_factor(kR), kF, 1e-9 * std::abs(kF));
}

TEST(Terms, ContinuityEq3) {
  // Approaching particles (v_ab . r_ab < 0 with F < 0) compress: d rho / dt > 0.
  const double m = 1e-6;
  const Vec3 v_ab(-0.01, 0.02, 0);  // only the x component projects on r_ab
  EXPECT_NEAR(continuity(m, v_ab, kRab, kF), m * kF * (-0.01 * kR), 1e-18);
  EXPECT_GT(continuity(m, v_ab, kRab, kF), 0);
}

TEST(Terms, PressureEq6Repels) {
  const double m = 1e-6, rho = 1000, p = 5.0;
  const Vec3 a = pressure_acceleration(m, p, rho, p, rho, kRab, kF);
  EXPECT_NEAR(a.x(), -m * 2 * p / (rho * rho) * kF * kR, 1e-15);
  EXPECT_GT(a.x(), 0);  // a is pushed away from b, along +x
  EXPECT_EQ(a.y(), 0);
  // Newton's third law: b feels the opposite.
  const Vec3 b = pressure_acceleration(m, p, rho, p, rho, -kRab, kF);
  EXPECT_EQ(a.x(), -b.x());
}

TEST(Terms, ViscosityCleary1998Eq6) {
  const ViscosityCleary1998 visc{5.0, 0.01 * kH * kH};
  const double m = 1e-6, rho = 1000, mu = 1e-3;
  const Vec3 v_ab(-0.02, 0, 0);  // a moves toward b
  const Vec3 acc = visc.acceleration(m, mu, rho, mu, rho, v_ab, kRab, kR * kR, kF);
  // m xi / (rho rho) (4 mu mu / 2 mu) (v.r) / (r^2 + eta^2) F r
  const double expected = m * 5.0 / (rho * rho) * 2 * mu * (-0.02 * kR) / (kR * kR + 0.01 * kH * kH) * kF * kR;
  EXPECT_NEAR(acc.x(), expected, 1e-12 * std::abs(expected));
  EXPECT_GT(acc.x(), 0);  // the viscous force slows the approach
  // Harmonic mean: a very viscous and an inviscid particle exchange no viscous momentum.
  EXPECT_EQ(visc.acceleration(m, 1.0, rho, 0.0, rho, v_ab, kRab, kR * kR, kF).norm(), 0.0);
}

TEST(Terms, BoundaryForceMonaghan2003) {
  const BoundaryForceMonaghan2003 wall{0.25, kH, 0.75e-3};
  const Vec3 n(0, 1, 0);
  const double m = 1e-6;
  // Fluid particle at y = 0.5 h straight above the boundary particle: q = 0.5 < 2/3, x = 0.
  const Vec3 f = wall.acceleration(m, m, Vec3(0, 0.5 * kH, 0), n);
  EXPECT_NEAR(f.y(), 0.5 * 0.02 * 0.0625 / (0.5 * kH) * (2.0 / 3.0), 1e-12);
  EXPECT_EQ(f.x(), 0);
  // q = 1.5: Gamma = 0.02 c^2 / y * 0.5 (2 - q)^2; chi = 1 - x / db at x = db / 2.
  const Vec3 g = wall.acceleration(m, m, Vec3(0.375e-3, 1.5 * kH, 0), n);
  EXPECT_NEAR(g.y(), 0.5 * 0.02 * 0.0625 / (1.5 * kH) * 0.5 * 0.25 * 0.5, 1e-12);
  // Behind the wall or beyond 2h, or tangentially beyond one spacing: no force.
  EXPECT_EQ(wall.acceleration(m, m, Vec3(0, -0.1 * kH, 0), n).norm(), 0);
  EXPECT_EQ(wall.acceleration(m, m, Vec3(0, 2.1 * kH, 0), n).norm(), 0);
  EXPECT_EQ(wall.acceleration(m, m, Vec3(0.8e-3, 0.5 * kH, 0), n).norm(), 0);
}

TEST(Terms, CalibratedXiNearContinuumValue) {
  // The lattice-calibrated xi is within a few per cent of d + 2 = 5 and approaches it as the
  // kernel spans more particles.
  const double xi15 = calibrated_viscosity_xi(1.5, 0.01), xi3 = calibrated_viscosity_xi(3.0, 0.01);
  EXPECT_NEAR(xi15, 5.21, 0.01);
  EXPECT_LT(std::abs(xi3 - 5), std::abs(xi15 - 5));
}
