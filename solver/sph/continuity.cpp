#include "solver/sph/stages.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {
namespace {

template <class Walls>
void density_rate_pass(const Particles& ps, const NeighbourList& list, const Constants& k,
                       double dt, std::vector<double>& drho) {
  drho.resize(ps.n_fluid);
  const MinimumImage mi(list.domain());
  const float half_dt = float(dt / 2);
#pragma omp parallel
  {
    PairBatch batch;
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      const IndexSpan fluid = list.fluid_of(a);
      load_separations(ps, a, fluid, mi, batch);
      load_velocity_differences(ps, a, fluid, ps.vx, ps.vy, ps.vz, 0, batch);
      load_field(ps.mass, 0, fluid, batch.m);
      double sum = continuity_pairs(batch, half_dt, k.kernel);
      if constexpr (Walls::kDummyParticles) {
        const IndexSpan walls = list.walls_of(a);
        load_separations(ps, a, walls, mi, batch);
        load_velocity_differences(ps, a, walls, ps.vx, ps.vy, ps.vz, 0, batch);  // rigid velocity
        for (std::size_t s = 0; s < walls.size(); ++s) batch.m[s] = float(Walls::dummy_mass(ps, walls[s], k));
        sum += continuity_pairs(batch, half_dt, k.kernel);
      }
      drho[a] = sum;
    }
  }
}

}  // namespace

// Continuity (3) with every pair taken at its mid-step separation r_ab - dt/2 v_ab (the
// velocities are the half-step ones), so that the density update is the midpoint rule.
void compute_density_rate(const Particles& ps, const NeighbourList& list, const Constants& k,
                          double dt, std::vector<double>& drho) {
  with_wall_model(k.wall_model, [&](auto walls) {
    density_rate_pass<decltype(walls)>(ps, list, k, dt, drho);
  });
}

}  // namespace twinmix::sph
