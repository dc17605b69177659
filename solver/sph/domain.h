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

}  // namespace twinmix::sph
