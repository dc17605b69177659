// Analytic solutions of the validation flows (velocity in m/s, positions in m, time in s).
#pragma once

#include <Eigen/Dense>

namespace twinmix::validation {

// Plane Poiseuille flow between walls at y = 0 and y = H started from rest by a body force F
// along x (Morris, Fox & Zhu 1997, eq. 21).
double poiseuille_u(double y, double t, double H, double F, double nu);

// Plane Couette flow: the wall at y = H starts moving at U along x at t = 0 (Morris et al. 1997).
double couette_u(double y, double t, double H, double U, double nu);

// Steady Taylor-Couette flow, inner cylinder R1 at omega, outer R2 at rest: u_theta = A r + B / r.
double taylor_couette_u_theta(double r, double R1, double R2, double omega);

// Steady annular Poiseuille flow driven by a body force F along z between fixed-velocity cylinders:
// u_z = F / (4 nu) [R2^2 - r^2 + (R2^2 - R1^2) ln(r / R2) / ln(R2 / R1)].
double annular_poiseuille_u_z(double r, double R1, double R2, double F, double nu);

}  // namespace twinmix::validation
