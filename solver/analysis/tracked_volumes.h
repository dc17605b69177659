// The two Lagrangian volumes of the paper's section 4, marked at t = 0 and followed by identity.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/sph/particles.h"

namespace twinmix::analysis {

// Volume One: the fluid with x < 0 (left of the plane midway between the screw axes).
constexpr double kVolumeOneXMaxM = 0.0;
// Volume Two: the fluid with 33 mm <= z < 58 mm (from the middle of the first screw module).
constexpr double kVolumeTwoZMinM = 33e-3;
constexpr double kVolumeTwoZMaxM = 58e-3;

// Membership of each fluid particle, indexed by identity (1 = in the volume, 0 = not).
struct TrackedVolumes {
  std::vector<std::uint8_t> one, two;
};

// Marks the volumes from the fluid positions at t = 0.
TrackedVolumes mark_tracked_volumes(const sph::Particles& ps);

}  // namespace twinmix::analysis
