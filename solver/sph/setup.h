// What a scene builder hands to the solver: particles, the box, the wall bodies and the
// physical constants the scene implies.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"
#include "solver/sph/rigid_motion.h"

namespace twinmix::sph {

struct Setup {
  Particles particles;
  Domain domain;
  std::vector<RigidMotion> bodies;
  Eigen::Vector3d body_force_m_s2 = Eigen::Vector3d::Zero();  // gravity and driving forces
  double max_speed_m_s = 0;  // V of eq. (5), derived by the builder when the scene gives 0
  // The least c for a viscous flow squeezed through the scene's narrowest clearance (extruders,
  // geometry::clearance_sound_speed_m_s); 0 = no such bound. c is the larger of it and 10 V.
  double clearance_sound_speed_m_s = 0;
  bool free_surface = false;
  std::vector<std::string> warnings;
};

}  // namespace twinmix::sph
