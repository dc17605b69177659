// Cubic spline kernel in 3D (Monaghan & Lattanzio 1985), support 2h; the paper's W in eqs. (1)-(3).
#pragma once

#include <cmath>

namespace twinmix::sph {

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double h_m) : h_(h_m), sigma_(1.0 / (M_PI * h_m * h_m * h_m)) {}

  double h() const { return h_; }
  double support() const { return 2 * h_; }

  // W(r, h) = sigma {1 - 3/2 q^2 + 3/4 q^3 (q < 1); 1/4 (2 - q)^3 (q < 2)}, q = r / h
  double value(double r) const {
    const double q = r / h_;
    if (q < 1) return sigma_ * (1 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2) return sigma_ * 0.25 * (2 - q) * (2 - q) * (2 - q);
    return 0;
  }

  // F(r) = W'(r) / r, so that grad_a W_ab = r_ab F(|r_ab|); finite as r -> 0.
  double gradient_factor(double r) const {
    const double q = r / h_;
    const double scale = sigma_ / (h_ * h_);
    if (q < 1) return scale * (-3 + 2.25 * q);
    if (q < 2) return -scale * 0.75 * (2 - q) * (2 - q) / q;
    return 0;
  }

 private:
  double h_;
  double sigma_;
};

}  // namespace twinmix::sph
