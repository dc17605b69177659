#include "solver/validation/analytic.h"

#include <cmath>

namespace twinmix::validation {
namespace {
constexpr int kSeriesTerms = 400;  // the e^{-n^2 ...} terms beyond are below 1e-12 for t > 1e-4 H^2/nu
}

double poiseuille_u(double y, double t, double H, double F, double nu) {
  double u = F / (2 * nu) * y * (H - y);
  for (int n = 0; n < kSeriesTerms; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * H * H / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(M_PI * y * k / H) *
         std::exp(-k * k * M_PI * M_PI * nu * t / (H * H));
  }
  return u;
}

double couette_u(double y, double t, double H, double U, double nu) {
  double u = U * y / H;
  for (int n = 1; n <= kSeriesTerms; ++n) {
    const double sign = n % 2 == 1 ? 1.0 : -1.0;
    u -= 2 * U * sign / (n * M_PI) * std::sin(n * M_PI * y / H) *
         std::exp(-double(n) * n * M_PI * M_PI * nu * t / (H * H));
  }
  return u;
}

double taylor_couette_u_theta(double r, double R1, double R2, double omega) {
  const double A = -omega * R1 * R1 / (R2 * R2 - R1 * R1);
  const double B = omega * R1 * R1 * R2 * R2 / (R2 * R2 - R1 * R1);
  return A * r + B / r;
}

double annular_poiseuille_u_z(double r, double R1, double R2, double F, double nu) {
  return F / (4 * nu) *
         (R2 * R2 - r * r + (R2 * R2 - R1 * R1) * std::log(r / R2) / std::log(R2 / R1));
}

}  // namespace twinmix::validation
