#include "solver/geometry/wall_spacing.h"

#include <algorithm>
#include <limits>

#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/point_hash.h"

namespace twinmix::geometry {
namespace {

// Neighbours are looked for up to this many dp away.
constexpr double kSearchRadius_dp = 3;

}  // namespace

WallSpacing wall_spacing(const ExtruderParticles& ep, double dp_m) {
  const sph::Particles& ps = ep.setup.particles;
  WallSpacing out;
  out.min_m = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int body = 0; body < kBodyCount; ++body) {
    PointHash hash(dp_m, ep.setup.domain.length(2));
    for (std::size_t w = 0; w < ps.n_wall(); ++w) {
      if (ps.body[w] == body && ep.wall_layer[w] == 0) hash.insert({ps.x0[w], ps.y0[w], ps.z0[w]});
    }
    for (std::size_t i = 0; i < hash.points().size(); ++i) {
      const double d = hash.nearest_distance(i, kSearchRadius_dp * dp_m);
      out.min_m = std::min(out.min_m, d);
      sum += d;
      ++out.counted;
    }
  }
  out.mean_m = out.counted > 0 ? sum / out.counted : 0;
  return out;
}

}  // namespace twinmix::geometry
