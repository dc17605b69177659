// FTLE (eqs. 9-14) on prescribed motions of a particle lattice.
#include "solver/analysis/ftle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "solver/analysis/displacement_tracker.h"
#include "tests/analysis/lattice.h"

using namespace twinmix;

namespace {

constexpr double kDp = 1e-3;
constexpr double kRadius = 2 * 1.5 * kDp;  // neighbours within 2h, h = 1.5 dp
constexpr double kRelTolerance = 0.01;     // the 1 %

using Motion = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;  // x(0) -> x(T), unwrapped

// Applies the motion to every particle: start positions as given, displacement X - x.
analysis::FtleField ftle_of(const test_lattice::Lattice& l, const Motion& motion, double T) {
  const sph::Particles& ps = l.particles;
  const std::size_t n = ps.size();
  std::vector<double> dx(n), dy(n), dz(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x(ps.x[i], ps.y[i], ps.z[i]);
    const Eigen::Vector3d d = motion(x) - x;
    dx[i] = d.x(), dy[i] = d.y(), dz[i] = d.z();
  }
  return analysis::ftle_field(ps, l.domain, dx, dy, dz, T, kRadius);
}

void expect_all_near(const std::vector<double>& sigma, double expected, double tolerance) {
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    ASSERT_NEAR(sigma[i], expected, tolerance) << "particle " << i;
  }
}

}  // namespace

TEST(Ftle, PureStrainGivesTheStrainRate) {
  // x' = e x, y' = -e y: X = (x e^{eT}, y e^{-eT}, z), sigma = e (both variants).
  const test_lattice::Lattice l = test_lattice::cube(10, kDp, {false, false, false}, 0.2);
  const double rate = 0.5, T = 2;
  const auto f = ftle_of(
      l,
      [&](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(x.x() * std::exp(rate * T), x.y() * std::exp(-rate * T), x.z());
      },
      T);
  expect_all_near(f.sigma, rate, kRelTolerance * rate);
  expect_all_near(f.sigma_eq11, rate, kRelTolerance * rate);
}

TEST(Ftle, SimpleShearGivesTheSingularValueAcrossPeriodicBoundaries) {
  // x' = g y along the periodic x axis: F = [[1, gT, 0], [0, 1, 0], [0, 0, 1]]. Its largest
  // singular value is gT/2 + sqrt(1 + (gT/2)^2), so sigma = asinh(gT/2) / T; its eigenvalues are
  // all 1, so eq. (11) gives 0 however strong the shear.
  const test_lattice::Lattice l = test_lattice::cube(10, kDp, {true, false, true});
  const double shear = 2, T = 1.5;
  const auto f = ftle_of(
      l,
      [&](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(x.x() + shear * T * x.y(), x.y(), x.z());  // up to 30 dp: many boxes
      },
      T);
  const double expected = std::asinh(shear * T / 2) / T;
  expect_all_near(f.sigma, expected, kRelTolerance * expected);
  expect_all_near(f.sigma_eq11, 0, 1e-9);
}

TEST(Ftle, RigidRotationGivesZero) {
  const test_lattice::Lattice l = test_lattice::cube(10, kDp, {false, false, false}, 0.2);
  const double omega = 1.3, T = 2;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(omega * T, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d centre(5 * kDp, 5 * kDp, 5 * kDp);
  const auto f = ftle_of(
      l, [&](const Eigen::Vector3d& x) { return centre + R * (x - centre); }, T);
  expect_all_near(f.sigma, 0, kRelTolerance * omega);
  expect_all_near(f.sigma_eq11, 0, kRelTolerance * omega);
}

TEST(Ftle, FitNeedsNeighboursInThreeDimensions) {
  analysis::DeformationFit planar;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d dx(std::cos(k), std::sin(k), 0);
    planar.add(dx, 2 * dx);
  }
  Eigen::Matrix3d F;
  EXPECT_FALSE(planar.solve(F));
}

TEST(DisplacementTracker, UnwrapsShearFlowThroughManyPeriodicCrossings) {
  // Shear flow u = (g y, 0, 0) in a box periodic in x: between outputs the fast layers cross
  // the box more than once; the tracker recovers the unwrapped displacement from the velocity.
  test_lattice::Lattice l = test_lattice::cube(10, kDp, {true, false, true});
  sph::Particles& ps = l.particles;
  const std::size_t n = ps.size();
  const double shear = 4, dt = 0.5;  // top layer moves 19 dp = 1.9 boxes per output
  const std::vector<double> x0 = ps.x;
  for (std::size_t i = 0; i < n; ++i) ps.vx[i] = shear * ps.y[i];
  analysis::DisplacementTracker tracker;
  tracker.reset(ps);
  const int outputs = 4;
  for (int k = 1; k <= outputs; ++k) {
    for (std::size_t i = 0; i < n; ++i)
      ps.x[i] = l.domain.wrap_position(0, x0[i] + ps.vx[i] * k * dt);
    tracker.advance(ps, l.domain, dt);
  }
  const double T = outputs * dt;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_NEAR(tracker.dx()[i], shear * ps.y[i] * T, 1e-12) << "particle " << i;
    ASSERT_EQ(tracker.dy()[i], 0);
  }
  sph::Particles start;
  start.x = tracker.start_x(), start.y = tracker.start_y(), start.z = tracker.start_z();
  const auto f =
      analysis::ftle_field(start, l.domain, tracker.dx(), tracker.dy(), tracker.dz(), T, kRadius);
  const double expected = std::asinh(shear * T / 2) / T;
  expect_all_near(f.sigma, expected, kRelTolerance * expected);
}
