// Stiff and extreme cases of the extruder (issue 9), each at coarse resolution for a stated
// simulated time. Every case asserts what the scene itself promises, computed from the scene and
// not tuned to the result:
//  - no NaN or Inf in any fluid particle;
//  - max |rho / rho0 - 1| below the density variation the sound speed promises, (V / c)^2: 1 %
//    with c = 10 V (eq. 5; for a partial fill V >= sqrt(2 g H), so the hydrostatic and the dynamic
//    pressure together stay within it, docs/physics.md);
//  - no fluid particle inside a solid or escaped from the walls (analysis::count_fluid_in_solids);
//  - kinetic energy at most (1/2) M V^2: c = 10 V rests on no particle moving faster than V, and
//    an energy above that bound means the mean square speed has passed V^2.
// The figures are printed (and recorded as test properties) for docs/reliability.md, "Stiff and
// extreme cases". The cases that fail are labelled known_failing, those that pass slow (the
// sanitizer pass leaves them out; tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "solver/analysis/error_indicators.h"
#include "solver/run/run.h"
#include "solver/sph/simulation.h"

namespace twinmix {
namespace {

using nlohmann::json;

// The coarsest resolution of the study tiers, with the density filter of their reduced tier
// (docs/physics.md, "The density filter") and the walls' push-out (docs/physics.md, "Walls").
constexpr double kCoarseDp_mm = 3.0;
constexpr int kCoarseDensityFilterEverySteps = 20;
// The invariants are sampled every this many steps and at the end.
constexpr std::size_t kSampleEverySteps = 10;

struct Figures {
  std::size_t fluid = 0, wall = 0, steps = 0;
  double c_m_s = 0, V_m_s = 0;
  double promised_density_deviation = 0;
  double max_density_deviation = 0;
  double max_ke_over_bound = 0;  // KE / ((1/2) M V^2)
  std::size_t non_finite = 0, max_inside = 0, max_escaped = 0;
  double max_depth_dp = 0;  // deepest fluid particle behind a wall surface, in dp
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

Figures run_case(const std::string& name, const json& user) {
  const scene::Resolution r = run::validate_scene(user);
  if (!r.ok()) throw std::invalid_argument(scene::format_errors(r.errors));
  const scene::Scene& sc = r.scene;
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
      ke += 0.5 * ps.mass[i] * (ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i]);
    }
    f.max_ke_over_bound = std::max(f.max_ke_over_bound, ke / ke_bound);
    const analysis::SolidPenetration p = analysis::count_fluid_in_solids(ps, sim.domain(), dp);
    const analysis::WallPenetration walls(ps, sim.domain(), dp);
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      f.max_depth_dp = std::max(f.max_depth_dp, walls.depth_behind_surface_m(i) / dp);
    }
    f.max_inside = std::max(f.max_inside, p.inside);
    f.max_escaped = std::max(f.max_escaped, p.escaped);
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
            << "), max KE / (M V^2 / 2) " << f.max_ke_over_bound << ", max inside "
            << f.max_inside << " (deepest " << f.max_depth_dp << " dp), max escaped " << f.max_escaped << ", non-finite "
            << f.non_finite << ", CPU " << f.cpu_s << " s" << std::endl;
  ::testing::Test::RecordProperty("max_density_deviation", std::to_string(f.max_density_deviation));
  ::testing::Test::RecordProperty("max_ke_over_bound", std::to_string(f.max_ke_over_bound));
  ::testing::Test::RecordProperty("max_inside", std::to_string(f.max_inside));
  ::testing::Test::RecordProperty("max_depth_dp", std::to_string(f.max_depth_dp));
  ::testing::Test::RecordProperty("cpu_s", std::to_string(f.cpu_s));
  return f;
}

void expect_within_promises(const Figures& f) {
  EXPECT_EQ(f.non_finite, 0u);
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

  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("twinmix-extreme-gap-" + std::to_string(::getpid()));
  const scene::Resolution r = run::validate_scene(coarse(s, 0.02));
  ASSERT_TRUE(r.ok());
  run::Options options;
  options.out_dir = out.string();
  run::run_scene(r.scene, options);
  std::ifstream in(out / "result.json");
  const json result = json::parse(in);
  std::filesystem::remove_all(out);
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
