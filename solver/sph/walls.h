// The wall model of a run, a type chosen once per run (Constants::wall_model) and handed to the
// pair passes, which call its hooks: what the walls add to continuity (3) and momentum (6), and
// the per-step work they need before the momentum pass.
#pragma once

#include <algorithm>
#include <atomic>
#include <utility>

#include "solver/sph/constants.h"
#include "solver/sph/neighbour_list.h"
#include "solver/sph/owner_shares.h"
#include "solver/sph/pair_loops.h"
#include "solver/sph/particles.h"
#include "solver/sph/stages.h"
#include "solver/sph/wall_kinematics.h"

namespace twinmix::sph {

// Adami, Hu & Adams (2012): three layers of dummy particles whose pressure, density and no-slip
// velocity are extrapolated from the fluid (eqs. 22-23, 27-28); in continuity and momentum they
// are pairs like fluid ones, with their mass at their density, m_w rho_w / rho0.
struct WallsAdami2012 {
  static constexpr bool kNeedsWallLists = true;  // the extrapolation sums over each wall's fluid
  static constexpr bool kDummyParticles = true;

  // eqs. (27)-(28) for every wall particle's pressure and density, from the fluid's momentum
  // records (fluid_records: the walls' positions placed too) and the walls' accelerations; its
  // no-slip ghost velocity, eqs. (22)-(23), into its record in f (the momentum pass's, whose
  // viscous term alone reads it).
  static void prepare(Particles& ps, const NeighbourList& list, const Constants& k,
                      const WallKinematics& walls, const RecordSource& fluid_records, PairFields& f);
  static double dummy_mass(const Particles& ps, std::size_t b, const Constants& k) {
    return ps.mass[b] * ps.rho[b] / k.rho0_kg_m3;
  }
  // Momentum from a's wall neighbours: pressure and viscosity against the ghost velocity.
  static void momentum(const Particles& ps, std::size_t a, IndexSpan walls, const PairFields& f,
                       const RecordSource& src, const MinimumImage& mi,
                       const MomentumPairConstants& pc, const Constants& k, PairBatch& batch,
                       double acc[3]);
};

// The paper's single layer (Monaghan, Kos & Issa 2003): a repulsive force along the wall normal
// and no-slip through the viscous term with the wall's own velocity; not in continuity.
struct WallsMonaghan2003 {
  static constexpr bool kNeedsWallLists = false;
  static constexpr bool kDummyParticles = false;

  static void prepare(Particles&, const NeighbourList&, const Constants&, const WallKinematics&,
                      const RecordSource&, PairFields&) {}
  static double dummy_mass(const Particles& ps, std::size_t b, const Constants&) { return ps.mass[b]; }
  static void momentum(const Particles& ps, std::size_t a, IndexSpan walls, const PairFields& f,
                       const RecordSource& src, const MinimumImage& mi,
                       const MomentumPairConstants& pc, const Constants& k, PairBatch& batch,
                       double acc[3]);
};

// The particles whose PairFields a pass needs: all (dummy walls are pair partners) or the fluid.
template <class Walls>
std::size_t pair_particles(const Particles& ps) {
  return Walls::kDummyParticles ? ps.size() : ps.n_fluid;
}

// The records' source of a pass over its prepared fields.
inline RecordSource record_source(const PairFields& f, const FixedPointFrame& frame) {
  return {f.records.data(), f.mass.data(), f.mass_from, f.hydrostatic_scale.data(), 0, frame.m_per_unit};
}

// Sizes f's records for particles [0, n) and puts their positions in `frame` into them, in
// parallel; sets f.mass_from (the masses are kept from particle mass_from on: the walls' only,
// where every fluid particle has one mass, which the records' source then carries). Throws
// ParticlesSpreadTooFar where a position lies beyond the frame.
inline void place_records(const Particles& ps, const FixedPointFrame& frame, std::size_t n, PairFields& f) {
  f.mass_from = ps.uniform_fluid_mass() > 0 ? std::min(ps.n_fluid, n) : 0;
  f.records.resize(n), f.mass.resize(n - f.mass_from);
  std::atomic<bool> beyond{false};
  for_each_in_owner_shares(ps.n_fluid, 0, n, [&](std::size_t i) {
    if (!frame.place(ps.x[i], ps.y[i], ps.z[i], f.records[i].q)) beyond.store(true, std::memory_order_relaxed);
  });
  if (beyond.load()) throw_beyond_frame();
}

// Fills the records of particles [first, last) (placed) in parallel: the velocity and the two
// fields from fill(i, record), the mass of the wall model.
template <class Walls, class Fill>
void fill_records(const Particles& ps, const Constants& k, std::size_t first, std::size_t last,
                  PairFields& f, Fill&& fill) {
  for_each_in_owner_shares(ps.n_fluid, first, last, [&](std::size_t i) {
    fill(i, f.records[i]);
    if (i >= f.mass_from) f.mass[i - f.mass_from] = float(ps.is_fluid(i) ? ps.mass[i] : Walls::dummy_mass(ps, i, k));
  });
}

// Calls f(walls) with the wall model of the run as a value of its type.
template <class F>
decltype(auto) with_wall_model(WallModel model, F&& f) {
  if (model == WallModel::Adami2012) return std::forward<F>(f)(WallsAdami2012{});
  return std::forward<F>(f)(WallsMonaghan2003{});
}

// The loaders of pair_loops.h on the particle state.
inline void load_separations(const Particles& ps, std::size_t a, IndexSpan nb, const MinimumImage& mi,
                             PairBatch& batch) {
  load_separations(ps.x.data(), ps.y.data(), ps.z.data(), a, nb.begin(), nb.size(), mi, batch);
}
// batch.dv = v_a - v_b with v_b from (vx, vy, vz)[b - offset].
inline void load_velocity_differences(const Particles& ps, std::size_t a, IndexSpan nb,
                                      const std::vector<double>& vx, const std::vector<double>& vy,
                                      const std::vector<double>& vz, std::size_t offset,
                                      PairBatch& batch) {
  const double va[3] = {ps.vx[a], ps.vy[a], ps.vz[a]};
  load_differences(vx.data(), vy.data(), vz.data(), offset, va, nb.begin(), nb.size(),
                   batch.dvx.data(), batch.dvy.data(), batch.dvz.data());
}
template <class T>
void load_field(const std::vector<T>& field, std::size_t offset, IndexSpan nb, std::vector<float>& out) {
  load_field(field.data(), offset, nb.begin(), nb.size(), out.data());
}

}  // namespace twinmix::sph
