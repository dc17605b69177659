#include "solver/sph/stages.h"
#include "solver/sph/wall_depth.h"

namespace twinmix::sph {

std::size_t push_fluid_out_of_walls(Particles& ps, const NeighbourList& list,
                                    const WallKinematics& walls, double dp_m) {
  const Domain& domain = list.domain();
  const MinimumImage mi(domain);
  std::size_t moved = 0;
  if (ps.n_wall() == 0) return moved;
  const double beyond_m = kPushOutBeyond_dp * dp_m;
#pragma omp parallel for schedule(static) reduction(+ : moved)
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const WallDepth behind = depth_behind_listed_walls(ps, dp_m, i, list.walls_of(i), mi);
    const double depth_m = behind.depth_m;
    const std::size_t w = behind.wall;
    if (!(depth_m > beyond_m)) continue;  // also when no wall particle is in reach (-inf)
    const double nx = ps.nx[w], ny = ps.ny[w], nz = ps.nz[w];
    ps.x[i] = domain.wrap_position(0, ps.x[i] + depth_m * nx);
    ps.y[i] = domain.wrap_position(1, ps.y[i] + depth_m * ny);
    ps.z[i] = domain.wrap_position(2, ps.z[i] + depth_m * nz);
    const Eigen::Vector3d v_s = walls.surface_velocity(ps, w);
    const double vn = (ps.vx[i] - v_s.x()) * nx + (ps.vy[i] - v_s.y()) * ny + (ps.vz[i] - v_s.z()) * nz;
    if (vn < 0) ps.vx[i] -= vn * nx, ps.vy[i] -= vn * ny, ps.vz[i] -= vn * nz;
    ++moved;
  }
  return moved;
}

}  // namespace twinmix::sph
