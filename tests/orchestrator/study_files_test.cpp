// The shipped study files (studies/*.json): every one expands at each of its tiers, and the
// paper's have the tiers, resolutions and pairs their claims need.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "orchestrator/study/study.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

const std::filesystem::path kStudies = std::filesystem::path(TWINMIX_SOURCE_DIR) / "studies";
const char* const kTiers[] = {"smoke", "reduced", "paper"};

ExpandedStudy expand_file(const std::string& name, const std::string& tier) {
  return expand_study_text(testing::read_text(kStudies / (name + ".json")), tier);
}

const char* const kPaperStudies[] = {"fig05", "fig09", "fig10", "fig11", "fig12",
                                     "fig13", "fig15", "fig17", "fig20", "convergence"};

// Every shipped study file (the paper's and any other) expands at each of its tiers.
TEST(StudyFiles, EveryFileExpandsAtEachOfItsTiersWithoutErrors) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kStudies)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const json spec = json::parse(testing::read_text(entry.path()));
    const json declared = spec.value("tiers", json::object());
    std::vector<std::string> tiers;
    for (const auto& [tier, overrides] : declared.items()) tiers.push_back(tier);
    for (const auto& tier : tiers) {
      const ExpandedStudy study = expand_study(spec, tier);
      EXPECT_TRUE(study.ok()) << entry.path() << " [" << tier << "]\n"
                              << format_study_errors(study.errors);
      EXPECT_FALSE(study.points.empty()) << entry.path();
    }
  }
  EXPECT_GE(files, std::size(kPaperStudies));
}

TEST(StudyFiles, ThePapersStudiesHaveTheThreeTiersAndTheirNames) {
  for (const char* name : kPaperStudies) {
    const json spec = json::parse(testing::read_text(kStudies / (std::string(name) + ".json")));
    EXPECT_EQ(spec["name"], name);
    for (const char* tier : kTiers) {
      EXPECT_TRUE(spec["tiers"].contains(tier)) << name << " lacks tier " << tier;
      EXPECT_TRUE(expand_study(spec, tier).ok()) << name << " [" << tier << "]";
    }
  }
}

TEST(StudyFiles, PaperTierIsThePapersResolutionAndTime) {
  for (const std::string name : {"fig05", "fig09", "fig10", "fig11", "fig12", "fig13", "fig15",
                                 "fig17", "fig20"}) {
    const ExpandedStudy study = expand_file(name, "paper");
    ASSERT_TRUE(study.ok()) << name;
    for (const auto& point : study.points) {
      EXPECT_DOUBLE_EQ(point.scene["resolution"]["dp_mm"].get<double>(), 0.75) << name;
      EXPECT_DOUBLE_EQ(point.scene["time"]["end_s"].get<double>(), 60) << name;
      EXPECT_DOUBLE_EQ(point.scene["stability"]["max_density_deviation"].get<double>(), 0.1)
          << name << ": the paper tier keeps the default stability bound";
      EXPECT_DOUBLE_EQ(point.scene["fluid"]["sound_speed_m_s"].get<double>(), 0) << name;
    }
  }
}

TEST(StudyFiles, Fig20ComparesForwardAndReversedBlocksOfEqualLengths) {
  const ExpandedStudy study = expand_file("fig20", "paper");
  ASSERT_TRUE(study.ok());
  ASSERT_EQ(study.points.size(), 2u);
  const json& a = study.points[0].scene["geometry"]["sections"];
  const json& b = study.points[1].scene["geometry"]["sections"];
  EXPECT_EQ(a[1]["stagger_deg"], 30);
  EXPECT_EQ(b[1]["stagger_deg"], -30);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a[i]["length_mm"], b[i]["length_mm"]);
  EXPECT_DOUBLE_EQ(study.points[0].scene["fluid"]["fill_fraction"].get<double>(), 0.5);
}

}  // namespace
}  // namespace twinmix::orchestrator
