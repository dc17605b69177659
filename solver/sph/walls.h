// The wall model of a run, a type chosen once per run (Constants::wall_model) and handed to the
// pair passes, which call its hooks: what the walls add to continuity (3) and momentum (6), and
// the per-step work they need before the momentum pass.
#pragma once

#include <utility>

#include "solver/sph/constants.h"
#include "solver/sph/neighbour_list.h"
#include "solver/sph/pair_loops.h"
#include "solver/sph/particles.h"
#include "solver/sph/stages.h"

namespace twinmix::sph {

// Adami, Hu & Adams (2012): three layers of dummy particles whose pressure, density and no-slip
// velocity are extrapolated from the fluid (eqs. 22-23, 27-28); in continuity and momentum they
// are pairs like fluid ones, with their mass at their density, m_w rho_w / rho0.
struct WallsAdami2012 {
  static constexpr bool kNeedsWallLists = true;  // the extrapolation sums over each wall's fluid
  static constexpr bool kDummyParticles = true;

  // eqs. (27)-(28) and (22)-(23) for every wall particle.
  static void prepare(Particles& ps, const NeighbourList& list, const Constants& k);
  static double dummy_mass(const Particles& ps, std::size_t b, const Constants& k) {
    return ps.mass[b] * ps.rho[b] / k.rho0_kg_m3;
  }
  // Momentum from a's wall neighbours: pressure and viscosity against the ghost velocity.
  static void momentum(const Particles& ps, std::size_t a, IndexSpan walls, const PairFields& f,
                       const MinimumImage& mi, const MomentumPairConstants& pc, const Constants& k,
                       PairBatch& batch, double acc[3]);
};

// The paper's single layer (Monaghan, Kos & Issa 2003): a repulsive force along the wall normal
// and no-slip through the viscous term with the wall's own velocity; not in continuity.
struct WallsMonaghan2003 {
  static constexpr bool kNeedsWallLists = false;
  static constexpr bool kDummyParticles = false;

  static void prepare(Particles&, const NeighbourList&, const Constants&) {}
  static double dummy_mass(const Particles& ps, std::size_t b, const Constants&) { return ps.mass[b]; }
  static void momentum(const Particles& ps, std::size_t a, IndexSpan walls, const PairFields& f,
                       const MinimumImage& mi, const MomentumPairConstants& pc, const Constants& k,
                       PairBatch& batch, double acc[3]);
};

// The particles whose PairFields a pass needs: all (dummy walls are pair partners) or the fluid.
template <class Walls>
std::size_t pair_particles(const Particles& ps) {
  return Walls::kDummyParticles ? ps.size() : ps.n_fluid;
}

// The sources of the fused loaders: positions, the given velocity arrays (entry b - v_offset),
// and the pair fields.
inline PairSource pair_source(const Particles& ps, const std::vector<double>& vx,
                              const std::vector<double>& vy, const std::vector<double>& vz,
                              std::size_t v_offset, const PairFields& f) {
  return {ps.x.data(), ps.y.data(), ps.z.data(), vx.data(), vy.data(), vz.data(), v_offset,
          ps.rho.data(), f.mass.data(), f.p_over_rho2.data(), f.inv_rho.data(),
          f.hydrostatic_scale.data()};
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
