// Particle builders for the validation geometries: the plane channel and the annulus.
#pragma once

#include "solver/scene/scene.h"
#include "solver/sph/setup.h"

namespace twinmix::validation {

// Walls at y = 0 (at rest) and y = H (moving at drive.wall_speed_m_s along x); periodic in x, z.
sph::Setup build_channel(const scene::Scene& scene);

// Cylinders about the z axis: the inner one (radius R1) turns at drive.omega_rad_s, the outer one
// (R2) is at rest; body force along z; periodic in z. Fluid on rings of spacing dp.
sph::Setup build_annulus(const scene::Scene& scene);

// The periodic length of a validation box: the scene's, or the smallest multiple of dp that holds
// three neighbour cells of 2h.
double periodic_length_m(const scene::Scene& scene);

// V of eq. (5) for the validation flows: the moving wall plus the centre-line Poiseuille speed of
// the body force (channel); the inner cylinder's speed and the axial Poiseuille peak (annulus).
double channel_flow_speed_m_s(const scene::Scene& scene);
double annulus_flow_speed_m_s(const scene::Scene& scene);

}  // namespace twinmix::validation
