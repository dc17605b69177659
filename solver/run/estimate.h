// What a scene will need, estimated before anything of it is built (issue 22's admission
// control): its fluid and wall particle counts from the free volume and the wall area at dp, the
// memory of its run, and its time step at t = 0 (eq. 7 at rho0, as the run's first step) and
// steps to the end. Cheap at any resolution (a fixed grid over one cross-section), so that a
// study at dp 0.001 mm is refused with its estimate instead of being built.
#pragma once

#include "solver/scene/scene.h"

namespace twinmix::run {

// Peak resident bytes of a whole `twinmix run` per particle (fluid and wall): 783 measured at
// dp 0.75 mm on the kneading block (docs/performance.md, "Memory"), rounded up for the set-up's
// peaks; plus the program's own.
inline constexpr double kRunBytesPerParticle = 1000;
inline constexpr double kRunBaseBytes = 64.0 * (1 << 20);

struct RunEstimate {
  double fluid_particles = 0, wall_particles = 0;
  double memory_bytes = 0;
  double time_step_s = 0, steps = 0;
  double particles() const { return fluid_particles + wall_particles; }
  // Peak resident memory of a run of these particles (kRunBaseBytes + kRunBytesPerParticle each).
  double memory_of_particles() const { return kRunBaseBytes + kRunBytesPerParticle * particles(); }
};

// Throws std::invalid_argument for a geometry no extruder can have (as the set-up would).
RunEstimate estimate(const scene::Scene& scene);

// The same figures from the set-up itself, built unrelaxed (the packed start has the same count
// and time step): exact counts and the stable step at t = 0 (sph::stable_time_step), for
// `twinmix study --dry-run` and SLURM's resources. Seconds at the paper's resolution. Throws
// what the set-up throws.
RunEstimate estimate_built(const scene::Scene& scene);

}  // namespace twinmix::run
