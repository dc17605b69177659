// A still pool of water (issue 20) and the settled start that keeps it still (resolution.settle_s,
// docs/physics.md, "The settled start"), through the real run (run::run_scene) with every default.
// The bound is the issue's, not chosen here (the test repeats the measurement of
// docs/reliability.md, "With the settled start", and was written after it): the fastest fluid
// particle at t = 5 s below 1 % of the gravity-wave speed V that the scene derives (eq. 5's V of
// a partial fill); the density within the (V / c)^2 = 1 % that c = 10 V promises; no particle
// inside a solid.
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/reliability/run_and_read.h"

namespace twinmix {
namespace {

using nlohmann::json;

using testing::run_and_read;

// The fig15 screw (75 mm, lead 50 mm) half full of water, the impellers at rest.
json still_pool(double dp_mm, double end_s) {
  return {{"geometry", {{"element", "screw"}, {"length_mm", 75}}},
          {"fluid", {{"fill_fraction", 0.5}}},
          {"drive", {{"omega_rad_s", 0.0}}},
          {"resolution", {{"dp_mm", dp_mm}}},
          {"time", {{"end_s", end_s}}},
          {"analysis", {{"mixing", false}, {"clearances", false}}}};
}

// The settle runs before t = 0 and is recorded; the run's clock and step count start after it.
TEST(SettledStart, RunsBeforeTimeZeroAndIsRecorded) {
  json settled = still_pool(3.0, 0.02);
  settled["resolution"]["settle_s"] = 0.05;
  const json a = run_and_read(settled, "settle");
  ASSERT_EQ(a.at("status"), "completed") << a.dump();
  EXPECT_DOUBLE_EQ(a.at("time_s").get<double>(), 0.02);
  const json& s = a.at("diagnostics").at("settled_start");
  EXPECT_DOUBLE_EQ(s.at("settle_s").get<double>(), 0.05);
  EXPECT_GT(s.at("steps").get<long>(), a.at("steps").get<long>())
      << "0.05 s of settling takes more steps than the 0.02 s after it";

  json lattice = settled;
  lattice["resolution"]["settle_s"] = 0.0;
  const json b = run_and_read(lattice, "no-settle");
  EXPECT_FALSE(b.value("diagnostics", json::object()).contains("settled_start"));
  EXPECT_EQ(b.at("steps"), a.at("steps")) << "the same clock after t = 0";

  json full = still_pool(3.0, 0.02);
  full["fluid"]["fill_fraction"] = 1.0;
  full["drive"]["omega_rad_s"] = 1.0;
  const json c = run_and_read(full, "full");
  EXPECT_FALSE(c.value("diagnostics", json::object()).contains("settled_start"))
      << "a full fill has no free surface to settle";
}

TEST(StillPool, WaterAtDp3StaysStillWithEveryDefault) {
  const json r = run_and_read(still_pool(3.0, 5.0), "still-pool");
  ASSERT_EQ(r.at("status"), "completed") << r.value("error", "");
  const double V = r.at("constants").at("max_speed_m_s").get<double>();
  const double c = r.at("constants").at("sound_speed_m_s").get<double>();
  const json& e = r.at("error_indicators");
  const double fastest_at_end = e.at("final_max_speed_m_s").get<double>();
  std::cout << "[still pool] dp 3 mm, 5 s: fastest at 5 s " << fastest_at_end << " m/s = "
            << 100 * fastest_at_end / V << " % of V = " << V << " m/s; largest density deviation "
            << e.at("max_density_deviation").get<double>() << "; most inside "
            << e.at("max_particles_inside_solid").get<long>() << std::endl;
  EXPECT_LT(fastest_at_end, 0.01 * V);
  EXPECT_LT(e.at("max_density_deviation").get<double>(), (V / c) * (V / c));
  EXPECT_EQ(e.at("max_particles_inside_solid").get<long>(), 0);
}

}  // namespace
}  // namespace twinmix
