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
  const bool hydrostatic = diffusion && !k.hydrostatic_density_gradient_kg_m4.isZero();
  const FixedPointFrame frame(list.domain());
  // Walls move with their rigid velocity (not the ghost one of the viscous term); a dummy's
  // volume m_b / rho_b is m_w / rho0.
  place_records(ps, frame, n, fields);
  fill_records<Walls>(ps, k, 0, n, fields, [&](std::size_t i, PairRecord& r) {
    r.v[0] = float(ps.vx[i]), r.v[1] = float(ps.vy[i]), r.v[2] = float(ps.vz[i]);
    r.s[0] = float(1 / ps.rho[i]);
    r.s[1] = float(ps.rho[i] - k.rho0_kg_m3);
  });
  fields.hydrostatic_scale.resize(hydrostatic ? n : 0);
  if (hydrostatic) {
    for_each_in_owner_shares(ps.n_fluid, 0, n, [&](std::size_t i) {
      fields.hydrostatic_scale[i] = float(k.eos.hydrostatic_gradient_scale(ps.rho[i]));
    });
  }
  const RecordSource source = record_source(fields, frame);
  RecordSource fluid_source = source;  // the fluid neighbours: one mass for all, where it is so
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
    // Static shares, those of the records' fill and of the list's build (owner_shares.h): a
    // thread reads the records and lists it wrote. Each particle's sum is the same either way.
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      const PairRecord& ra = fields.records[a];
      const IndexSpan fluid = list.fluid_of(a);
      const float hs_a = hydrostatic ? fields.hydrostatic_scale[a] : 1.0f;
      double sum = continuity_pairs_from(fluid_source, ra, fluid.begin(), fluid.size(), half_dt,
                                         k.kernel, dc, hs_a, batch);
      if constexpr (Walls::kDummyParticles) {  // dummies take part in (D1) with their extrapolated density
        const IndexSpan walls = list.walls_of(a);
        sum += continuity_pairs_from(source, ra, walls.begin(), walls.size(), half_dt, k.kernel,
                                     dc, hs_a, batch);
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
