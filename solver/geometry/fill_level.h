// The free surface of a partial fill: the level y below which the free space holds a given
// fraction of its volume (gravity along -y). Exact areas: the arcs of the barrel and of both
// impellers are clipped at the level (Green's theorem, Arc::x_dy_below). SI units, t = 0.
#pragma once

#include "solver/geometry/extruder_geometry.h"

namespace twinmix::geometry {

// Free cross-section area below y = level_m in the plane z.
double free_area_below_m2(const ExtruderGeometry& geometry, double z_m, double level_m);
// Free volume below y = level_m over one periodic length.
double free_volume_below_m3(const ExtruderGeometry& geometry, double level_m);
// Free volume of one periodic length (impellers never overlap, so every plane has the same
// free area: barrel area - 2 profile areas).
double free_volume_m3(const ExtruderGeometry& geometry);
// The level that holds fraction (0, 1] of the free volume.
double fill_level_m(const ExtruderGeometry& geometry, double fraction);

}  // namespace twinmix::geometry
