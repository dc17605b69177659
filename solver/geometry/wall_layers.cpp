#include "solver/geometry/wall_layers.h"

#include <cmath>

namespace twinmix::geometry {

std::vector<double> wall_layer_depths_m(const scene::Scene& scene) {
  const double dp = scene.resolution.dp_mm * 1e-3;
  if (scene.wall.model == scene::WallModel::Monaghan2003) return {0.0};
  // 1e-9 keeps 2h / dp = 3 (h = 1.5 dp) at three layers despite rounding.
  const int layers = scene.wall.layers > 0
                         ? scene.wall.layers
                         : static_cast<int>(std::ceil(2 * scene.resolution.h_over_dp - 1e-9));
  std::vector<double> depths;
  for (int l = 0; l < layers; ++l) depths.push_back((l + 0.5) * dp);
  return depths;
}

double deepest_wall_layer_m(const scene::Scene& scene) { return wall_layer_depths_m(scene).back(); }

}  // namespace twinmix::geometry
