// A short coarse SPH run of a screw element: the right-handed screw (docs/geometry.md) conveys the
// fluid toward +z when the impellers turn counter-clockwise about +z, the left-handed one toward
// -z.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "solver/geometry/extruder.h"
#include "solver/sph/simulation.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

// dp = 3 mm (the gaps of 1.5 mm hold no particle, so the screws act as a closed pump). The
// impellers reach omega after a spin-up of 0.5 s; at 1 s (0.75 rad turned in all) the mean
// axial flow has settled.
constexpr double kDp_mm = 3;
constexpr double kSpinUp_s = 0.5;
constexpr double kEnd_s = 1.0;
// The flights' pattern moves along z at omega lead / (2 pi): 7.96 mm/s for the paper's screw.
constexpr double kPatternSpeed_m_s = 1.0 * 0.050 / (2 * M_PI);

double mean_axial_velocity_after_run(const std::string& handedness) {
  const scene::Scene s =
      testing::resolved({{"geometry", {{"element", "screw"}, {"handedness", handedness}}},
                         {"resolution", {{"dp_mm", kDp_mm}}},
                         {"drive", {{"spin_up_s", kSpinUp_s}}},
                         {"wall", {{"model", "adami"}}}});
  sph::Simulation sim(s, build_extruder(s));
  while (sim.time() < kEnd_s) sim.step(kEnd_s);
  const sph::Particles& ps = sim.particles();
  double sum = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) sum += ps.vz[i];
  return sum / ps.n_fluid;
}

TEST(Conveying, RightHandedScrewConveysTowardPlusZAndLeftHandedTowardMinusZ) {
  const auto start = std::chrono::steady_clock::now();
  const double right = mean_axial_velocity_after_run("right");
  const double left = mean_axial_velocity_after_run("left");
  std::cout << "mean axial velocity after " << kEnd_s << " s: right " << right * 1e3
            << " mm/s, left " << left * 1e3 << " mm/s (flight pattern " << kPatternSpeed_m_s * 1e3
            << " mm/s); "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s wall\n";
  // A clear transport, not noise: a good part of the pattern's speed, never faster than it.
  EXPECT_GT(right, 0.25 * kPatternSpeed_m_s);
  EXPECT_LT(right, kPatternSpeed_m_s);
  EXPECT_LT(left, -0.25 * kPatternSpeed_m_s);
  EXPECT_GT(left, -kPatternSpeed_m_s);
  // The left-handed screw is the mirror image (z -> -z) of the right-handed one: opposite flows,
  // equal up to the run's sensitivity to rounding.
  EXPECT_NEAR(left, -right, 0.1 * std::abs(right));
}

}  // namespace
}  // namespace twinmix::geometry
