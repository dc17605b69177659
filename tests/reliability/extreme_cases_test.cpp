// Stiff and extreme cases of the extruder (issue 9), each at coarse resolution for a stated
// simulated time. Every case asserts what the scene itself promises, computed from the scene and
// not tuned to the result:
//  - no NaN or Inf in any fluid particle;
//  - no fluid particle faster than V, the premise of c = 10 V (eq. 5), and
//  - max |rho / rho0 - 1| below the density variation that c then promises, (V / c)^2: 1 %
//    (for a partial fill V >= sqrt(2 g H), so the hydrostatic and the dynamic pressure together
//    stay within it, docs/physics.md);
//  - no fluid particle inside a solid, by the exact geometry (solver/geometry: more than 0.75 dp
//    behind a wall surface, the run's own inside test, analysis::kInsideToleranceDp, measured
//    exactly instead of from the wall particles' tangent planes), and none escaped from the walls;
//  - kinetic energy at most (1/2) M V^2.
// V: the paper takes the tip speed omega R_t for the full fills; the fluid runs up to 2.5 times
// faster than that in these scenes (squeezed between the discs and out of the clearances,
// measured, docs/reliability.md), so the cases set V = 3 omega R_t where that exceeds the derived
// V, and assert that no particle passes it.
// The figures are printed (and recorded as test properties) for docs/reliability.md, "Stiff and
// extreme cases".
#include <gtest/gtest.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "solver/analysis/error_indicators.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/run/run.h"
#include "tests/reliability/run_and_read.h"
#include "solver/sph/simulation.h"

