#include <Eigen/Dense>

#include "solver/sph/wall_depth.h"
#include "solver/sph/walls.h"

namespace twinmix::sph {

void WallsAdami2012::prepare(Particles& ps, const NeighbourList& list, const Constants& k,
                             const WallKinematics& walls, const RecordSource& fluid_records,
                             PairFields& f) {
  const std::size_t nw = ps.n_wall();
  const Eigen::Vector3d g = k.body_force_m_s2;
#pragma omp parallel
  {
    PairBatch batch;
    // Static shares of the walls, those of the wall blocks of the list (owner_shares.h). Each
    // particle's sum is the same either way.
#pragma omp for schedule(static)
    for (std::size_t w = 0; w < nw; ++w) {
      const std::size_t i = ps.n_fluid + w;
      const IndexSpan nb = list.fluid_of(i);
      const WallSums sum = wall_extrapolation_pairs_from(fluid_records, fluid_records.records[i].q,
                                                         nb.begin(), nb.size(), k.kernel, batch);
      const Eigen::Vector3d v_s = walls.surface_velocity(ps, w);
      float* ghost = f.records[i].v;
      if (sum.w <= 0) {  // no fluid near: a neutral wall particle
        ps.p[i] = 0;
        ps.rho[i] = k.rho0_kg_m3;
        ghost[0] = float(v_s.x()), ghost[1] = float(v_s.y()), ghost[2] = float(v_s.z());
        continue;
      }
      const Eigen::Vector3d a_w = walls.acceleration(ps, w);
      const Eigen::Vector3d rho_r_w(sum.rho_r_w[0], sum.rho_r_w[1], sum.rho_r_w[2]);  // r_wf = r_w - r_f
      ps.p[i] = (sum.pw + (g - a_w).dot(rho_r_w)) / sum.w;  // eq. (27)
      ps.rho[i] = k.eos.density(ps.p[i]);                   // eq. (28)
      // eq. (22)-(23): ghost velocity 2 v_surface - u_extrapolated, so that the velocity
      // interpolated across the surface is the surface's own.
      ghost[0] = float(2 * v_s.x() - sum.v_w[0] / sum.w);
      ghost[1] = float(2 * v_s.y() - sum.v_w[1] / sum.w);
      ghost[2] = float(2 * v_s.z() - sum.v_w[2] / sum.w);
    }
  }
}

void WallsAdami2012::momentum(const Particles& ps, std::size_t a, IndexSpan walls,
                              const PairFields& f, const RecordSource& src, const MinimumImage& mi,
                              const MomentumPairConstants& pc, const Constants& k, PairBatch& batch,
                              double acc[3]) {
  double chi_pa = k.wall_background.chi_pa;  // eq. (W1) where on
  if (chi_pa > 0 && k.wall_background.faded) {  // eq. (W2): its share at a's depth
    chi_pa *= WallBackgroundPressure::fade(depth_behind_listed_walls(ps, k.dp_m, a, walls, mi).depth_m, k.dp_m);
  }
  // The walls' records hold their ghost velocity.
  momentum_pairs_from(src, f.records[a], walls.begin(), walls.size(), pc, batch, acc, float(chi_pa));
}

}  // namespace twinmix::sph
