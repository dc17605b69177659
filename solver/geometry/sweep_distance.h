// Distance to a solid swept along z: its cross-section at height z' is the Booy profile turned by
// phi(z'). The nearest point of the solid lies in some plane z', so (exactly)
//   d(p) = min over z' of sqrt(D(z')^2 + (z - z')^2),
// with D(z') the distance from (x, y) to the slice at z' (or, from inside, to its complement).
// A screw's phi is linear in z', a kneading disc's constant; both are handled here.
#pragma once

#include <cmath>

#include "solver/geometry/booy_profile.h"

namespace twinmix::geometry {

// One stretch of z' on which phi(z') = phase_at_a + twist (z' - a) (twist 0 for a disc).
struct SweepSegment {
  double a_m = 0, b_m = 0;
  double phase_at_a_rad = 0;
  double twist_rad_m = 0;
};

// The minimum over a segment is found by sampling f at least every kSweepSampleTurn_rad of turn
// (and kSweepMinSamples times), then refining every sampled local minimum by golden section. The
// features of D (a tip passing, a flank) span several degrees of turn, so no minimum falls
// between samples; tests/geometry check the result against brute-force sampling of the surface.
constexpr double kSweepSampleTurn_rad = 2 * M_PI / 180;
constexpr int kSweepMinSamples = 8;
constexpr int kSweepGoldenSteps = 32;  // shrinks a bracket by 0.618^32 = 2e-7

double sweep_segment_distance(const BooyProfile& profile, const Vec2& q, double z_m,
                              const SweepSegment& segment, bool outside, double best_m);

}  // namespace twinmix::geometry

namespace twinmix::geometry {

// Signed distance from (q, z = 0) to the infinite sweep of the profile with the given twist
// (phase 0 at z = 0; a prism when twist is 0), negative inside.
double helical_signed_distance(const BooyProfile& profile, const Vec2& q, double twist_rad_m);

}  // namespace twinmix::geometry
