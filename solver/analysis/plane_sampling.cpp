#include "solver/analysis/plane_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmix::analysis {
namespace {

struct Column {
  int index;      // grid index along the axis
  double offset;  // grid coordinate minus particle coordinate (minimum image), m
};

// The grid columns along one axis whose centres may lie within the support of a particle at
// `at`; along a periodic axis (the grid then spans the box) indices wrap and offsets are minimum
// images, each column listed once.
std::vector<Column> columns(double origin, int n, double at, int axis, const PlaneGrid& grid,
                            const sph::Domain& domain, double support) {
  const double s = grid.spacing_m;
  const int lo = int(std::floor((at - support - origin) / s));
  const int hi = int(std::ceil((at + support - origin) / s));
  std::vector<Column> out;
  const bool periodic = domain.periodic[axis];
  const int count = periodic ? std::min(hi - lo + 1, n) : hi - lo + 1;
  for (int k = lo; k < lo + count; ++k) {
    int index = k;
    if (periodic) index = ((k % n) + n) % n;
    if (index < 0 || index >= n) continue;
    const double offset = domain.wrap_delta(axis, origin + (index + 0.5) * s - at);
    out.push_back({index, offset});
  }
  return out;
}

}  // namespace

PlaneSample sample_plane(const PlaneGrid& grid, const sph::Particles& ps, const sph::Domain& domain,
                         const sph::CubicSplineKernel& kernel,
                         const std::vector<const std::vector<double>*>& fields) {
  const std::size_t np = grid.size(), nf = fields.size();
  const double support = kernel.support();
  std::vector<double> weight(np, 0.0);
  std::vector<std::vector<double>> sum(nf, std::vector<double>(np, 0.0));
  std::vector<std::vector<double>> field_weight(nf, std::vector<double>(np, 0.0));
  for (std::size_t b = 0; b < ps.n_fluid; ++b) {
    const double dz = domain.wrap_delta(2, ps.z[b] - grid.z_m);
    if (std::abs(dz) >= support) continue;
    const double volume = ps.mass[b] / ps.rho[b];
    const std::vector<Column> cols_x =
        columns(grid.x0_m, grid.nx, ps.x[b], 0, grid, domain, support);
    const std::vector<Column> cols_y =
        columns(grid.y0_m, grid.ny, ps.y[b], 1, grid, domain, support);
    for (const Column& cy : cols_y) {
      for (const Column& cx : cols_x) {
        const double r = std::sqrt(cx.offset * cx.offset + cy.offset * cy.offset + dz * dz);
        if (r >= support) continue;
        const double w = volume * kernel.value(r);
        const std::size_t p = static_cast<std::size_t>(cy.index) * grid.nx + cx.index;
        weight[p] += w;
        for (std::size_t f = 0; f < nf; ++f) {
          const double v = (*fields[f])[b];
          if (std::isnan(v)) continue;
          sum[f][p] += w * v;
          field_weight[f][p] += w;
        }
      }
    }
  }
  PlaneSample out{weight, std::vector<std::vector<double>>(nf, std::vector<double>(np))};
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t f = 0; f < nf; ++f) {
    for (std::size_t p = 0; p < np; ++p) {
      const bool inside = weight[p] >= kFluidKernelSum && field_weight[f][p] > 0;
      out.fields[f][p] = inside ? sum[f][p] / field_weight[f][p] : kNaN;
    }
  }
  return out;
}

}  // namespace twinmix::analysis