namespace twinmix {
namespace {

using nlohmann::json;

// The coarsest resolution of the study tiers, with the density filter every step (docs/physics.md,
// "The density filter") and the walls' push-out (docs/physics.md, "Walls").
constexpr double kCoarseDp_mm = 3.0;
constexpr int kCoarseDensityFilterEverySteps = 1;
// V / (omega R_t): the measured peak of 2.5 (docs/reliability.md), rounded up.
constexpr double kPeakOverTipSpeed = 3.0;
// Inside a solid: more than this far behind the exact surface, as the run's indicator counts it
// from the wall particles (the first dummy layer's half spacing plus kInsideToleranceDp).
constexpr double kInsideBeyond_dp = 0.5 + analysis::kInsideToleranceDp;
// The invariants are sampled every this many steps and at the end.
constexpr std::size_t kSampleEverySteps = 10;

struct Figures {
  std::size_t fluid = 0, wall = 0, steps = 0;
  double c_m_s = 0, V_m_s = 0;
  double promised_density_deviation = 0;
  double max_density_deviation = 0;
  double max_ke_over_bound = 0;  // KE / ((1/2) M V^2)
  double max_speed_over_V = 0;   // fastest fluid particle / V
  std::size_t non_finite = 0, max_inside = 0, max_escaped = 0;
  double max_depth_dp = 0;          // deepest fluid particle behind the exact wall surface, in dp
  std::size_t max_indicator_inside = 0;  // the run's own count, from the wall particles
  double max_indicator_depth_dp = 0;
  double cpu_s = 0;
  std::vector<std::string> warnings;
};

json coarse(json scene, double end_s) {
  scene["resolution"]["dp_mm"] = kCoarseDp_mm;
  scene["physics"]["density_filter_every_steps"] = kCoarseDensityFilterEverySteps;
  scene["time"]["end_s"] = end_s;
  scene["analysis"]["mixing"] = false;
  scene["wall"]["push_out"] = true;
  return scene;
}

scene::Scene validated(const json& user) {
  const scene::Resolution r = run::validate_scene(user);
  if (!r.ok()) throw std::invalid_argument(scene::format_errors(r.errors));
  return r.scene;
}

Figures run_case(const std::string& name, json user) {
  {
    const scene::Scene first = validated(user);
    const geometry::ExtruderGeometry g(first);
    const double peak = kPeakOverTipSpeed * std::abs(g.omega_rad_s()) * g.profile().tip_radius_m();
    if (peak > run::build_setup(first).max_speed_m_s) user["fluid"]["max_speed_m_s"] = peak;
  }
  const scene::Scene sc = validated(user);
  const geometry::ExtruderGeometry geometry(sc);
  const std::clock_t cpu_start = std::clock();
  sph::Setup setup = run::build_setup(sc);
  Figures f;
  f.warnings = setup.warnings;
  sph::Simulation sim(sc, std::move(setup));
  const sph::Particles& ps = sim.particles();
  const double rho0 = sim.constants().rho0_kg_m3, dp = sim.constants().dp_m;
  f.fluid = ps.n_fluid, f.wall = ps.n_wall();
  f.c_m_s = sim.constants().c_m_s, f.V_m_s = sim.constants().max_speed_m_s;
  f.promised_density_deviation = (f.V_m_s / f.c_m_s) * (f.V_m_s / f.c_m_s);
  const double mass = analysis::fluid_mass(ps);
  const double ke_bound = 0.5 * mass * f.V_m_s * f.V_m_s;
  auto sample = [&] {
    f.non_finite = std::max(f.non_finite, analysis::count_non_finite(ps));
    f.max_density_deviation =
        std::max(f.max_density_deviation, analysis::max_density_deviation(ps, rho0));
    double ke = 0;
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      const double v2 = ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i];
      ke += 0.5 * ps.mass[i] * v2;
      f.max_speed_over_V = std::max(f.max_speed_over_V, std::sqrt(v2) / f.V_m_s);
    }
    f.max_ke_over_bound = std::max(f.max_ke_over_bound, ke / ke_bound);
    // One wall search serves the run's indicator (inside, escaped, depth); the exact geometry
    // decides inside.
    const analysis::WallPenetration walls(ps, sim.domain(), dp);
    std::size_t inside = 0, indicator_inside = 0, escaped = 0;
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      const double depth_dp =
          -geometry.signed_distance({ps.x[i], ps.y[i], ps.z[i]}, sim.time(), 2 * dp) / dp;
      inside += depth_dp > kInsideBeyond_dp;
      f.max_depth_dp = std::max(f.max_depth_dp, depth_dp);
      const double indicator_depth_m = walls.depth_behind_surface_m(i);
      indicator_inside += walls.inside(indicator_depth_m);
      escaped += walls.escaped(i);
      f.max_indicator_depth_dp = std::max(f.max_indicator_depth_dp, indicator_depth_m / dp);
    }
    f.max_inside = std::max(f.max_inside, inside);
    f.max_indicator_inside = std::max(f.max_indicator_inside, indicator_inside);
    f.max_escaped = std::max(f.max_escaped, escaped);
  };
  sample();
  while (sim.time() < sc.time.end_s && f.non_finite == 0) {
    sim.step(sc.time.end_s);
    if (sim.steps() % kSampleEverySteps == 0 || sim.time() >= sc.time.end_s) sample();
  }
  f.steps = sim.steps();
  f.cpu_s = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::cout << "[extreme] " << name << ": t = " << sim.time() << " s, " << f.steps << " steps, "
            << f.fluid << " fluid + " << f.wall << " wall, c = " << f.c_m_s
            << " m/s, V = " << f.V_m_s << " m/s, max density deviation "
            << f.max_density_deviation << " (promised " << f.promised_density_deviation
            << "), fastest / V " << f.max_speed_over_V << ", max KE / (M V^2 / 2) " << f.max_ke_over_bound << ", max inside "
            << f.max_inside << " (deepest " << f.max_depth_dp << " dp; the run's indicator "
            << f.max_indicator_inside << ", " << f.max_indicator_depth_dp << " dp), max escaped "
            << f.max_escaped << ", non-finite "
            << f.non_finite << ", CPU " << f.cpu_s << " s" << std::endl;
  ::testing::Test::RecordProperty("max_density_deviation", std::to_string(f.max_density_deviation));
  ::testing::Test::RecordProperty("max_ke_over_bound", std::to_string(f.max_ke_over_bound));
  ::testing::Test::RecordProperty("max_speed_over_V", std::to_string(f.max_speed_over_V));
  ::testing::Test::RecordProperty("max_inside", std::to_string(f.max_inside));
  ::testing::Test::RecordProperty("max_depth_dp", std::to_string(f.max_depth_dp));
  ::testing::Test::RecordProperty("cpu_s", std::to_string(f.cpu_s));
  return f;
}

