#include "solver/geometry/sweep_distance.h"

#include <algorithm>
#include <cmath>

#include "solver/geometry/golden_section.h"

namespace twinmix::geometry {

double sweep_segment_distance(const BooyProfile& profile, const Vec2& q, double z_m,
                              const SweepSegment& seg, bool outside, double best_m) {
  if (!(seg.b_m > seg.a_m)) return best_m;
  const auto slice_gap = [&](double z_prime) {
    const double phi = seg.phase_at_a_rad + seg.twist_rad_m * (z_prime - seg.a_m);
    const double sd = profile.signed_distance(rotate(q, -phi));
    return std::max(0.0, outside ? sd : -sd);
  };
  const auto f = [&](double z_prime) { return std::hypot(slice_gap(z_prime), z_m - z_prime); };
  if (seg.twist_rad_m == 0) {
    const double dz = z_m < seg.a_m ? seg.a_m - z_m : (z_m > seg.b_m ? z_m - seg.b_m : 0.0);
    return std::min(best_m, std::hypot(slice_gap(seg.a_m), dz));
  }
  const double width = seg.b_m - seg.a_m;
  const int n = std::max(
      kSweepMinSamples,
      static_cast<int>(std::ceil(std::abs(seg.twist_rad_m) * width / kSweepSampleTurn_rad)));
  const double h = width / n;
  // Between samples f can dip at most lipschitz h / 2 below them: D moves at most |q| per radian.
  const double lipschitz = std::hypot(1.0, seg.twist_rad_m * q.norm());
  double best = best_m;
  // Refines the sampled local minimum at sample i within its two neighbouring intervals.
  const auto refine = [&](int i, double f_i) {
    if (f_i - lipschitz * h >= best) return;
    const double lo = seg.a_m + std::max(0, i - 1) * h, hi = seg.a_m + std::min(n, i + 1) * h;
    best = std::min(best, golden_section_minimum(f, lo, hi, kSweepGoldenSteps));
  };
  double previous = f(seg.a_m), current = f(seg.a_m + h);
  best = std::min({best, previous, current});
  if (previous <= current) refine(0, previous);
  for (int i = 1; i <= n; ++i) {
    const double next = i < n ? f(seg.a_m + (i + 1) * h) : current;
    best = std::min(best, next);
    if (current <= previous && current <= next) refine(i, current);
    previous = current, current = next;
  }
  return best;
}

double helical_signed_distance(const BooyProfile& profile, const Vec2& q, double twist_rad_m) {
  const double d0 = profile.signed_distance(q);
  if (d0 == 0 || twist_rad_m == 0) return d0;
  const bool outside = d0 > 0;
  const double w = std::abs(d0);
  const SweepSegment segment{-w, w, -twist_rad_m * w, twist_rad_m};
  const double d = sweep_segment_distance(profile, q, 0, segment, outside, w);
  return outside ? d : -d;
}

}  // namespace twinmix::geometry
