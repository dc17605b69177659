// Study files: designs, ranges and tiers expand into validated scenes; a bad study is refused
// whole with every error located in the study file and in the scene.
#include "orchestrator/study/study.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using testing::channel_grid_study;
using testing::channel_scene;

const StudyError* find_error(const ExpandedStudy& s, const std::string& study_path) {
  for (const auto& e : s.errors) {
    if (e.study_path == study_path) return &e;
  }
  return nullptr;
}

TEST(Study, GridOfThreeByTwoGivesSixDistinctRuns) {
  const ExpandedStudy s = expand_study(channel_grid_study(), "");
  ASSERT_TRUE(s.ok()) << format_study_errors(s.errors);
  ASSERT_EQ(s.points.size(), 6u);
  std::set<std::string> ids;
  std::set<std::pair<double, double>> combos;
  for (const auto& p : s.points) {
    ids.insert(p.run_id);
    combos.emplace(p.parameters["fluid.viscosity_pa_s"].get<double>(),
                   p.parameters["drive.wall_speed_m_s"].get<double>());
    EXPECT_EQ(p.scene["fluid"]["viscosity_pa_s"], p.parameters["fluid.viscosity_pa_s"]);
    EXPECT_EQ(p.scene["time"]["cfl"], 0.5);  // defaults filled in
  }
  EXPECT_EQ(ids.size(), 6u);
  EXPECT_EQ(combos.size(), 6u);
  // Axes in alphabetical order, the last fastest.
  EXPECT_EQ(s.points[0].parameters["drive.wall_speed_m_s"], 2.5e-5);
  EXPECT_EQ(s.points[1].parameters["fluid.viscosity_pa_s"], 2e-3);
  EXPECT_EQ(s.parameter_names,
            (std::vector<std::string>{"drive.wall_speed_m_s", "fluid.viscosity_pa_s"}));
  EXPECT_EQ(s.study_id.size(), 16u);
  EXPECT_EQ(expand_study(channel_grid_study(), "").study_id, s.study_id);
}

TEST(Study, ZipPairsValuesAndListTakesPoints) {
  json zip = channel_grid_study();
  zip["design"] = "zip";
  zip["axes"]["drive.wall_speed_m_s"] = {1e-5, 2e-5, 3e-5};
  const ExpandedStudy z = expand_study(zip, "");
  ASSERT_TRUE(z.ok()) << format_study_errors(z.errors);
  ASSERT_EQ(z.points.size(), 3u);
  EXPECT_EQ(z.points[2].parameters["drive.wall_speed_m_s"], 3e-5);
  EXPECT_EQ(z.points[2].parameters["fluid.viscosity_pa_s"], 3e-3);

  zip["axes"]["drive.wall_speed_m_s"] = {1e-5};
  const ExpandedStudy bad = expand_study(zip, "");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.errors[0].reason.find("one length"), std::string::npos);

  const json list = {{"name", "list"},
                     {"base", channel_scene()},
                     {"points",
                      {{{"fluid.viscosity_pa_s", 1e-3}},
                       {{"fluid.viscosity_pa_s", 2e-3}, {"drive.wall_speed_m_s", 1e-5}}}}};
  const ExpandedStudy l = expand_study(list, "");
  ASSERT_TRUE(l.ok()) << format_study_errors(l.errors);
  ASSERT_EQ(l.points.size(), 2u);
  EXPECT_EQ(l.points[1].scene["drive"]["wall_speed_m_s"], 1e-5);
  EXPECT_EQ(l.points[0].scene["drive"]["wall_speed_m_s"], 2.5e-5);  // from the base
}

TEST(Study, RangesIncludeBothEndsAndKeepIntegersIntegral) {
  json spec = {{"name", "range"},
               {"base", channel_scene()},
               {"axes",
                {{"fluid.viscosity_pa_s", {{"start", 1e-3}, {"stop", 3e-3}, {"count", 5}}},
                 {"wall.layers", {{"start", 2}, {"stop", 4}, {"count", 3}}}}}};
  const ExpandedStudy s = expand_study(spec, "");
  ASSERT_TRUE(s.ok()) << format_study_errors(s.errors);
  ASSERT_EQ(s.points.size(), 15u);
  EXPECT_EQ(s.points.front().parameters["fluid.viscosity_pa_s"], 1e-3);
  EXPECT_EQ(s.points.back().parameters["fluid.viscosity_pa_s"], 3e-3);  // exactly the stop
  EXPECT_TRUE(s.points[1].parameters["wall.layers"].is_number_integer());
  EXPECT_EQ(s.points[1].scene["wall"]["layers"], 3);

  spec["axes"]["fluid.viscosity_pa_s"] = {{"start", 1}, {"stop", 2}, {"count", 0}, {"step", 1}};
  const ExpandedStudy bad = expand_study(spec, "");
  EXPECT_NE(find_error(bad, R"(axes["fluid.viscosity_pa_s"].count)"), nullptr);
  EXPECT_NE(find_error(bad, R"(axes["fluid.viscosity_pa_s"].step)"), nullptr);
}