void expect_within_promises(const Figures& f) {
  EXPECT_EQ(f.non_finite, 0u);
  EXPECT_LT(f.max_speed_over_V, 1.0);
  EXPECT_LT(f.max_density_deviation, f.promised_density_deviation);
  EXPECT_EQ(f.max_inside, 0u);
  EXPECT_EQ(f.max_escaped, 0u);
  EXPECT_LE(f.max_ke_over_bound, 1.0);
}

// Full fills at omega = 1 rad/s: the default spin-up of 1 s reaches 0.5 rad, and 3.7 s is half a
// revolution (pi rad) in all, the period of the two-lobed geometry.
constexpr double kFullFillEnd_s = 3.7;

json kneading(double stagger_deg) {
  return {{"geometry", {{"element", "kneading"}, {"stagger_deg", stagger_deg}}}};
}

TEST(ExtremeCases, Stagger90) {
  expect_within_promises(run_case("stagger 90 deg", coarse(kneading(90), kFullFillEnd_s)));
}

TEST(ExtremeCases, StaggerMinus90) {
  expect_within_promises(run_case("stagger -90 deg", coarse(kneading(-90), kFullFillEnd_s)));
}

// A 10 % fill: a pool about 9 mm deep at the bottom of the barrel. The impellers spin up over
// 0.2 s and turn 0.9 rad by 1 s; gravity waves over the pool take sqrt(H / g) = 0.03 s.
TEST(ExtremeCases, Fill10Percent) {
  json s = kneading(30);
  s["fluid"]["fill_fraction"] = 0.1;
  s["drive"]["spin_up_s"] = 0.2;
  expect_within_promises(run_case("fill 10 %", coarse(s, 1.0)));
}

// A gap below one particle spacing is accepted with a warning, and the warning reaches
// result.json (from which the orchestrator stores it with the run).
TEST(ExtremeCases, GapBelowOneSpacingIsAcceptedWithAWarning) {
  json s = kneading(30);
  s["geometry"]["gap_mm"] = 0.5;
  const Figures f = run_case("gap 0.5 mm", coarse(s, kFullFillEnd_s));
  bool warned = false;
  for (const auto& w : f.warnings) warned = warned || w.find("geometry.gap_mm") == 0;
  EXPECT_TRUE(warned);
  expect_within_promises(f);

  const json result = testing::run_and_read(coarse(s, 0.02), "extreme-gap");
  EXPECT_EQ(result.value("status", ""), "completed");
  bool recorded = false;
  for (const auto& w : result.at("warnings")) {
    recorded = recorded || w.get<std::string>().find("is below dp") != std::string::npos;
  }
  EXPECT_TRUE(recorded) << result.at("warnings").dump();
}

TEST(ExtremeCases, Gap6mm) {
  json s = kneading(30);
  s["geometry"]["gap_mm"] = 6.0;
  expect_within_promises(run_case("gap 6 mm", coarse(s, kFullFillEnd_s)));
}

// omega = 10 rad/s with a spin-up of 0.1 s: half a revolution by 0.37 s.
TEST(ExtremeCases, Omega10) {
  json s = kneading(30);
  s["drive"] = {{"omega_rad_s", 10.0}, {"spin_up_s", 0.1}};
  expect_within_promises(run_case("omega 10 rad/s", coarse(s, 0.37)));
}

// Screws of 75 mm: a lead of 15 mm (five turns; the channel between flights is about 2 dp wide)
// and of 150 mm (half a turn, three times the paper's longest).
TEST(ExtremeCases, VeryShortLead) {
  const json s = {{"geometry", {{"element", "screw"}, {"lead_mm", 15.0}}}};
  expect_within_promises(run_case("lead 15 mm", coarse(s, kFullFillEnd_s)));
}

TEST(ExtremeCases, VeryLongLead) {
  const json s = {{"geometry", {{"element", "screw"}, {"lead_mm", 150.0}}}};
  expect_within_promises(run_case("lead 150 mm", coarse(s, kFullFillEnd_s)));
}

}  // namespace
}  // namespace twinmix
