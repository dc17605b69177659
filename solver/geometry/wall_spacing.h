// The spacing of the wall particles nearest the fluid (SI units).
#pragma once

#include "solver/geometry/extruder_particles.h"

namespace twinmix::geometry {

struct WallSpacing {
  double min_m = 0, mean_m = 0;
  std::size_t counted = 0;
};

// Nearest-neighbour distances among the wall particles of the first layer, each body on its own
// (the particles of two bodies are not one wall), at rest (t = 0).
WallSpacing wall_spacing(const ExtruderParticles& particles, double dp_m);

}  // namespace twinmix::geometry
