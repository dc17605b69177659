#include <cmath>

#include "solver/sph/stages.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {
namespace {

template <class Walls>
void filter(Particles& ps, const NeighbourList& list, const Constants& k, std::vector<double>& scratch) {
  scratch.resize(ps.n_fluid);
  const double w0 = k.kernel.value(0);
  // Each neighbour's density referred to a's height in the hydrostatic field of the body force f:
  // rho_b + rho0 f . (x_a - x_b) / c^2 (the equation of state linearised at rho0).
  const Eigen::Vector3d hydrostatic = k.hydrostatic_density_gradient_kg_m4;
  const MinimumImage mi(list.domain());
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    double num = ps.mass[a] * w0, den = ps.mass[a] / ps.rho[a] * w0;
    auto pair = [&](std::size_t b) {
      const double dx = mi(0, ps.x[a] - ps.x[b]), dy = mi(1, ps.y[a] - ps.y[b]),
                   dz = mi(2, ps.z[a] - ps.z[b]), r2 = dx * dx + dy * dy + dz * dz;
      const double w = k.kernel.value(std::sqrt(r2));
      const double to_a = hydrostatic.x() * dx + hydrostatic.y() * dy + hydrostatic.z() * dz;
      if (b < ps.n_fluid) {
        const double vol = ps.mass[b] / ps.rho[b];
        num += ps.mass[b] * w + vol * to_a * w, den += vol * w;
      } else if constexpr (Walls::kDummyParticles) {  // the paper's single layer takes no part
        const double vol = ps.mass[b] / k.rho0_kg_m3;
        num += vol * ps.rho[b] * w + vol * to_a * w, den += vol * w;
      }
    };
    for (std::uint32_t b : list.fluid_of(a)) pair(b);
    for (std::uint32_t b : list.walls_of(a)) pair(b);
    scratch[a] = num / den;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < ps.n_fluid; ++a) ps.rho[a] = scratch[a];
}

}  // namespace

void filter_density_shepard(Particles& ps, const NeighbourList& list, const Constants& k,
                            std::vector<double>& scratch) {
  with_wall_model(k.wall_model, [&](auto walls) { filter<decltype(walls)>(ps, list, k, scratch); });
}

}  // namespace twinmix::sph
