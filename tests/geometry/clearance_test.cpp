// The clearance analysis (solver/analysis/clearance_analysis.h) on hand-placed fluid particles in
// the paper's kneading block: one on a tip's land, one in the intermeshing gap, one in a channel;
// and a particle that crosses from the left bore to the right.
#include "solver/analysis/clearance_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/extruder_geometry.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

using nlohmann::json;

constexpr double kDp = 3e-3, kRho = 1000, kMass = kRho * kDp * kDp * kDp;

double impeller_distance(const ExtruderGeometry& g, const Eigen::Vector3d& p) {
  return std::min(g.body_signed_distance(kLeftImpellerBody, p, 0),
                  g.body_signed_distance(kRightImpellerBody, p, 0));
}

// The first point (scanning the angle about the left axis at radius R_t + c/2, z = 1 mm) over a
// tip's land: within c of both the barrel and the impeller.
Eigen::Vector3d over_a_tip(const ExtruderGeometry& g) {
  const double r = g.profile().tip_radius_m() + g.tip_clearance_m() / 2;
  for (int k = 0; k < 3600; ++k) {
    const double th = M_PI / 2 + k * 2 * M_PI / 3600;  // from the top: away from the intermesh
    const Eigen::Vector3d p(-g.centre_distance_m() / 2 + r * std::cos(th), r * std::sin(th), 1e-3);
    if (std::cos(th) > 0) continue;  // the half of the left bore that faces the intermesh
    const double di = impeller_distance(g, p), db = g.body_signed_distance(kBarrelBody, p, 0);
    if (di > 0 && di < 0.6 * g.tip_clearance_m() && db > 0 && db <= g.tip_clearance_m()) return p;
  }
  ADD_FAILURE() << "no tip land found";
  return {};
}

// A point on the line of centres (y = 0) within the gap g of both impellers.
Eigen::Vector3d in_the_intermesh(const ExtruderGeometry& g) {
  for (int k = -2000; k <= 2000; ++k) {
    const Eigen::Vector3d p(k * 1e-5, 0, 1e-3);
    const double dl = g.body_signed_distance(kLeftImpellerBody, p, 0);
    const double dr = g.body_signed_distance(kRightImpellerBody, p, 0);
    if (dl > 0 && dr > 0 && dl <= g.gap_m() && dr <= g.gap_m()) return p;
  }
  ADD_FAILURE() << "no intermeshing gap found";
  return {};
}

sph::Setup fluid_at(const std::vector<Eigen::Vector3d>& points) {
  sph::Setup s;
  s.domain.lo = {-0.06, -0.04, 0};
  s.domain.hi = {0.06, 0.04, 0.075};
  s.domain.periodic = {false, false, true};
  for (const auto& p : points) s.particles.add_fluid(p.x(), p.y(), p.z(), kMass, kRho);
  s.particles.finalise();
  return s;
}

json clearances_of(analysis::ClearanceAnalysis& a, const sph::Simulation& sim) {
  a.at_output(sim);
  io::RunResult result;
  a.finish(sim, result, "");
  return result.diagnostics["clearances"];
}

TEST(Clearances, ATipLandAnIntermeshAndAChannelParticleAreToldApart) {
  const scene::Scene scene = testing::on_lattice({{"geometry", {{"element", "kneading"}}},
                                                  {"resolution", {{"dp_mm", kDp * 1e3}}}});
  const ExtruderGeometry g(scene);
  const Eigen::Vector3d tip = over_a_tip(g), mesh = in_the_intermesh(g);
  // Half-way between the left root and the barrel, straight down from the left axis.
  const Eigen::Vector3d channel(-g.centre_distance_m() / 2, -0.02, 1e-3);
  ASSERT_GT(impeller_distance(g, channel), g.tip_clearance_m());
  const sph::Simulation sim(scene, fluid_at({tip, mesh, channel}));
  analysis::ClearanceAnalysis a(scene, sim);
  const json c = clearances_of(a, sim);
  ASSERT_GT(a.tip_region_volume_m3(), 0);
  EXPECT_NEAR(c["tip_fluid_fraction"][0].get<double>(), kDp * kDp * kDp / a.tip_region_volume_m3(),
              1e-12);
  EXPECT_EQ(c["intermesh_fluid_particles"][0], 1);
  EXPECT_DOUBLE_EQ(c["tip_clearance_mm"].get<double>(), g.tip_clearance_m() * 1e3);
  // The tip region's volume is a thin shell of thickness c over part of both bores' lengths: less
  // than the whole annulus R_t < r < R_b of both bores.
  const double rb = g.barrel().bore_radius_m(), rt = g.profile().tip_radius_m();
  EXPECT_LT(a.tip_region_volume_m3(), 2 * M_PI * (rb * rb - rt * rt) * g.length_m());
}

TEST(Clearances, AParticleThatChangesBoreIsCountedOnceByDirection) {
  const scene::Scene scene = testing::on_lattice({{"geometry", {{"element", "kneading"}}},
                                                  {"resolution", {{"dp_mm", kDp * 1e3}}}});
  const Eigen::Vector3d left(-0.02, 0.02, 0.01), right(0.02, 0.02, 0.01), middle(1e-3, 0.02, 0.01);
  const sph::Simulation before(scene, fluid_at({left, left}));
  analysis::ClearanceAnalysis a(scene, before);
  a.at_output(before);
  // The first particle crosses; the second moves into the slab |x| < dp and keeps its bore.
  const sph::Simulation after(scene, fluid_at({right, middle}));
  analysis::ClearanceAnalysis b(scene, after);
  b.restore(a.state());
  const json c = clearances_of(b, after);
  EXPECT_EQ(c["bore_changes_to_right"], 1);
  EXPECT_EQ(c["bore_changes_to_left"], 0);
  ASSERT_EQ(c["t_s"].size(), 2u);
}

TEST(Clearances, AParticlePassingATipIsCountedByItsDirection) {
  const scene::Scene scene = testing::on_lattice({{"geometry", {{"element", "screw"}}},
                                                  {"resolution", {{"dp_mm", kDp * 1e3}}}});
  const ExtruderGeometry g(scene);
  const Impeller& left = g.impeller(0);
  const double z = 0.01, r = 0.022;
  // Just short of the tip line at pi in the left impeller's slice frame, then just past it.
  auto at = [&](double phi) {
    const double th = phi + left.slice_angle_rad(z, 0);
    return Eigen::Vector3d(left.axis().x() + r * std::cos(th), left.axis().y() + r * std::sin(th), z);
  };
  ASSERT_LT(at(M_PI).x(), -0.01);  // well inside the left bore
  const sph::Simulation before(scene, fluid_at({at(M_PI - 0.1), at(M_PI + 0.1), at(0.5)}));
  analysis::ClearanceAnalysis a(scene, before);
  a.at_output(before);
  const sph::Simulation after(scene, fluid_at({at(M_PI + 0.1), at(M_PI - 0.1), at(0.7)}));
  analysis::ClearanceAnalysis b(scene, after);
  b.restore(a.state());
  const json c = clearances_of(b, after);
  EXPECT_EQ(c["over_tips_ahead"], 1);   // the first, with the turn
  EXPECT_EQ(c["over_tips_behind"], 1);  // the second, against it; the third stays in its channel
  EXPECT_EQ(c["bore_changes_to_right"], 0);
}

}  // namespace
}  // namespace twinmix::geometry
