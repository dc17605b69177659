// Golden-section search for the minimum of a function on a bracket that holds one minimum: the
// refinement step of the geometry's distance searches (measurements.cpp, sweep_distance.cpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace twinmix::geometry {

// `steps` shrinkings of [lo, hi] by 0.618 each; the smaller of f at the last two interior points.
template <class F>
double golden_section_minimum(const F& f, double lo, double hi, int steps) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double u1 = hi - ratio * (hi - lo), u2 = lo + ratio * (hi - lo);
  double f1 = f(u1), f2 = f(u2);
  for (int k = 0; k < steps; ++k) {
    if (f1 < f2) {
      hi = u2, u2 = u1, f2 = f1, u1 = hi - ratio * (hi - lo), f1 = f(u1);
    } else {
      lo = u1, u1 = u2, f1 = f2, u2 = lo + ratio * (hi - lo), f2 = f(u2);
    }
  }
  return std::min(f1, f2);
}

}  // namespace twinmix::geometry
