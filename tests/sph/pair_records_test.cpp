// The pair loops' records (solver/sph/pair_records.h): fixed-point separations against the double
// minimum image, their exact antisymmetry, the open axes' range, and the transposed loads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/sph/domain.h"
#include "solver/sph/pair_records.h"

using namespace twinmix::sph;

namespace {

Domain extruder_like_box(double length_m) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {0, 0, length_m};
  d.periodic = {false, false, true};
  return d;
}

}  // namespace

// Pairs within 2 mm of each other anywhere in a 270 mm periodic box (the size), many
// across its ends: each component of the fixed-point separation equals the double minimum image
// to within a float rounding (2 ulp) plus one unit of the frame.
TEST(FixedPointFrame, SeparationIsTheMinimumImageToFloatAccuracy) {
  const Domain d = extruder_like_box(0.27);
  const FixedPointFrame frame(d);
  std::mt19937 g(7);
  std::uniform_real_distribution<double> where(-0.06, 0.06), along(0.0, 0.27), near(-2e-3, 2e-3);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const double a[3] = {where(g), where(g), k % 2 ? along(g) : 0.27 * (k % 4 == 2 ? 1e-4 : 0.9999)};
    double b[3] = {a[0] + near(g), a[1] + near(g), a[2] + near(g)};
    b[2] = d.wrap_position(2, b[2]);
    std::uint32_t qa[3], qb[3];
    ASSERT_TRUE(frame.place(a[0], a[1], a[2], qa));
    ASSERT_TRUE(frame.place(b[0], b[1], b[2], qb));
    for (int axis = 0; axis < 3; ++axis) {
      const double exact = d.wrap_delta(axis, a[axis] - b[axis]);
      const float got = FixedPointFrame::delta(qa[axis], qb[axis], frame.m_per_unit[axis]);
      const double unit = 1 / frame.units_per_m[axis];
      const double allowed = 3 * std::abs(exact) * 6e-8 + 1.01 * unit;
      worst = std::max(worst, std::abs(got - exact) / allowed);
      ASSERT_LE(std::abs(got - exact), allowed) << "axis " << axis << " pair " << k;
      // r_ab = -r_ba to the bit: the pair terms of a and b stay opposite.
      ASSERT_EQ(got, -FixedPointFrame::delta(qb[axis], qa[axis], frame.m_per_unit[axis]));
    }
  }
  EXPECT_GT(worst, 0.0);  // the bound is not vacuous: some rounding happened
}

// An open axis covers +-0.25 m around the domain's origin; beyond it (an escaped particle) and a
// non-finite position are refused, which the passes report as ParticlesSpreadTooFar.
TEST(FixedPointFrame, RefusesPositionsBeyondTheOpenAxesRange) {
  const FixedPointFrame frame(extruder_like_box(0.05));
  std::uint32_t q[3];
  EXPECT_TRUE(frame.place(0.249, -0.249, 0.01, q));
  EXPECT_FALSE(frame.place(0.251, 0, 0.01, q));
  EXPECT_FALSE(frame.place(0, -0.251, 0.01, q));
  EXPECT_FALSE(frame.place(std::nan(""), 0, 0.01, q));
  EXPECT_TRUE(frame.place(0, 0, 7.3, q));  // a periodic axis takes any position, as its image
}

// The transposed loads give each neighbour's record words, in order, for every count (the
// eight-at-a-time loads and their tail).
TEST(RecordLanes, HoldEachNeighboursRecordInOrder) {
  std::vector<PairRecord> records(100);
  for (std::uint32_t i = 0; i < records.size(); ++i) {
    records[i] = PairRecord{{i, 1000 + i, 2000 + i}, {float(i) + 0.25f, float(i) + 0.5f, float(i) + 0.75f}, {-float(i), 3.0f * i}};
  }
  RecordLanes lanes;
  for (std::size_t n = 0; n <= 37; ++n) {
    std::vector<std::uint32_t> nb(n);
    for (std::size_t s = 0; s < n; ++s) nb[s] = std::uint32_t((s * 37 + 11) % records.size());
    load_records(records.data(), nb.data(), n, lanes);
    for (std::size_t s = 0; s < n; ++s) {
      const PairRecord& r = records[nb[s]];
      ASSERT_EQ(lanes.qx[s], r.q[0]) << n << " " << s;
      ASSERT_EQ(lanes.qy[s], r.q[1]);
      ASSERT_EQ(lanes.qz[s], r.q[2]);
      ASSERT_EQ(lanes.vx[s], r.v[0]);
      ASSERT_EQ(lanes.vy[s], r.v[1]);
      ASSERT_EQ(lanes.vz[s], r.v[2]);
      ASSERT_EQ(lanes.s0[s], r.s[0]);
      ASSERT_EQ(lanes.s1[s], r.s[1]);
    }
  }
}
