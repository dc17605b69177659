// check_extruder: periodicity, whole discs, consistent radii, resolution.
#include <gtest/gtest.h>

#include "solver/geometry/axial_layout.h"
#include "solver/geometry/extruder.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

using nlohmann::json;
using testing::resolved;

std::vector<scene::Error> check(const json& geometry, const json& more = json::object()) {
  json user = more;
  user["geometry"] = geometry;
  return check_extruder(resolved(user));
}

bool has(const std::vector<scene::Error>& errors, const std::string& path,
         const std::string& text = "") {
  for (const auto& e : errors) {
    if (e.path == path && e.reason.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(CheckExtruder, PaperGeometriesAreAccepted) {
  for (const char* element : {"screw", "kneading", "combined"}) {
    const auto errors = check({{"element", element}});
    EXPECT_TRUE(errors.empty()) << element << ": " << scene::format_errors(errors);
  }
}

TEST(CheckExtruder, StaggerOf45DegOver75MmIsRefusedNamingTheNearestPeriodicLengths) {
  const auto errors = check({{"element", "kneading"}, {"stagger_deg", 45}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, "geometry.stagger_deg");
  EXPECT_NE(errors[0].reason.find("non-periodic over 75 mm"), std::string::npos)
      << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("50 mm and 100 mm"), std::string::npos) << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("270 deg"), std::string::npos) << errors[0].reason;
  EXPECT_NE(errors[0].reason.find("geometry.accept_seam"), std::string::npos);
}

TEST(CheckExtruder, Staggers30_60_90AndReversedAreAccepted) {
  for (double beta : {30.0, 60.0, 90.0, -30.0, -60.0}) {
    const auto errors = check({{"element", "kneading"}, {"stagger_deg", beta}});
    EXPECT_TRUE(errors.empty()) << beta << ": " << scene::format_errors(errors);
  }
}

TEST(CheckExtruder, AcceptSeamLetsANonPeriodicBlockThroughWithAWarning) {
  const scene::Scene s =
      resolved({{"geometry", {{"element", "kneading"}, {"stagger_deg", 45}, {"accept_seam", true}}},
                {"resolution", {{"dp_mm", 2.5}}}});
  EXPECT_TRUE(check_extruder(s).empty());
  const sph::Setup setup = build_extruder(s);
  bool warned = false;
  for (const auto& w : setup.warnings) warned = warned || w.rfind("geometry.accept_seam", 0) == 0;
  EXPECT_TRUE(warned);
}

TEST(CheckExtruder, ScrewLengthMustBeAMultipleOfHalfTheLead) {
  const auto errors = check({{"element", "screw"}, {"length_mm", 70}});
  ASSERT_TRUE(has(errors, "geometry.length_mm", "50 mm and 75 mm")) << scene::format_errors(errors);
  EXPECT_TRUE(has(errors, "geometry.length_mm", "504 deg"));
  EXPECT_TRUE(check({{"element", "screw"}, {"length_mm", 100}}).empty());
  EXPECT_TRUE(
      has(check({{"element", "screw"}, {"lead_mm", 60}}), "geometry.length_mm", "60 mm and 90 mm"));
  EXPECT_TRUE(check({{"element", "screw"}, {"lead_mm", 60}, {"length_mm", 90}}).empty());
  EXPECT_TRUE(check({{"element", "screw"}, {"handedness", "left"}}).empty());
}

TEST(CheckExtruder, CombinedTwistIsCountedWithEveryJoin) {
  // Figure 2: 480 + 300 + 480 = 1260 deg = 7 x 180 (to the paper's 0.01 mm rounding).
  const AxialLayout layout(
      section_specs(resolved({{"geometry", {{"element", "combined"}}}}).geometry));
  EXPECT_NEAR(-layout.total_phase_change_rad() * 180 / M_PI, 1260, 0.1);
  const auto errors =
      check({{"element", "combined"},
             {"sections",
              json::array({{{"element", "screw"}, {"length_mm", 66.67}},
                           {{"element", "kneading"}, {"length_mm", 137.5}, {"stagger_deg", 45}},
                           {{"element", "screw"}, {"length_mm", 66.67}}})}});
  ASSERT_TRUE(has(errors, "geometry.sections", "geometry.sections[2]"))
      << scene::format_errors(errors);
  // 480 + 450 + 480 = 1410 deg: 30 deg short of 1440 or 150 past 1260; one screw turn of 180 deg
  // takes 25 mm, so the last screw section would be 66.67 - 20.83 or 66.67 + 4.17 mm.
  EXPECT_TRUE(has(errors, "geometry.sections", "45.83")) << scene::format_errors(errors);
  EXPECT_TRUE(has(errors, "geometry.sections", "70.83")) << scene::format_errors(errors);
}

TEST(CheckExtruder, KneadingSectionsHoldWholeDiscs) {
  EXPECT_TRUE(has(check({{"element", "kneading"}, {"length_mm", 80}}), "geometry.length_mm",
                  "75 mm or 87.5 mm"));
  EXPECT_TRUE(
      has(check({{"element", "combined"},
                 {"sections", json::array({{{"element", "kneading"}, {"length_mm", 80}}})}}),
          "geometry.sections[0].length_mm"));
}

TEST(CheckExtruder, RadiiMustMakeASelfWipingPairInABarrel) {
  EXPECT_TRUE(
      has(check({{"element", "screw"}, {"root_radius_mm", 25}}), "geometry.root_radius_mm"));
  EXPECT_TRUE(has(check({{"element", "screw"}, {"root_radius_mm", 10}}), "geometry.root_radius_mm",
                  "sqrt(2) - 1"));
  EXPECT_TRUE(
      has(check({{"element", "screw"}, {"barrel_radius_mm", 25}}), "geometry.barrel_radius_mm"));
  EXPECT_TRUE(has(check({{"element", "screw"}, {"gap_mm", 20}}), "geometry.gap_mm"));
}

TEST(CheckExtruder, ResolutionMustFitTheGeometry) {
  EXPECT_TRUE(
      has(check({{"element", "screw"}, {"length_mm", 25}}, {{"resolution", {{"dp_mm", 3}}}}),
          "geometry.length_mm", "neighbour cells"));
  EXPECT_TRUE(has(check({{"element", "screw"}},
                        {{"resolution", {{"dp_mm", 6}}}, {"wall", {{"model", "adami"}}}}),
                  "wall.layers"));
  EXPECT_TRUE(check({{"element", "screw"}},
                    {{"resolution", {{"dp_mm", 6}}}, {"wall", {{"model", "monaghan"}}}})
                  .empty());
}

TEST(CheckExtruder, FullFillNeedsACharacteristicSpeed) {
  EXPECT_TRUE(
      has(check({{"element", "screw"}}, {{"drive", {{"omega_rad_s", 0}}}}), "drive.omega_rad_s"));
  EXPECT_TRUE(check({{"element", "screw"}},
                    {{"drive", {{"omega_rad_s", 0}}}, {"fluid", {{"fill_fraction", 0.5}}}})
                  .empty());
}

}  // namespace
}  // namespace twinmix::geometry
