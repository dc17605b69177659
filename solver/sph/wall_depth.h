// How far a fluid particle lies behind the wall surface, estimated from the wall particles near
// it: the one estimate behind the walls' push-out (wall_push_out.cpp) and the run's inside test
// (analysis::WallPenetration), so that what the solver puts back and what it reports agree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

struct WallDepth {
  double depth_m = -std::numeric_limits<double>::infinity();  // -inf: no wall particle in reach
  std::size_t wall = 0;  // wall index (i - n_fluid) of the plane the depth is measured from
};

// Fluid particle i's depth behind the surface: from its nearest wall particle w within dp, the
// tangent plane of w's surface point, d_w - (x_i - x_w) . n_w (n_w into the fluid; negative in
// front of the surface). Where the solid is thinner than 2 dp (the tip of a flight: another wall
// particle v within dp with a normal opposed to w's, n_v . n_w < -1/2, whose surface point lies
// behind w's plane) the solid there is the slab between the two planes, and the particle is as
// deep as the shallower of them. The nearest plane alone counts a particle lying on one flank of
// such a tip a whole spacing inside, because the other flank's first layer is as near (measured in
// the lead-15 mm screw, docs/reliability.md). Pairs that are not opposed (a disc's flank and its
// face or rim) are left to the nearest plane: the impellers are unions of discs, not convex, and
// taking the shallower plane there let particles sit a spacing inside a disc beside the rim of
// the next one's face (measured at stagger -90 deg).
// for_each_wall(f) calls f(j, dx, dy, dz, r2) for the wall particles j within at least dp of i
// (others may come too), with (dx, dy, dz) = x_i - x_j and r2 its square length; it is called
// twice when the nearest plane puts i behind the surface.
constexpr double kOpposedBelowCos = -0.5;

template <class ForEachWall>
WallDepth depth_behind_walls(const Particles& ps, double dp_m, ForEachWall&& for_each_wall) {
  const double reach2 = dp_m * dp_m;
  double nearest2 = std::numeric_limits<double>::max();
  WallDepth out;
  // Surface point of wall particle v relative to x_i, from the visitor's x_i - x_v (so that
  // periodic images need no care): s_v - x_i = d_v n_v - (x_i - x_v).
  struct Offset {
    double x = 0, y = 0, z = 0;
  } s_w;
  auto surface = [&](std::size_t v, double dx, double dy, double dz) {
    return Offset{ps.depth[v] * ps.nx[v] - dx, ps.depth[v] * ps.ny[v] - dy,
                  ps.depth[v] * ps.nz[v] - dz};
  };
  // The depth of x_i behind v's plane: (s_v - x_i) . n_v.
  auto plane_depth = [&](std::size_t v, const Offset& s) {
    return s.x * ps.nx[v] + s.y * ps.ny[v] + s.z * ps.nz[v];
  };
  for_each_wall([&](std::size_t j, double dx, double dy, double dz, double r2) {
    if (j < ps.n_fluid || r2 >= nearest2 || r2 >= reach2) return;
    nearest2 = r2, out.wall = j - ps.n_fluid, s_w = surface(out.wall, dx, dy, dz);
    out.depth_m = plane_depth(out.wall, s_w);
  });
  if (!(out.depth_m > 0)) return out;
  const std::size_t w = out.wall;
  const double convex_below_m = 1e-3 * dp_m;
  WallDepth shallowest = out;
  for_each_wall([&](std::size_t j, double dx, double dy, double dz, double r2) {
    if (j < ps.n_fluid || r2 >= reach2) return;
    const std::size_t v = j - ps.n_fluid;
    if (ps.nx[v] * ps.nx[w] + ps.ny[v] * ps.ny[w] + ps.nz[v] * ps.nz[w] > kOpposedBelowCos) return;
    const Offset s_v = surface(v, dx, dy, dz);
    const double d = plane_depth(v, s_v);
    if (d >= shallowest.depth_m) return;
    const double behind_w_m = (s_v.x - s_w.x) * ps.nx[w] + (s_v.y - s_w.y) * ps.ny[w] +
                              (s_v.z - s_w.z) * ps.nz[w];
    if (behind_w_m < -convex_below_m) shallowest = {d, v};
  });
  return shallowest;
}

// The same for fluid particle i from the wall particles listed for it (its neighbour list's
// walls), as minimum images: what the push-out and eq. (W2) of the Adami walls ask.
template <class WallIndices>
WallDepth depth_behind_listed_walls(const Particles& ps, double dp_m, std::size_t i,
                                    const WallIndices& walls, const MinimumImage& mi) {
  return depth_behind_walls(ps, dp_m, [&](auto&& visit) {
    for (std::uint32_t j : walls) {
      const double dx = mi(0, ps.x[i] - ps.x[j]), dy = mi(1, ps.y[i] - ps.y[j]),
                   dz = mi(2, ps.z[i] - ps.z[j]);
      visit(std::size_t(j), dx, dy, dz, dx * dx + dy * dy + dz * dz);
    }
  });
}

}  // namespace twinmix::sph
