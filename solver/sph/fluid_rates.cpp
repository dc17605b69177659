#include "solver/sph/stages.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {
namespace {

// The momentum records of particles [first, last): the velocity of the viscous term (a wall's,
// its ghost velocity, Adami, is Walls::prepare's), P / rho^2 and 1 / rho, once per step instead
// of once per pair.
template <class Walls>
void fill_momentum_records(const Particles& ps, const Constants& k, std::size_t first,
                           std::size_t last, PairFields& f) {
  fill_records<Walls>(ps, k, first, last, f, [&](std::size_t i, PairRecord& r) {
    if (ps.is_fluid(i)) r.v[0] = float(ps.vx[i]), r.v[1] = float(ps.vy[i]), r.v[2] = float(ps.vz[i]);
    const double inv_rho = 1 / ps.rho[i];
    r.s[0] = float(ps.p[i] * inv_rho * inv_rho);
    r.s[1] = float(inv_rho);
  });
}

// store(a, acc) takes each fluid particle's acceleration as soon as it is summed.
template <class Walls, class Store>
void momentum_pass(Particles& ps, const NeighbourList& list, const Constants& k,
                   const WallKinematics& walls, PairFields& fields, Store&& store) {
  const FixedPointFrame frame(list.domain());
  const std::size_t n = pair_particles<Walls>(ps);
  place_records(ps, frame, n, fields);
  fill_momentum_records<Walls>(ps, k, 0, ps.n_fluid, fields);
  const RecordSource all = record_source(fields, frame);
  Walls::prepare(ps, list, k, walls, all, fields);           // the walls' fields from the fluid's
  fill_momentum_records<Walls>(ps, k, ps.n_fluid, n, fields);  // then the walls' records
  const MinimumImage mi(list.domain());
  RecordSource fluid = all;
  fluid.uniform_m = float(ps.uniform_fluid_mass());  // no mass load where the fluid's is one
  // 4 mu mu / (mu + mu) = 2 mu for a single fluid.
  const MomentumPairConstants pc{k.kernel, k.viscosity,
                                 float(k.viscosity.pair_factor(k.mu_pa_s, k.mu_pa_s))};
#pragma omp parallel
  {
    PairBatch batch;
    // Static shares, those of the records' fill and of the list's build (owner_shares.h): a
    // thread reads the records and lists it wrote. Each particle's sum is the same either way.
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < ps.n_fluid; ++a) {
      double acc[3] = {k.body_force_m_s2.x(), k.body_force_m_s2.y(), k.body_force_m_s2.z()};
      const IndexSpan nb = list.fluid_of(a);
      momentum_pairs_from(fluid, fields.records[a], nb.begin(), nb.size(), pc, batch, acc);
      Walls::momentum(ps, a, list.walls_of(a), fields, all, mi, pc, k, batch, acc);
      store(a, acc);
    }
  }
}

}  // namespace

void compute_fluid_rates(Particles& ps, const NeighbourList& list, const Constants& k,
                         const WallKinematics& walls, Rates& out, PairFields& scratch) {
  out.resize(ps.n_fluid);
  with_wall_model(k.wall_model, [&](auto model) {
    momentum_pass<decltype(model)>(ps, list, k, walls, scratch, [&](std::size_t a, const double acc[3]) {
      out.ax[a] = acc[0], out.ay[a] = acc[1], out.az[a] = acc[2];
    });
  });
}

// Safe in place: the pass reads every other particle's velocity from its records, made before
// the loop, and a's own before a's store.
void compute_fluid_rates_and_correct(Particles& ps, const NeighbourList& list, const Constants& k,
                                     const WallKinematics& walls, double half_dt, PairFields& scratch) {
  with_wall_model(k.wall_model, [&](auto model) {
    momentum_pass<decltype(model)>(ps, list, k, walls, scratch, [&](std::size_t a, const double acc[3]) {
      if (half_dt > 0) {
        ps.vx[a] += half_dt * (acc[0] - ps.ax[a]);
        ps.vy[a] += half_dt * (acc[1] - ps.ay[a]);
        ps.vz[a] += half_dt * (acc[2] - ps.az[a]);
      }
      ps.ax[a] = acc[0], ps.ay[a] = acc[1], ps.az[a] = acc[2];
    });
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
