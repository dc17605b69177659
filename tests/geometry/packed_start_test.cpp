// The packed start (solver/geometry/particle_packing.h, docs/physics.md "The packed start"): the
// kernel sums it reaches, that nothing starts inside a solid, and its cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "solver/analysis/error_indicators.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/geometry/fill_level.h"
#include "solver/geometry/packing_cache.h"
#include "solver/scene/scene.h"
#include "solver/sph/equation_of_state_cole.h"

using namespace twinmix;
using nlohmann::json;

namespace {

scene::Scene screw_scene(double fill, double barrel_radius_mm, double gap_mm) {
  const json user = {{"geometry", {{"element", "screw"}, {"length_mm", 75}, {"barrel_radius_mm", barrel_radius_mm},
                                   {"gap_mm", gap_mm}}},
                     {"fluid", {{"fill_fraction", fill}}},
                     {"resolution", {{"dp_mm", 3.0}, {"packed_start", true}}}};
  const scene::Resolution r = scene::resolve(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

geometry::StartOptions no_cache() {
  geometry::StartOptions o;
  o.packing_cache_dir = "";
  return o;
}

// The band is [0.9, 1.1] for every particle where the clearances are resolved (barrel 31 mm: tip
// clearance 6 mm = 2 dp; gap 6 mm); the lattice that keeps dp/2 from the walls starts at 0.52-0.98.
TEST(PackedStart, KernelSumsWithinTheBandWhereTheClearancesAreResolved) {
  const scene::Scene sc = screw_scene(1.0, 31, 6);
  const geometry::ExtruderParticles ep = geometry::build_extruder_particles(sc, no_cache());
  ASSERT_TRUE(ep.packing.has_value());
  EXPECT_EQ(ep.packing->inside_solid, 0u);
  EXPECT_GE(ep.packing->after.min, 0.9);
  EXPECT_LE(ep.packing->after.max, 1.1);
  EXPECT_LT(ep.packing->before.min, 0.9);  // the relaxation did something
  // Where the free space is wider than dp, every particle keeps dp/2 from the walls (to the
  // projection's tolerance of 1e-3 dp).
  const geometry::ExtruderGeometry g(sc);
  const sph::Particles& ps = ep.setup.particles;
  double closest = 1e9;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    closest = std::min(closest, g.signed_distance({ps.x[a], ps.y[a], ps.z[a]}, 0));
  }
  EXPECT_GE(closest, (0.5 - 1e-3) * ep.dp_m);
}

// A partial fill is the packing of the whole free space cut at the fill level, at the
// hydrostatic density of each particle's depth; the fraction it holds is the requested one to
// within half a spacing across the barrel's width (the lattice's band, particles_test.cpp).
TEST(PackedStart, PartialFillIsTheCutOfThePackingAtRestUnderGravity) {
  const scene::Scene sc = screw_scene(0.5, 26.5, 1.5);
  const geometry::ExtruderParticles ep = geometry::build_extruder_particles(sc, no_cache());
  const geometry::ExtruderGeometry g(sc);
  const sph::Particles& ps = ep.setup.particles;
  const sph::EquationOfStateCole eos{1000, 10 * ep.setup.max_speed_m_s};
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    ASSERT_LT(ps.y[a], ep.fill_level_m);
    ASSERT_NEAR(ps.rho[a], eos.hydrostatic_density(9.81 * (ep.fill_level_m - ps.y[a])), 1e-9);
  }
  const double width = 2 * 26.5e-3 + g.centre_distance_m();
  const double band = ep.dp_m / 2 * width * g.length_m() / geometry::free_volume_m3(g);
  EXPECT_NEAR(ep.fill_fraction_achieved, 0.5, band);
}

// At the paper's clearances (1.5 mm, half a spacing): by the exact geometry no particle is behind
// a wall surface, and the run's count of particles inside (the wall particles' tangent planes,
// confirmed by the exact geometry) finds none. Unconfirmed, the tangent planes flag a few (5 on
// this start, 1.49 dp behind a plane, 0.26 dp in front of the exact surface): the reason the run
// confirms them.
TEST(PackedStart, NothingStartsInsideASolid) {
  const scene::Scene sc = screw_scene(0.5, 26.5, 1.5);
  const geometry::ExtruderParticles ep = geometry::build_extruder_particles(sc, no_cache());
  const geometry::ExtruderGeometry g(sc);
  sph::Particles ps = ep.setup.particles;
  ps.finalise();  // the wall normals at t = 0, as the run has them
  const analysis::WallPenetration indicator(ps, ep.setup.domain, ep.dp_m);
  double worst_indicator = -1e9, exact_there = 0;
  std::size_t behind = 0;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    const Eigen::Vector3d p(ps.x[a], ps.y[a], ps.z[a]);
    behind += g.signed_distance(p, 0) < 0;
    const double d = indicator.depth_behind_surface_m(a);
    if (d > worst_indicator) worst_indicator = d, exact_there = g.signed_distance(p, 0);
  }
  EXPECT_EQ(behind, 0u);
  const analysis::ExactDepth exact = [&g](const Eigen::Vector3d& p, double t) { return -g.signed_distance(p, t); };
  EXPECT_EQ(analysis::count_fluid_in_solids(ps, ep.setup.domain, ep.dp_m, exact, 0).inside, 0u)
      << "deepest by the indicator " << worst_indicator / ep.dp_m << " dp, exact distance there "
      << exact_there / ep.dp_m << " dp";
}

// A packing is stored once and read back bit for bit, by another process's build as by this
// one's; a file that does not hold its key is a miss.
TEST(PackedStart, IsCachedBitForBit) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("twinmix-packing-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const scene::Scene sc = screw_scene(0.75, 26.5, 1.5);
  const std::string key = geometry::packing_key(sc);
  geometry::StartOptions cached;
  cached.packing_cache_dir = dir.string();
  const geometry::ExtruderParticles first = geometry::build_extruder_particles(sc, cached);
  const auto stored = geometry::load_packing(dir.string(), key);
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->size(), first.full_lattice_count);  // the whole free space, before the fill's cut
  const geometry::ExtruderParticles again = geometry::build_extruder_particles(sc, cached);
  EXPECT_TRUE(again.packing_from_cache);
  ASSERT_EQ(again.setup.particles.n_fluid, first.setup.particles.n_fluid);
  for (std::size_t a = 0; a < first.setup.particles.n_fluid; ++a) {
    ASSERT_EQ(again.setup.particles.x[a], first.setup.particles.x[a]);
    ASSERT_EQ(again.setup.particles.z[a], first.setup.particles.z[a]);
  }
  EXPECT_FALSE(geometry::load_packing(dir.string(), key + " ").has_value());
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    std::filesystem::resize_file(f.path(), std::filesystem::file_size(f.path()) - 8);
  }
  EXPECT_FALSE(geometry::load_packing(dir.string(), key).has_value());  // truncated
  std::filesystem::remove_all(dir);
}

}  // namespace
