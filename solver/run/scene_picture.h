// A picture of what a scene puts in the extruder, for the dashboard's run page: the cross-section
// at mid-length with both impellers at their start angles, the barrel and the fluid to its fill
// level (the SVG of `twinmix geometry --svg`, without the particles, which would have to be
// built). Cheap at any resolution: the geometry is analytic.
#pragma once

#include <string>

#include "solver/scene/scene.h"

namespace twinmix::run {

// "" for the validation elements (channel, annulus), which have no extruder cross-section.
// Throws std::invalid_argument for a geometry no extruder can have.
std::string cross_section_svg(const scene::Scene& scene);

}  // namespace twinmix::run
