// The computational box: periodic along chosen axes, open (bounded by walls) along the others.
#pragma once

#include <array>
#include <cmath>

namespace twinmix::sph {

struct Domain {
  std::array<double, 3> lo{0, 0, 0};  // m
  std::array<double, 3> hi{0, 0, 0};  // m; used only along periodic axes
  std::array<bool, 3> periodic{false, false, false};

  double length(int axis) const { return hi[axis] - lo[axis]; }

  // Minimum-image component of a separation along one axis.
  double wrap_delta(int axis, double d) const {
    if (!periodic[axis]) return d;
    const double L = length(axis);
    return d - L * std::nearbyint(d / L);
  }

  // Maps a coordinate back into [lo, hi) along a periodic axis.
  double wrap_position(int axis, double x) const {
    if (!periodic[axis]) return x;
    const double L = length(axis);
    double w = x - L * std::floor((x - lo[axis]) / L);
    if (w >= hi[axis]) w -= L;  // guards the rounding case x - lo = L * (1 - eps)
    return w;
  }
};

// r_a - r_b along one axis as the minimum image, in double, without a branch or a library call
// (so that a loop over pairs vectorises): a neighbour's raw separation lies within 2h of 0 or of
// +-L, and 2h < L / 2 (the grid needs L >= 5h). A non-periodic axis has period 0, which leaves d
// as it is. Antisymmetric to the bit, as Domain::wrap_delta.
struct MinimumImage {
  double period[3], half[3];
  explicit MinimumImage(const Domain& d) {
    for (int a = 0; a < 3; ++a) period[a] = d.periodic[a] ? d.length(a) : 0, half[a] = period[a] / 2;
  }
  double operator()(int axis, double d) const {
    return d - period[axis] * (double(d > half[axis]) - double(d < -half[axis]));
  }
};

}  // namespace twinmix::sph
