#include "solver/run/scene_picture.h"

#include <stdexcept>

#include "solver/geometry/cross_section_svg.h"
#include "solver/geometry/extruder.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/fill_level.h"

namespace twinmix::run {

std::string cross_section_svg(const scene::Scene& scene) {
  if (!scene::is_extruder(scene.geometry.element)) return "";
  const auto errors = geometry::check_extruder(scene);
  if (!errors.empty()) throw std::invalid_argument(scene::format_errors(errors));
  const geometry::ExtruderGeometry g(scene);
  return geometry::cross_section_svg(g, g.length_m() / 2, 0,
                                     geometry::fill_level_m(g, scene.fluid.fill_fraction), nullptr);
}

}  // namespace twinmix::run
