#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "solver/scene/parameter.h"

using namespace twinmix::scene;

TEST(Scene, EmptyGroupIsThePapersBaseCase) {
  const Resolution r = resolve({{"geometry", {{"element", "kneading"}}}});
  ASSERT_TRUE(r.ok()) << format_errors(r.errors);
  EXPECT_EQ(r.scene.geometry.element, Element::Kneading);
  EXPECT_EQ(r.scene.geometry.stagger_deg, 30);
  EXPECT_EQ(r.scene.geometry.length_mm, 75);
  EXPECT_EQ(r.scene.resolution.dp_mm, 0.75);
  EXPECT_EQ(r.scene.resolution.h_over_dp, 1.5);
  EXPECT_EQ(r.scene.fluid.viscosity_pa_s, 8.9e-4);
  EXPECT_EQ(r.scene.drive.omega_rad_s, 1.0);
  EXPECT_EQ(r.scene.time.end_s, 60);
  EXPECT_EQ(r.scene.geometry.sections.size(), 3u);
  // Every declared parameter appears in the resolved scene.
  for (const auto& p : parameters()) {
    const auto dot = p.path.find('.');
    EXPECT_TRUE(r.scene.resolved[p.path.substr(0, dot)].contains(p.path.substr(dot + 1))) << p.path;
  }
}

TEST(Scene, ErrorsNameThePathAndTheReason) {
  const Resolution r = resolve({{"geometry", {{"element", "kneeding"}, {"gap_mm", "wide"}}},
                                {"fluid", {{"viscosity_pa_s", -1}, {"colour", 3}}},
                                {"extras", {}}});
  ASSERT_EQ(r.errors.size(), 5u) << format_errors(r.errors);
  const std::string all = format_errors(r.errors);
  EXPECT_NE(all.find("geometry.element: \"kneeding\" is not one of"), std::string::npos) << all;
  EXPECT_NE(all.find("geometry.gap_mm: expected a number, got string"), std::string::npos) << all;
  EXPECT_NE(all.find("fluid.viscosity_pa_s: -1 is out of range [0, 1e+06] Pa s"), std::string::npos) << all;
  EXPECT_NE(all.find("fluid.colour: unknown key"), std::string::npos) << all;
  EXPECT_NE(all.find("extras: unknown group"), std::string::npos) << all;
}

TEST(Scene, MalformedJsonAndWrongShapes) {
  EXPECT_EQ(resolve_text("{\"geometry\": ").errors.at(0).path, "");
  EXPECT_NE(resolve_text("{\"geometry\": ").errors.at(0).reason.find("malformed JSON"), std::string::npos);
  EXPECT_FALSE(resolve_text("[1, 2]").ok());
  EXPECT_FALSE(resolve_text("{\"geometry\": 3}").ok());
  EXPECT_FALSE(resolve_text("{\"fluid\": {\"fill_fraction\": 1e400}}").ok());
  EXPECT_FALSE(resolve_text("{\"fluid\": {\"fill_fraction\": 0}}").ok());
  EXPECT_FALSE(resolve_text("{\"wall\": {\"layers\": 2.5}}").ok());
}

TEST(Scene, SectionsAreChecked) {
  const Resolution r = resolve(
      {{"geometry", {{"element", "combined"}, {"sections", {{{"element", "screw"}, {"length_mm", -3}, {"pitch", 1}}}}}}});
  const std::string all = format_errors(r.errors);
  EXPECT_NE(all.find("geometry.sections[0].length_mm"), std::string::npos) << all;
  EXPECT_NE(all.find("geometry.sections[0].pitch: unknown key"), std::string::npos) << all;
}

// The wall background pressure acts in the Adami dummies' pairs: with the single layer it is
// refused, naming the field, rather than ignored.
TEST(Scene, TheWallBackgroundPressureNeedsTheAdamiWalls) {
  const Resolution single = resolve({{"wall", {{"model", "monaghan"}, {"background_pressure_over_b", 0.07}}}});
  ASSERT_EQ(single.errors.size(), 1u) << format_errors(single.errors);
  EXPECT_EQ(single.errors[0].path, "wall.background_pressure_over_b");
  EXPECT_TRUE(resolve({{"wall", {{"model", "adami"}, {"background_pressure_over_b", 0.07}}}}).ok());
  // eq. (W2) fades the term: without the term it is refused, naming its field
  const Resolution unfaded = resolve({{"wall", {{"background_pressure_faded", true}}}});
  ASSERT_EQ(unfaded.errors.size(), 1u);
  EXPECT_EQ(unfaded.errors[0].path, "wall.background_pressure_faded");
  EXPECT_TRUE(resolve({{"wall", {{"background_pressure_over_b", 0.07}, {"background_pressure_faded", true}}}}).ok());
  EXPECT_TRUE(resolve({{"wall", {{"model", "monaghan"}}}}).ok());
}

TEST(Scene, MarkdownTableListsEveryParameter) {
  const std::string md = parameters_markdown();
  for (const auto& p : parameters()) EXPECT_NE(md.find("`" + p.path + "`"), std::string::npos);
}

TEST(Scene, DocsTableIsCurrent) {
  // docs/scene.md embeds parameters_markdown(); regenerate it with `twinmix scene --doc`.
  std::ifstream in(std::string(TWINMIX_SOURCE_DIR) + "/docs/scene.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(parameters_markdown()), std::string::npos)
      << "docs/scene.md is out of date: regenerate the table with `twinmix scene --doc`";
}

// Snapshots are written at outputs only: a time between two outputs or after the end is refused
// with both neighbours named, never moved silently (issue 22).
TEST(Scene, SnapshotTimesMustBeOutputTimes) {
  const Resolution ok = resolve({{"time", {{"end_s", 1.0}, {"output_every_s", 0.25}}},
                                 {"analysis", {{"snapshot_times_s", {0.0, 0.25, 0.5, 1.0}}}}});
  EXPECT_TRUE(ok.ok()) << format_errors(ok.errors);
  const Resolution bad = resolve({{"time", {{"end_s", 1.0}, {"output_every_s", 0.5}}},
                                  {"analysis", {{"snapshot_times_s", {0.0, 0.13, 0.7, 2.0}}}}});
  ASSERT_EQ(bad.errors.size(), 3u) << format_errors(bad.errors);
  EXPECT_EQ(bad.errors[0].path, "analysis.snapshot_times_s[1]");
  EXPECT_NE(bad.errors[0].reason.find("not an output time"), std::string::npos);
  EXPECT_NE(bad.errors[0].reason.find("nearest: 0 s and 0.5 s"), std::string::npos) << bad.errors[0].reason;
  EXPECT_NE(bad.errors[1].reason.find("nearest: 0.5 s and 1 s"), std::string::npos) << bad.errors[1].reason;
  EXPECT_NE(bad.errors[2].reason.find("after time.end_s = 1 s"), std::string::npos) << bad.errors[2].reason;
  // The end is an output even when it is no multiple of the interval.
  EXPECT_TRUE(resolve({{"time", {{"end_s", 0.7}, {"output_every_s", 0.5}}},
                       {"analysis", {{"snapshot_times_s", {0.7}}}}})
                  .ok());
}
