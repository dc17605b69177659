// Viscous-dominated runs (issue 9): at 1 and 10 Pa s the time step of eq. (7) must be set by its
// viscous term without any setting, and the Couette start-up must match its series solution as
// well as the water-like validation case does. The channel is scaled so that the flow is the
// validation case's in dimensionless form (dp = H / 10, t nu / H^2 = 0.3), at a Reynolds number
// rho U H / mu of 0.1 and 0.01: the threshold of the water-like case (1 % L2, issue 2) applies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "solver/validation/analytic.h"
#include "solver/validation/flow_geometry.h"

namespace twinmix {
namespace {

using nlohmann::json;

constexpr double kHeight_mm = 10.0;
constexpr double kWallSpeed_m_s = 0.01;
constexpr double kDensity_kg_m3 = 1000;
constexpr double kViscousTimes = 0.3;  // t nu / H^2, as in the validation case

class ViscousLimit : public ::testing::TestWithParam<double> {};

TEST_P(ViscousLimit, TimeStepIsViscousAndCouetteMatches) {
  const double mu = GetParam(), H = kHeight_mm * 1e-3, nu = mu / kDensity_kg_m3;
  const double end_s = kViscousTimes * H * H / nu;
  const json user = {
      {"geometry", {{"element", "channel"}, {"channel_height_mm", kHeight_mm}}},
      {"fluid", {{"viscosity_pa_s", mu}, {"density_kg_m3", kDensity_kg_m3}}},
      {"drive", {{"wall_speed_m_s", kWallSpeed_m_s}}},
      {"resolution", {{"dp_mm", kHeight_mm / 10}}},
      {"time", {{"end_s", end_s}, {"output_every_s", end_s}}},
      {"analysis", {{"mixing", false}}}};
  const scene::Resolution r = scene::resolve(user);
  ASSERT_TRUE(r.ok()) << scene::format_errors(r.errors);
  ASSERT_LT(kDensity_kg_m3 * kWallSpeed_m_s * H / mu, 0.2);  // Re << 1
  sph::Simulation sim(r.scene, validation::build_channel(r.scene));
  const sph::Constants& k = sim.constants();
  double dt_min = 1e300, dt_max = 0;
  while (sim.time() < end_s) {
    sim.step(end_s);
    if (sim.time() >= end_s) break;  // the last step is clipped to the end time
    dt_min = std::min(dt_min, sim.last_dt()), dt_max = std::max(dt_max, sim.last_dt());
  }
  // eq. (7) without its sound term: cfl h^2 rho / (2 xi mu). The sound speed c = 10 U adds less
  // than 2 %, and the acoustic limit alone, cfl h / c, is 70 (1 Pa s) to 700 times longer.
  const double viscous_dt = k.cfl * k.h_m * k.h_m * kDensity_kg_m3 / (2 * k.viscosity.xi * mu);
  EXPECT_GT(k.cfl * k.h_m / k.c_m_s, 50 * viscous_dt);
  EXPECT_NEAR(dt_max / viscous_dt, 1, 0.03);
  EXPECT_NEAR(dt_min / viscous_dt, 1, 0.03);

  const sph::Particles& ps = sim.particles();
  double err2 = 0, ref2 = 0, rho_dev = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double exact = validation::couette_u(ps.y[i], sim.time(), H, kWallSpeed_m_s, nu);
    err2 += std::pow(ps.vx[i] - exact, 2) + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i];
    ref2 += exact * exact;
    rho_dev = std::max(rho_dev, std::abs(ps.rho[i] / kDensity_kg_m3 - 1));
  }
  const double l2 = std::sqrt(err2 / ref2);
  RecordProperty("l2_error", std::to_string(l2));
  RecordProperty("steps", std::to_string(sim.steps()));
  std::cout << "[viscous] mu = " << mu << " Pa s: " << sim.steps() << " steps of "
            << viscous_dt << " s, L2 error " << l2 << ", max density deviation " << rho_dev
            << std::endl;
  EXPECT_LT(l2, 0.01);
  EXPECT_LT(rho_dev, 0.01);  // c = 10 V
}

INSTANTIATE_TEST_SUITE_P(Viscosities, ViscousLimit, ::testing::Values(1.0, 10.0),
                         [](const auto& info) {
                           return info.param == 1.0 ? std::string("mu_1_Pa_s")
                                                    : std::string("mu_10_Pa_s");
                         });

}  // namespace
}  // namespace twinmix
