#include "solver/sph/stages.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {
namespace {

// P / rho^2, 1 / rho and the pair mass of every particle that takes part, once per step instead
// of once per pair.
template <class Walls>
void prepare_pair_fields(const Particles& ps, const Constants& k, PairFields& f) {
  const std::size_t n = pair_particles<Walls>(ps);
  f.p_over_rho2.resize(n), f.inv_rho.resize(n), f.mass.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double inv_rho = 1 / ps.rho[i];
    f.inv_rho[i] = float(inv_rho);
    f.p_over_rho2[i] = float(ps.p[i] * inv_rho * inv_rho);
    f.mass[i] = float(ps.is_fluid(i) ? ps.mass[i] : Walls::dummy_mass(ps, i, k));
  }
}

template <class Walls>
void momentum_pass(Particles& ps, const NeighbourList& list, const Constants& k, Rates& out,
                   PairFields& fields) {
  Walls::prepare(ps, list, k);
  prepare_pair_fields<Walls>(ps, k, fields);
  out.resize(ps.n_fluid);
  const MinimumImage mi(list.domain());
  PairSource fluid = pair_source(ps, ps.vx, ps.vy, ps.vz, 0, fields);
  fluid.uniform_m = float(ps.uniform_fluid_mass());  // no mass load where the fluid's is one
  // 4 mu mu / (mu + mu) = 2 mu for a single fluid.
  const MomentumPairConstants pc{k.kernel, k.viscosity,
                                 float(k.viscosity.pair_factor(k.mu_pa_s, k.mu_pa_s))};
#pragma omp parallel
  {
    PairBatch batch;
    // Chunks taken in turn: where another load slows one core, static halves leave the other
    // waiting (13 % on 2 threads; 4 % dearer on a quiet machine, docs/performance.md). Each
    // particle's sum is the same either way.
#pragma omp for schedule(dynamic, 256)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      double acc[3] = {k.body_force_m_s2.x(), k.body_force_m_s2.y(), k.body_force_m_s2.z()};
      const double va[3] = {ps.vx[a], ps.vy[a], ps.vz[a]};
      const IndexSpan nb = list.fluid_of(a);
      momentum_pairs_from(fluid, a, va, nb.begin(), nb.size(), mi, fields.p_over_rho2[a],
                          fields.inv_rho[a], pc, batch, acc);
      Walls::momentum(ps, a, list.walls_of(a), fields, mi, pc, k, batch, acc);
      out.ax[a] = acc[0], out.ay[a] = acc[1], out.az[a] = acc[2];
    }
  }
}

}  // namespace

void compute_fluid_rates(Particles& ps, const NeighbourList& list, const Constants& k, Rates& out,
                         PairFields& scratch) {
  with_wall_model(k.wall_model, [&](auto walls) {
    momentum_pass<decltype(walls)>(ps, list, k, out, scratch);
  });
}

double stable_time_step(const Particles& ps, const Constants& k) {
  double rho_min = k.rho0_kg_m3, a2_max = 0;
#pragma omp parallel for schedule(static) reduction(min : rho_min) reduction(max : a2_max)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    rho_min = std::min(rho_min, ps.rho[i]);
    a2_max = std::max(a2_max, ps.ax[i] * ps.ax[i] + ps.ay[i] * ps.ay[i] + ps.az[i] * ps.az[i]);
  }
  const double dt_courant = courant_time_step_s(k, rho_min);
  const double a_max = std::sqrt(a2_max);
  const double dt_force = a_max > 0 ? k.force_cfl * std::sqrt(k.h_m / a_max) : dt_courant;
  return std::min(dt_courant, dt_force);
}

// eq. (7): dt = 0.5 h / (c + 2 xi mu / (h rho)); the factor 0.5 is time.cfl.
double courant_time_step_s(const Constants& k, double rho_min_kg_m3) {
  const double h = k.h_m;
  return k.cfl * h / (k.c_m_s + 2 * k.viscosity.xi * k.mu_pa_s / (h * rho_min_kg_m3));
}

}  // namespace twinmix::sph
