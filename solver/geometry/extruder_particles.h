// The particles of an extruder scene, with what the report and the tests need to know about them
// beyond sph::Setup: the layer of each wall particle and the fill actually achieved.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/packing_cache.h"
#include "solver/geometry/particle_packing.h"
#include "solver/scene/scene.h"
#include "solver/sph/setup.h"

namespace twinmix::geometry {

// The gravity-wave speed the paper uses as V for partial fills (section 3: waves over the depth
// R_b - R_s = 12.75 mm between barrel and root; 0.5 m/s is sqrt(2 g (R_b - R_s))).
constexpr double kGravityWaveSpeed_m_s = 0.5;
// The density variation c = 10 V promises (eq. 5): (V / c)^2.
constexpr double kPromisedCompression = 0.01;

// V of a partial fill: the largest of omega R_t, the paper's 0.5 m/s and the speed of a fall
// over the pool's depth H, sqrt(2 g H) (the paper's formula over its depth R_b - R_s). With
// c = 10 V the hydrostatic compression g H / c^2 is then at most 0.5 % (docs/physics.md).
double free_fall_speed_m_s(double gravity_m_s2, double depth_m);

// V of eq. (5) for the scene's extruder: omega R_t, and for a partial fill the largest of that
// and the speeds above.
double extruder_flow_speed_m_s(const scene::Scene& scene, const ExtruderGeometry& geometry);

// The least speed of sound that keeps the density within 1 % where the impellers drag viscous
// fluid through the narrowest clearance (tip or intermeshing gap, g): the lubrication pressure
// mu U l / g^2 over the tip's land (l = R_t x tip angle, U = omega R_t) against rho0 c^2 x 1 %
// (docs/physics.md, "The speed of sound of viscous flows"). Below 10 V for water (0.071 m/s in
// the paper's geometry); 2.37 m/s for mu = 1 Pa s, against 10 V = 0.25 m/s.
double clearance_sound_speed_m_s(const scene::Scene& scene, const ExtruderGeometry& geometry);

// How a packed start (resolution.packed_start) is obtained: read from, or stored in,
// packing_cache_dir ("" = none; a process also keeps the packings it computed); relax = false
// gives its particles unrelaxed (the same count and time step: for estimates that need no more).
struct StartOptions {
  std::string packing_cache_dir = environment_packing_cache();
  bool relax = true;
};

struct ExtruderParticles {
  sph::Setup setup;
  double dp_m = 0;              // the particle spacing across z
  double dz_m = 0;              // the fluid lattice's spacing along z: L / round(L / dp)
  std::vector<int> wall_layer;  // per wall particle (index i - n_fluid): 0 is nearest the fluid
  std::vector<double> wall_layer_depth_m;  // depth of each layer below the wall surface
  double fill_level_m;                     // y of the free surface; +infinity for a full fill
  std::size_t full_lattice_count = 0;      // fluid lattice sites in the whole free space
  double fill_fraction_achieved = 1;       // fluid particles / full_lattice_count
  std::optional<PackingReport> packing;    // the packed start, when computed (not cached)
  bool packing_from_cache = false;
};

// Builds the particles of a scene that passed check_extruder (build_extruder keeps the setup).
ExtruderParticles build_extruder_particles(const scene::Scene& scene, const StartOptions& start = {});

// geometry_report for particles already built from the scene.
nlohmann::json geometry_report(const scene::Scene& scene, const ExtruderParticles& particles);

}  // namespace twinmix::geometry
