// Cubic spline kernel in 3D (Monaghan & Lattanzio 1985), support 2h; the paper's W in eqs. (1)-(3).
#pragma once

#include <cmath>

namespace twinmix::sph {

// The kernel's shape as free functions of plain numbers (T double, or float in the pair loops),
// branch-free (both pieces evaluated, one selected) so that a loop over neighbours vectorises.
// W(r, h) = sigma {1 - 3/2 q^2 + 3/4 q^3 (q < 1); 1/4 (2 - q)^3 (q < 2)}, q = r / h, sigma = 1 / (pi h^3)
template <class T>
T cubic_spline_value(T r, T h, T sigma) {
  const T q = r / h, two_q = T(2) - q;
  const T inner = sigma * (T(1) - T(1.5) * q * q + T(0.75) * q * q * q);
  const T outer = sigma * T(0.25) * two_q * two_q * two_q;
  return q < T(1) ? inner : (q < T(2) ? outer : T(0));
}
// F(r) = W'(r) / r, so that grad_a W_ab = r_ab F(|r_ab|); finite as r -> 0. scale = sigma / h^2.
template <class T>
T cubic_spline_gradient_factor(T r, T h, T scale) {
  const T q = r / h, two_q = T(2) - q;
  const T inner = scale * (T(-3) + T(2.25) * q);
  const T outer = -scale * T(0.75) * two_q * two_q / q;  // unused (and inf) where q = 0
  return q < T(1) ? inner : (q < T(2) ? outer : T(0));
}

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double h_m) : h_(h_m), sigma_(1.0 / (M_PI * h_m * h_m * h_m)) {}

  double h() const { return h_; }
  double support() const { return 2 * h_; }

  double value(double r) const { return cubic_spline_value(r, h_, sigma_); }
  double gradient_factor(double r) const { return cubic_spline_gradient_factor(r, h_, gradient_scale()); }
  double sigma() const { return sigma_; }
  double gradient_scale() const { return sigma_ / (h_ * h_); }

 private:
  double h_;
  double sigma_;
};

}  // namespace twinmix::sph
