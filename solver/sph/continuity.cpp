#include "solver/sph/stages.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {
namespace {

template <class Walls>
void density_rate_pass(const Particles& ps, const NeighbourList& list, const Constants& k,
                       double dt, std::vector<double>& drho, PairFields& fields) {
  drho.resize(ps.n_fluid);
  const std::size_t n = pair_particles<Walls>(ps);
  const bool diffusion = k.density_diffusion.on();
  fields.mass.resize(n), fields.inv_rho.resize(n), fields.hydrostatic_scale.resize(n);
  const bool hydrostatic = diffusion && !k.hydrostatic_density_gradient_kg_m4.isZero();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    fields.mass[i] = float(ps.is_fluid(i) ? ps.mass[i] : Walls::dummy_mass(ps, i, k));
    fields.inv_rho[i] = float(1 / ps.rho[i]);  // a dummy's volume m_b / rho_b is m_w / rho0
    fields.hydrostatic_scale[i] = hydrostatic ? float(k.eos.hydrostatic_gradient_scale(ps.rho[i])) : 1.0f;
  }
  const MinimumImage mi(list.domain());
  // Walls move with their rigid velocity (not the ghost one of the viscous term).
  const PairSource source = pair_source(ps, ps.vx, ps.vy, ps.vz, 0, fields);
  PairSource fluid_source = source;  // the fluid neighbours: one mass for all, where it is so
  fluid_source.uniform_m = float(ps.uniform_fluid_mass());
  const float half_dt = float(dt / 2);
  DiffusionPairConstants dc;
  if (diffusion) {
    dc.pair_factor = float(k.density_diffusion.pair_factor(k.h_m, k.c_m_s));
    for (int d = 0; d < 3; ++d) dc.hydrostatic[d] = float(k.hydrostatic_density_gradient_kg_m4[d]);
  }
#pragma omp parallel
  {
    PairBatch batch;
    // Chunks taken in turn: where another load slows one core, static halves leave the other
    // waiting (13 % on 2 threads; 4 % dearer on a quiet machine, docs/performance.md). Each
    // particle's sum is the same either way.
#pragma omp for schedule(dynamic, 256)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      const double va[3] = {ps.vx[a], ps.vy[a], ps.vz[a]};
      const IndexSpan fluid = list.fluid_of(a);
      const float hs_a = fields.hydrostatic_scale[a];
      double sum = continuity_pairs_from(fluid_source, a, va, fluid.begin(), fluid.size(), mi, half_dt,
                                         k.kernel, dc, hs_a, batch);
      if constexpr (Walls::kDummyParticles) {  // dummies take part in (D1) with their extrapolated density
        const IndexSpan walls = list.walls_of(a);
        sum += continuity_pairs_from(source, a, va, walls.begin(), walls.size(), mi, half_dt,
                                     k.kernel, dc, hs_a, batch);
      }
      drho[a] = sum;
    }
  }
}

}  // namespace

// Continuity (3), with the density diffusion (D1) where delta > 0, with every pair taken at its
// mid-step separation r_ab - dt/2 v_ab (the velocities are the half-step ones), so that the
// density update is the midpoint rule.
void compute_density_rate(const Particles& ps, const NeighbourList& list, const Constants& k,
                          double dt, std::vector<double>& drho, PairFields& scratch) {
  with_wall_model(k.wall_model, [&](auto walls) {
    density_rate_pass<decltype(walls)>(ps, list, k, dt, drho, scratch);
  });
}

}  // namespace twinmix::sph
