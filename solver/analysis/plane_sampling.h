// Fields of the fluid on a plane z = const, sampled on a regular grid by SPH interpolation
// (Shepard-normalised, so that a point near a wall or a free surface is not biased low):
//   f(x) = sum_b f_b V_b W(x - x_b) / sum_b V_b W(x - x_b),   V_b = m_b / rho_b.
// The denominator (the kernel sum) is about 1 inside the fluid and falls to about 0.5 at its
// boundary; points below kFluidKernelSum are outside the fluid.
#pragma once

#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/kernel_cubic_spline.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

constexpr double kFluidKernelSum = 0.5;

// Cell-centred points (x0 + (i + 1/2) spacing, y0 + (j + 1/2) spacing, z), i fastest. Along an
// axis that the domain makes periodic the grid must span the box (x0 = lo, nx spacing = length).
struct PlaneGrid {
  double z_m = 0;
  double x0_m = 0, y0_m = 0;
  double spacing_m = 0;
  int nx = 0, ny = 0;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  double x(int i) const { return x0_m + (i + 0.5) * spacing_m; }
  double y(int j) const { return y0_m + (j + 0.5) * spacing_m; }
};

struct PlaneSample {
  std::vector<double> kernel_sum;           // sum_b V_b W, per point
  std::vector<std::vector<double>> fields;  // interpolated fields per point (NaN outside fluid)
};

// Interpolates the given per-particle fields (each of length ps.n_fluid; NaN values are left out
// of that field's sums) from the fluid particles of `ps` (x, y, z, mass, rho) onto the grid.
// Particles are visited serially in index order, so the result is reproducible.
PlaneSample sample_plane(const PlaneGrid& grid, const sph::Particles& ps, const sph::Domain& domain,
                         const sph::CubicSplineKernel& kernel,
                         const std::vector<const std::vector<double>*>& fields);

}  // namespace twinmix::analysis
