// Analytic solutions of the validation flows (velocity in m/s, positions in m, time in s).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace twinmix::validation {

// Plane Poiseuille flow between walls at y = 0 and y = H started from rest by a body force F
// along x (Morris, Fox & Zhu 1997, eq. 21).
double poiseuille_u(double y, double t, double H, double F, double nu);

// Plane Couette flow: the wall at y = H starts moving at U along x at t = 0 (Morris et al. 1997).
double couette_u(double y, double t, double H, double U, double nu);

// Steady Taylor-Couette flow, inner cylinder R1 at omega, outer R2 at rest: u_theta = A r + B / r.
double taylor_couette_u_theta(double r, double R1, double R2, double omega);

// Taylor-Couette start-up: the inner cylinder R1 starts turning at omega at t = 0, the outer R2
// at rest, the fluid at rest before. u_theta = u_steady(r) + sum_n c_n phi_n(r) exp(-nu a_n^2 t),
// phi_n(r) = J1(a_n r) Y1(a_n R1) - J1(a_n R1) Y1(a_n r), the a_n the roots of phi(R2) = 0, and
// c_n = -int r u_steady phi_n dr / int r phi_n^2 dr (the modes are orthogonal with weight r).
// Built once for the geometry (the roots and coefficients), then evaluated at any (r, t). With
// the default 80 modes the truncation is below round-off from t = 1e-3 (R2 - R1)^2 / nu on (the
// 80th mode's factor exp(-(80 pi)^2 1e-3) = e^-63); earlier than about 1e-4 it is not accurate.
class TaylorCouetteStartUp {
 public:
  TaylorCouetteStartUp(double R1, double R2, double omega, double nu, int modes = 80);
  double u_theta(double r, double t) const;

 private:
  double phi(double a, double r) const;
  double R1_, R2_, omega_, nu_;
  std::vector<double> a_, c_;
};

// Steady annular Poiseuille flow driven by a body force F along z between fixed-velocity cylinders:
// u_z = F / (4 nu) [R2^2 - r^2 + (R2^2 - R1^2) ln(r / R2) / ln(R2 / R1)].
double annular_poiseuille_u_z(double r, double R1, double R2, double F, double nu);

}  // namespace twinmix::validation