TEST(Study, TiersOverrideTheBaseAndAreChosenByName) {
  json spec = channel_grid_study();
  spec["tiers"] = {{"smoke", {{"time.end_s", 0.02}, {"resolution.dp_mm", 0.125}}},
                   {"paper", {{"time.end_s", 1.0}}}};
  const ExpandedStudy smoke = expand_study(spec, "smoke");
  ASSERT_TRUE(smoke.ok()) << format_study_errors(smoke.errors);
  EXPECT_EQ(smoke.points[0].scene["time"]["end_s"], 0.02);
  EXPECT_EQ(smoke.points[0].scene["resolution"]["dp_mm"], 0.125);
  const ExpandedStudy none = expand_study(spec, "");
  EXPECT_EQ(none.points[0].scene["time"]["end_s"], 0.05);
  EXPECT_NE(smoke.study_id, none.study_id);
  EXPECT_NE(smoke.points[0].run_id, none.points[0].run_id);

  const ExpandedStudy unknown = expand_study(spec, "huge");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.errors[0].reason.find("paper, smoke"), std::string::npos);

  spec["tiers"]["smoke"]["fluid.viscosity_pa_s"] = 1.0;  // also an axis
  const ExpandedStudy clash = expand_study(spec, "smoke");
  ASSERT_FALSE(clash.ok());
  EXPECT_NE(find_error(clash, R"(tiers["smoke"]["fluid.viscosity_pa_s"])"), nullptr);
}

TEST(Study, InvalidStudyListsEveryErrorWithStudyAndScenePaths) {
  const json spec = json::parse(R"({
    "name": "bad",
    "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 4.0}},
    "axes": {"geometry.stagger_deg": [30, 45],
             "fluid.fill_fraction": [1.0, 1.5],
             "geometry.stagger_dgs": [1]}})");
  const ExpandedStudy s = expand_study(spec, "");
  ASSERT_FALSE(s.ok());
  EXPECT_TRUE(s.points.empty());
  EXPECT_TRUE(s.study_id.empty());
  ASSERT_EQ(s.errors.size(), 3u) << format_study_errors(s.errors);

  const StudyError* unknown = find_error(s, R"(axes["geometry.stagger_dgs"])");
  ASSERT_NE(unknown, nullptr) << format_study_errors(s.errors);
  EXPECT_EQ(unknown->reason, "unknown scene parameter");

  const StudyError* range = find_error(s, R"(axes["fluid.fill_fraction"][1])");
  ASSERT_NE(range, nullptr) << format_study_errors(s.errors);
  EXPECT_EQ(range->scene_path, "fluid.fill_fraction");
  EXPECT_NE(range->reason.find("out of range"), std::string::npos);
  EXPECT_EQ(range->points, (std::vector<std::size_t>{2, 3}));

  const StudyError* seam = find_error(s, R"(axes["geometry.stagger_deg"][1])");
  ASSERT_NE(seam, nullptr) << format_study_errors(s.errors);
  EXPECT_EQ(seam->scene_path, "geometry.stagger_deg");
  EXPECT_NE(seam->reason.find("non-periodic"), std::string::npos);
  EXPECT_EQ(seam->points, (std::vector<std::size_t>{1}));
}

TEST(Study, ErrorsInTheBaseAndTheFileItself) {
  json spec = channel_grid_study();
  spec["base"]["fluid"]["viscosity_pa_s"] = "thick";
  spec["colour"] = "blue";
  const ExpandedStudy s = expand_study(spec, "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(find_error(s, "colour"), nullptr);
  // The base value is overridden by the axis in every point: no error from it...
  EXPECT_EQ(s.errors.size(), 1u) << format_study_errors(s.errors);
  spec["base"]["fluid"]["density_kg_m3"] = -1;
  const ExpandedStudy t = expand_study(spec, "");
  const StudyError* base = find_error(t, "base.fluid.density_kg_m3");
  ASSERT_NE(base, nullptr) << format_study_errors(t.errors);
  EXPECT_EQ(base->points.size(), 6u);  // one error, listing the points it concerns

  EXPECT_FALSE(expand_study_text("{\"name\": ", "").ok());
  EXPECT_FALSE(expand_study(json::array(), "").ok());
  EXPECT_FALSE(expand_study({{"name", "x"}, {"base", channel_scene()}}, "").ok());  // no axes
}

TEST(Study, OversizedDesignsAreRefusedNotExpanded) {
  json spec = {{"name", "huge"}, {"base", channel_scene()}};
  spec["axes"]["fluid.viscosity_pa_s"] = {{"start", 1e-3}, {"stop", 1}, {"count", 1000}};
  spec["axes"]["drive.wall_speed_m_s"] = {{"start", 0}, {"stop", 1e-3}, {"count", 1000}};
  const ExpandedStudy s = expand_study(spec, "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.errors[0].reason.find("more than"), std::string::npos);
}

TEST(Study, DuplicatePointsShareOneRunAndSayWhy) {
  const json list = {
      {"name", "dup"},
      {"base", channel_scene()},
      {"points", {{{"fluid.viscosity_pa_s", 1e-3}}, {{"fluid.viscosity_pa_s", 0.001}}}}};
  const ExpandedStudy s = expand_study(list, "");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.points[0].run_id, s.points[1].run_id);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].reason.find("same scene as point 0"), std::string::npos);
}

}  // namespace
}  // namespace twinmix::orchestrator
