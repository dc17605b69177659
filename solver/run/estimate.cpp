#include "solver/run/estimate.h"

#include <algorithm>
#include <cmath>

#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/geometry/wall_layers.h"
#include "solver/run/run.h"
#include "solver/sph/constants.h"
#include "solver/sph/stages.h"
#include "solver/validation/flow_geometry.h"

namespace twinmix::run {
namespace {

constexpr double kMm = 1e-3;
// The cross-section grid of an extruder's free area: fixed, whatever dp.
constexpr int kGridX = 400, kGridY = 200;
// A boundary counted on a grid by its cell edges is 4 / pi times as long as it is, on average
// over its directions.
constexpr double kManhattanOverEuclid = 4 / M_PI;

struct Section {
  double free_area_m2 = 0, wall_length_m = 0;
};

// The free area of the extruder's cross-section at z = 0 and the length of its walls, on a
// kGridX x kGridY grid over the barrel's box. The impellers' profile is the same at every z, so
// is the free area.
Section extruder_section(const geometry::ExtruderGeometry& g) {
  const double rb = g.barrel().bore_radius_m(), half_c = g.centre_distance_m() / 2;
  const double x0 = -half_c - rb, y0 = -rb;
  const double dx = 2 * (half_c + rb) / kGridX, dy = 2 * rb / kGridY;
  std::vector<std::uint8_t> free(std::size_t(kGridX) * kGridY);
  for (int j = 0; j < kGridY; ++j) {
    for (int i = 0; i < kGridX; ++i) {
      const geometry::Vec2 p(x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy);
      free[std::size_t(j) * kGridX + i] = g.slice_signed_distance(p, 0, 0) > 0;
    }
  }
  Section s;
  double edges = 0;
  for (int j = 0; j < kGridY; ++j) {
    for (int i = 0; i < kGridX; ++i) {
      const bool here = free[std::size_t(j) * kGridX + i];
      if (here) s.free_area_m2 += dx * dy;
      if (i + 1 < kGridX && here != bool(free[std::size_t(j) * kGridX + i + 1])) edges += dy;
      if (j + 1 < kGridY && here != bool(free[std::size_t(j + 1) * kGridX + i])) edges += dx;
    }
  }
  s.wall_length_m = edges / kManhattanOverEuclid;
  return s;
}

// The simulated time a run steps through: its end time, and before t = 0 the settled start of a
// free surface (resolution.settle_s).
double stepped_time_s(const scene::Scene& scene, bool free_surface) {
  return scene.time.end_s + (free_surface ? scene.resolution.settle_s : 0);
}

}  // namespace

RunEstimate estimate(const scene::Scene& scene) {
  const double dp = scene.resolution.dp_mm * kMm;
  const scene::GeometryParams& geo = scene.geometry;
  const double layers = double(geometry::wall_layer_depths_m(scene).size());
  RunEstimate e;
  sph::Setup flow;  // what the constants read of a setup: V (eq. 5), at rest and unforced at t = 0
  if (!scene::is_extruder(geo.element)) {
    const double length = validation::periodic_length_m(scene);
    if (geo.element == scene::Element::Channel) {
      const double h = geo.channel_height_mm * kMm;
      e.fluid_particles = h * length * length / (dp * dp * dp);
      e.wall_particles = 2 * layers * length * length / (dp * dp);
      flow.max_speed_m_s = validation::channel_flow_speed_m_s(scene);
    } else {
      const double r1 = geo.inner_radius_mm * kMm, r2 = geo.outer_radius_mm * kMm;
      e.fluid_particles = M_PI * (r2 * r2 - r1 * r1) * length / (dp * dp * dp);
      e.wall_particles = 2 * M_PI * (r1 + r2) * layers * length / (dp * dp);
      flow.max_speed_m_s = validation::annulus_flow_speed_m_s(scene);
    }
  } else {
    const geometry::ExtruderGeometry g(scene);
    const Section s = extruder_section(g);
    // The start keeps its sites dp/2 from every wall: the free area less a strip of dp/2 along
    // the walls holds the fluid.
    const double fluid_area = std::max(0.0, s.free_area_m2 - 0.5 * dp * s.wall_length_m);
    e.fluid_particles = scene.fluid.fill_fraction * fluid_area * g.length_m() / (dp * dp * dp);
    e.wall_particles = s.wall_length_m * layers * g.length_m() / (dp * dp);
    flow.max_speed_m_s = geometry::extruder_flow_speed_m_s(scene, g);
    flow.clearance_sound_speed_m_s = geometry::clearance_sound_speed_m_s(scene, g);
  }
  e.memory_bytes = e.memory_of_particles();
  const sph::Constants k = sph::derive_constants(scene, flow);
  e.time_step_s = sph::courant_time_step_s(k, k.rho0_kg_m3);
  const bool free_surface = scene::is_extruder(geo.element) && scene.fluid.fill_fraction < 1;
  e.steps = e.time_step_s > 0 ? std::ceil(stepped_time_s(scene, free_surface) / e.time_step_s) : 0;
  return e;
}

RunEstimate estimate_built(const scene::Scene& scene) {
  geometry::StartOptions unrelaxed;
  unrelaxed.relax = false;
  sph::Setup setup = build_setup(scene, unrelaxed);
  setup.particles.finalise();  // the per-kind arrays the time step reads (as Simulation does)
  RunEstimate e;
  e.fluid_particles = double(setup.particles.n_fluid);
  e.wall_particles = double(setup.particles.n_wall());
  e.memory_bytes = e.memory_of_particles();
  e.time_step_s = sph::stable_time_step(setup.particles, sph::derive_constants(scene, setup));
  e.steps = e.time_step_s > 0 ? std::ceil(stepped_time_s(scene, setup.free_surface) / e.time_step_s) : 0;
  return e;
}

}  // namespace twinmix::run
