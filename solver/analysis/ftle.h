// Finite-time Lyapunov exponents from particle trajectories (the paper's section 2.3).
// The deformation gradient F over a window T is fitted by least squares over the neighbours of
// each particle (eqs. 12-14, with F = A T); the FTLE is then
//   standard (Shadden, Lekien & Marsden 2005): sigma = ln(largest singular value of F) / T,
//   the paper's eq. (11):                      sigma = ln(lambda_max T) / T = ln(max |eig F|) / T.
// They agree for pure strain and rigid rotation and disagree for shear (docs/analysis.md).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

// Eq. (14): minimises sum_b |dX_b - F dx_b|^2, so F = (sum dX dx^T)(sum dx dx^T)^-1.
class DeformationFit {
 public:
  void add(const Eigen::Vector3d& dx, const Eigen::Vector3d& dX) {
    xx_.noalias() += dx * dx.transpose();
    Xx_.noalias() += dX * dx.transpose();
    ++n_;
  }
  // False when the initial separations do not span three dimensions well enough for the fit.
  bool solve(Eigen::Matrix3d& F) const;

 private:
  Eigen::Matrix3d xx_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d Xx_ = Eigen::Matrix3d::Zero();
  int n_ = 0;
};

// Eq. (9) with the standard estimate: ln(largest singular value of F) / T.
double ftle_singular_value(const Eigen::Matrix3d& F, double window_s);

// Eq. (11): ln(lambda_max T) / T, lambda_max = largest |eigenvalue| of A = F / T.
double ftle_eigenvalue(const Eigen::Matrix3d& F, double window_s);

// The FTLE of each particle, 1/s, NaN where the fit fails.
struct FtleField {
  std::vector<double> sigma;       // singular value (the standard FTLE)
  std::vector<double> sigma_eq11;  // the paper's eq. (11)
};

// FTLE of every particle of `start` (positions at the window start, wrapped into the box) given
// the unwrapped displacement of each over the window. The neighbours are those within radius_m at
// the window start (minimum image), and dX_ab = dx_ab + d_b - d_a.
FtleField ftle_field(const sph::Particles& start, const sph::Domain& domain,
                     const std::vector<double>& dx, const std::vector<double>& dy,
                     const std::vector<double>& dz, double window_s, double radius_m);

}  // namespace twinmix::analysis
