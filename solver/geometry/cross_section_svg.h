// A picture of the extruder's cross-section at one z and one impeller angle, as SVG for a person
// to read: the barrel wall, both impellers, the fluid region, dimensions, and (at angle 0, when
// given) the particles within half a spacing of the plane.
#pragma once

#include <string>

#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/extruder_particles.h"

namespace twinmix::geometry {

// angle_rad: how far both impellers have turned from their positions at t = 0. fill_level_m: the
// free surface (+infinity when full). particles: drawn when non-null and angle_rad is 0.
std::string cross_section_svg(const ExtruderGeometry& geometry, double z_m, double angle_rad,
                              double fill_level_m, const ExtruderParticles* particles);

}  // namespace twinmix::geometry
