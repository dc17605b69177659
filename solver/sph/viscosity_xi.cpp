#include "solver/sph/viscosity_xi.h"

#include <cmath>

#include "solver/sph/kernel_cubic_spline.h"

namespace twinmix::sph {

double calibrated_viscosity_xi(double h_over_dp, double eta2_over_h2) {
  constexpr double kContinuumXi = 5;  // d + 2 in three dimensions
  const CubicSplineKernel kernel(h_over_dp);  // lengths in units of dp
  const int reach = static_cast<int>(std::ceil(kernel.support()));
  const double eta2 = eta2_over_h2 * h_over_dp * h_over_dp;
  // The term with xi = 1 applied to u = (y^2, 0, 0) at the origin, over unit-volume particles:
  // sum_b 2 (v_ab . r_ab) / (r^2 + eta^2) F r_ab,x with v_ab . r_ab = x_b y_b^2 and r_ab,x = -x_b.
  double sum = 0;
  for (int i = -reach; i <= reach; ++i) {
    for (int j = -reach; j <= reach; ++j) {
      for (int k = -reach; k <= reach; ++k) {
        const double r2 = double(i) * i + double(j) * j + double(k) * k;
        if (r2 == 0) continue;
        const double F = kernel.gradient_factor(std::sqrt(r2));
        sum += -2.0 * i * i * j * j * F / (r2 + eta2);
      }
    }
  }
  // The exact viscous acceleration is nu lap u = 2 nu: xi sum = 2 gives the true viscosity.
  return sum > 0 ? 2.0 / sum : kContinuumXi;
}

}  // namespace twinmix::sph
