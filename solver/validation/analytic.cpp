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

TaylorCouetteStartUp::TaylorCouetteStartUp(double R1, double R2, double omega, double nu, int modes)
    : R1_(R1), R2_(R2), omega_(omega), nu_(nu) {
  // The roots a_n of phi(a, R2) = 0 lie about pi / (R2 - R1) apart: bracket them on a grid of a
  // twentieth of that and bisect each sign change to round-off.
  const double spacing = M_PI / (R2 - R1), step = spacing / 20;
  double lo = step, f_lo = phi(lo, R2);
  while (static_cast<int>(a_.size()) < modes) {
    const double hi = lo + step, f_hi = phi(hi, R2);
    if ((f_lo < 0) != (f_hi < 0)) {
      double a = lo, b = hi, fa = f_lo;
      for (int k = 0; k < 100; ++k) {
        const double m = 0.5 * (a + b), fm = phi(m, R2);
        if ((fa < 0) == (fm < 0)) a = m, fa = fm; else b = m;
      }
      a_.push_back(0.5 * (a + b));
    }
    lo = hi, f_lo = f_hi;
  }
  // The coefficients by Simpson's rule over [R1, R2], fine enough for the highest mode kept.
  const int n = 20 * modes;  // even: 20 intervals to each half-wave of the highest mode
  const double dr = (R2 - R1) / n;
  for (const double a : a_) {
    double num = 0, den = 0;
    for (int i = 0; i <= n; ++i) {
      const double r = R1 + i * dr, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      const double f = phi(a, r);
      num += w * r * taylor_couette_u_theta(r, R1, R2, omega) * f;
      den += w * r * f * f;
    }
    c_.push_back(-num / den);
  }
}

double TaylorCouetteStartUp::phi(double a, double r) const {
  return std::cyl_bessel_j(1.0, a * r) * std::cyl_neumann(1.0, a * R1_) -
         std::cyl_bessel_j(1.0, a * R1_) * std::cyl_neumann(1.0, a * r);
}

double TaylorCouetteStartUp::u_theta(double r, double t) const {
  double u = taylor_couette_u_theta(r, R1_, R2_, omega_);
  for (std::size_t k = 0; k < a_.size(); ++k) {
    const double decay = std::exp(-nu_ * a_[k] * a_[k] * t);
    if (decay < 1e-17) break;  // this mode and every higher one are below round-off
    u += c_[k] * phi(a_[k], r) * decay;
  }
  return u;
}

double annular_poiseuille_u_z(double r, double R1, double R2, double F, double nu) {
  return F / (4 * nu) *
         (R2 * R2 - r * r + (R2 * R2 - R1 * R1) * std::log(r / R2) / std::log(R2 / R1));
}

}  // namespace twinmix::validation
