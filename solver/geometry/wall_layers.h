// Where the wall particles of the extruder go, layer by layer (SI units).
#pragma once

#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::geometry {

// Depths below the wall surface of the wall-particle layers: the single layer on the surface for
// the Monaghan (2003) model; for the Adami (2012) model, wall.layers dummy layers (ceil(2h / dp)
// when 0, so that the kernel support of a fluid particle at the wall is filled) at (l + 1/2) dp.
std::vector<double> wall_layer_depths_m(const scene::Scene& scene);

// The deepest of them.
double deepest_wall_layer_m(const scene::Scene& scene);

}  // namespace twinmix::geometry
