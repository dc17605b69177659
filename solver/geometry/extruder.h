// The twin-screw extruder of Robinson & Cleary (section 3, Figures 1-2) as a scene builder: the
// public API of the geometry library, called by solver/run and `twinmix geometry`.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "solver/geometry/extruder_particles.h"
#include "solver/scene/scene.h"
#include "solver/sph/setup.h"

namespace twinmix::geometry {

// What only the geometry knows about a resolved extruder scene (element screw, kneading or
// combined): radii that make a self-wiping pair in a barrel, whole discs in kneading sections, a
// periodic length that holds the neighbour grid, and - unless geometry.accept_seam - a total twist
// over the periodic length that is a multiple of 180 deg. Errors carry JSON paths; never throws.
std::vector<scene::Error> check_extruder(const scene::Scene& scene);

// Particles for a scene that passed check_extruder: wall particles on the barrel (body 0) and on
// the left and right impellers (bodies 1 and 2, turning about their axes at omega), fluid on a
// regular lattice in the free space at least dp/2 from every wall; periodic in z over the
// impeller's length. Full fill: no gravity, V = omega R_t, density rho0 (1 + overdensity).
// Partial fill: the lowest part of the free space, gravity along -y, V = 0.5 m/s, free surface.
// Throws std::invalid_argument for a scene check_extruder refuses.
sph::Setup build_extruder(const scene::Scene& scene, const StartOptions& start = {});

// The figures of `twinmix geometry --json`: closed-form and measured geometry, particle counts,
// fill, wall spacing (docs/geometry.md lists the keys).
nlohmann::json geometry_report(const scene::Scene& scene);

}  // namespace twinmix::geometry
