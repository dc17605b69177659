#include "solver/analysis/ftle.h"

#include <cmath>
#include <limits>

#include "solver/sph/neighbour_grid.h"

namespace twinmix::analysis {
namespace {

// The fit needs at least this many neighbours and initial separations that spread in all three
// directions: smallest over largest eigenvalue of sum dx dx^T at least kMinSpread.
constexpr int kMinNeighbours = 3;
constexpr double kMinSpread = 1e-3;

}  // namespace

bool DeformationFit::solve(Eigen::Matrix3d& F) const {
  if (n_ < kMinNeighbours) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread;
  spread.computeDirect(xx_, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = spread.eigenvalues();  // ascending
  if (!(ev(0) > kMinSpread * ev(2))) return false;
  // F xx = Xx, xx symmetric: F^T = xx^-1 Xx^T.
  F = xx_.ldlt().solve(Xx_.transpose()).transpose();
  return F.allFinite();
}

double ftle_singular_value(const Eigen::Matrix3d& F, double window_s) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(F);
  return std::log(svd.singularValues()(0)) / window_s;
}

double ftle_eigenvalue(const Eigen::Matrix3d& F, double window_s) {
  const Eigen::EigenSolver<Eigen::Matrix3d> eig(F, false);
  return std::log(eig.eigenvalues().cwiseAbs().maxCoeff()) / window_s;
}

FtleField ftle_field(const sph::Particles& start, const sph::Domain& domain,
                     const std::vector<double>& dx, const std::vector<double>& dy,
                     const std::vector<double>& dz, double window_s, double radius_m) {
  const std::size_t n = start.size();
  sph::NeighbourGrid grid;
  grid.build(start, domain, radius_m);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  FtleField out{std::vector<double>(n, kNaN), std::vector<double>(n, kNaN)};
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t a = 0; a < n; ++a) {
    DeformationFit fit;
    const Eigen::Vector3d da(dx[a], dy[a], dz[a]);
    grid.for_each_neighbour(start, a, [&](std::size_t b, double rx, double ry, double rz, double) {
      const Eigen::Vector3d sep(-rx, -ry, -rz);  // x_b - x_a at the window start
      fit.add(sep, sep + Eigen::Vector3d(dx[b], dy[b], dz[b]) - da);  // eq. (13)
    });
    Eigen::Matrix3d F;
    if (!fit.solve(F)) continue;
    out.sigma[a] = ftle_singular_value(F, window_s);
    out.sigma_eq11[a] = ftle_eigenvalue(F, window_s);
  }
  return out;
}

}  // namespace twinmix::analysis
