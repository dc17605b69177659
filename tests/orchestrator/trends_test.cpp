// The shipped study files (studies/*.json) and the trend checker (orchestrator/trends.h) on a
// synthetic store whose curves and diagnostics are made by hand, so that each verdict is known.
#include "orchestrator/trends.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iterator>

#include "orchestrator/store.h"
#include "orchestrator/study.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using testing::TempDir;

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

// --- the checker on hand-made results

// <M>(t) = m0 + (m1 - m0) t / t_end, sampled every 0.5 s.
std::vector<std::optional<double>> ramp(double m0, double m1, double t_end,
                                        std::vector<double>& t) {
  t.clear();
  std::vector<std::optional<double>> m;
  for (double s = 0; s <= t_end + 1e-9; s += 0.5) {
    t.push_back(s);
    m.push_back(m0 + (m1 - m0) * s / t_end);
  }
  return m;
}

RunResult result(double one_end, double two_end, double t_end, json diagnostics = json::object()) {
  RunResult r;
  r.status = RunStatus::Completed;
  r.mixing["one"] = ramp(0.1, one_end, t_end, r.t_s);
  r.mixing["two"] = ramp(0.1, two_end, t_end, r.t_s);
  r.diagnostics = std::move(diagnostics);
  r.wall_seconds = 1;
  return r;
}

json section(double peak_mm_s, double ftle_max, double axial_mm_s) {
  return {{"sections",
           {{{"z_mm", 37.5},
             {"peak_in_plane_speed_mm_s", peak_mm_s},
             {"ftle_max_1_s", ftle_max},
             {"ftle_window_s", {4.0, 6.0}},
             {"mean_axial_velocity_mm_s", axial_mm_s}}}}};
}

// Submits `name` at `tier` and completes each run with make(scene).
void run_study(Store& store, const std::string& name, const std::string& tier,
               const std::function<RunResult(const json& scene)>& make) {
  const ExpandedStudy study = expand_file(name, tier);
  ASSERT_TRUE(study.ok()) << format_study_errors(study.errors);
  store.submit(study, 1);
  while (auto claim = store.claim_next("test")) {
    ASSERT_TRUE(store.import_result(claim->run_id, claim->attempt, make(claim->scene), json::object()));
  }
}

const json& row(const json& report, const std::string& id) {
  for (const auto& r : report["claims"]) {
    if (r["id"] == id) return r;
  }
  throw std::runtime_error("no claim " + id);
}

std::string verdict(const json& report, const std::string& id) {
  return row(report, id)["verdict"].get<std::string>();
}

// fig09 as the paper describes it: screws slow and conveying, kneading fast and axial, the flow
// of Figure 6. `paper_like` false swaps the roles, so every fig09 claim must fail.
void fig09(Store& store, bool paper_like) {
  run_study(store, "fig09", "smoke", [&](const json& scene) {
    const bool screw = scene["geometry"]["element"] == "screw";
    if (screw == paper_like) return result(0.104, 0.108, 60, section(12, 0.15, 4.0));
    return result(0.88, 0.95, 60, section(36, 0.7, -3.0));
  });
}

TEST(Trends, PaperLikeResultsHoldAndSwappedResultsFail) {
  TempDir dir;
  {
    Store store(dir / "good.db");
    fig09(store, true);
    const json report = evaluate_trends(store, "smoke");
    for (const std::string id :
         {"kneading_faster_than_screws", "screws_below_0.11", "kneading_axial_dominant",
          "kneading_speed_3x_screw", "ftle_screw_vs_kneading", "screws_convey_plus_z"}) {
      EXPECT_EQ(verdict(report, id), kVerdictHolds) << id << ": " << row(report, id).dump();
    }
    // Volume Two of this ramp is 0.1 + 0.85 / 2 = 0.525 at 30 s: below the paper's 0.8.
    EXPECT_EQ(verdict(report, "kneading_reach_0.9"), kVerdictFails);
    EXPECT_NEAR(row(report, "kneading_speed_3x_screw")["measured"]["ratio"].get<double>(), 3.0,
                1e-12);
    EXPECT_EQ(verdict(report, "pitch_increases_mixing"), kVerdictNotRun);
    EXPECT_EQ(report["counts"]["not run"].get<int>() + report["counts"]["holds"].get<int>() +
                  report["counts"]["fails"].get<int>() + report["counts"]["inconclusive"].get<int>(),
              int(report["claims"].size()));
  }
  Store store(dir / "bad.db");
  fig09(store, false);
  const json report = evaluate_trends(store, "smoke");
  for (const std::string id : {"kneading_faster_than_screws", "screws_below_0.11",
                               "kneading_speed_3x_screw", "ftle_screw_vs_kneading",
                               "screws_convey_plus_z"}) {
    EXPECT_EQ(verdict(report, id), kVerdictFails) << id << ": " << row(report, id).dump();
  }
  EXPECT_EQ(verdict(report, "kneading_reach_0.9"), kVerdictFails);  // V1 0.104 at 60 s
}

TEST(Trends, ShortScrewRunIsInconclusiveAndOtherTiersAreNotRun) {
  TempDir dir;
  Store store(dir / "s.db");
  run_study(store, "fig09", "smoke", [](const json& scene) {
    return scene["geometry"]["element"] == "screw" ? result(0.105, 0.107, 6) : result(0.3, 0.5, 6);
  });
  const json report = evaluate_trends(store, "smoke");
  EXPECT_EQ(verdict(report, "screws_below_0.11"), kVerdictInconclusive);
  EXPECT_EQ(verdict(report, "kneading_reach_0.9"), kVerdictInconclusive);
  EXPECT_EQ(verdict(report, "kneading_speed_3x_screw"), kVerdictNotRun);  // no sections
  EXPECT_EQ(verdict(evaluate_trends(store, "reduced"), "kneading_axial_dominant"), kVerdictNotRun);
}

TEST(Trends, SweepsAreMonotoneWithinTheSlack) {
  TempDir dir;
  Store store(dir / "s.db");
  // V1 rises with the lead; V2 dips by 2 % of its largest value (within the 5 % slack) and rises.
  run_study(store, "fig10", "smoke", [](const json& scene) {
    const double lead = scene["geometry"]["lead_mm"].get<double>();
    const double v2 = lead == 50 ? 0.49 : (lead < 50 ? 0.5 : 0.7);
    return result(0.1 + lead / 500, v2, 6);
  });
  EXPECT_EQ(verdict(evaluate_trends(store, "smoke"), "pitch_increases_mixing"), kVerdictHolds);

  Store falling(dir / "f.db");
  run_study(falling, "fig10", "smoke", [](const json& scene) {
    const double lead = scene["geometry"]["lead_mm"].get<double>();
    return result(0.5 - lead / 500, 0.5, 6);
  });
  EXPECT_EQ(verdict(evaluate_trends(falling, "smoke"), "pitch_increases_mixing"), kVerdictFails);
}

TEST(Trends, TimesToThresholdGiveRatiosOrInconclusive) {
  TempDir dir;
  Store store(dir / "s.db");
  // Ramps from 0.1: t(0.9) = 0.8 / slope. Full: 1.0 at 60 s -> 53.3 s; 80 %: 42.7 s (0.8 x);
  // 90 %: 1.0 at 62 s -> 55.1 s (1.03 x).
  run_study(store, "fig17", "smoke", [](const json& scene) {
    const double fill = scene["fluid"]["fill_fraction"].get<double>();
    const double end = fill == 0.8 ? 1.225 : fill == 0.9 ? 0.9710 : 1.0;
    return result(end, 0.95, 60);
  });
  const json report = evaluate_trends(store, "smoke");
  EXPECT_EQ(verdict(report, "kneading_80_sooner"), kVerdictHolds) << row(report, "kneading_80_sooner");
  EXPECT_NEAR(row(report, "kneading_80_sooner")["measured"]["ratio"].get<double>(), 1.0 / 1.25, 0.01);
  EXPECT_EQ(verdict(report, "kneading_90_as_full"), kVerdictHolds) << row(report, "kneading_90_as_full");

  Store slow(dir / "slow.db");
  run_study(slow, "fig17", "smoke", [](const json&) { return result(0.5, 0.5, 2); });
  EXPECT_EQ(verdict(evaluate_trends(slow, "smoke"), "kneading_80_sooner"), kVerdictInconclusive);
}

TEST(Trends, ReversedBlockBuildUpFromTheFillProfile) {
  TempDir dir;
  Store store(dir / "s.db");
  run_study(store, "fig20", "smoke", [](const json& scene) {
    const bool reversed = scene["geometry"]["sections"][1]["stagger_deg"] == -30;
    // 42 bins of 6.25 mm; the kneading block is 68.75 <= z < 193.75 (bins 11..30).
    json z = json::array(), row = json::array();
    for (int b = 0; b < 42; ++b) {
      z.push_back(6.25 * (b + 0.5));
      const bool kneading = b >= 11 && b <= 30;
      row.push_back(reversed ? (kneading ? 0.8 : 0.2) : 0.5);
    }
    json profile = {{"z_mm", z}, {"t_s", {0.0, 1.0}}, {"fraction", {row, row}}};
    // t(0.8) of V1: forward 0.1 -> 0.9 over 60 s (52.5 s), reversed twice as fast (26.25 s).
    return result(reversed ? 1.7 : 0.9, 0.5, 60, {{"fill_profile", profile}});
  });
  const json report = evaluate_trends(store, "smoke");
  EXPECT_EQ(verdict(report, "reversed_block_builds_up"), kVerdictHolds) << row(report, "reversed_block_builds_up");
  EXPECT_NEAR(row(report, "reversed_block_builds_up")["measured"]["kneading_fill_reversed"].get<double>(),
              0.8, 1e-12);
  EXPECT_EQ(verdict(report, "reversed_block_halves_t08"), kVerdictHolds);
  EXPECT_NEAR(row(report, "reversed_block_halves_t08")["measured"]["ratio"].get<double>(), 0.5, 0.01);
}

TEST(Trends, ConvergenceComparesEachResolutionWithTheFinest) {
  TempDir dir;
  Store store(dir / "s.db");
  run_study(store, "convergence", "smoke", [](const json& scene) {
    const double dp = scene["resolution"]["dp_mm"].get<double>();
    return result(0.5 + (dp - 1.5) * 0.1, 0.5, 1);  // error grows linearly with dp
  });
  const json c = evaluate_convergence(store, "smoke");
  EXPECT_DOUBLE_EQ(c["reference_dp_mm"].get<double>(), 1.5);
  ASSERT_EQ(c["rows"].size(), 4u);
  for (const auto& r : c["rows"]) {
    const double dp = r["dp_mm"].get<double>();
    EXPECT_NEAR(r["max_abs_diff_one"].get<double>(), (dp - 1.5) * 0.1, 1e-12) << dp;
    EXPECT_NEAR(r["max_abs_diff_two"].get<double>(), 0.0, 1e-12);
    // Every curve starts at 0.1, so the gains differ as much as the curves, at the end.
    EXPECT_NEAR(r["max_abs_gain_diff_one"].get<double>(), (dp - 1.5) * 0.1, 1e-12) << dp;
    EXPECT_EQ(r["samples"], 3);
  }
  EXPECT_TRUE(evaluate_convergence(store, "paper")["rows"].empty());
}

TEST(Trends, ConvergenceGainDifferenceLeavesOutTheInitialOffset) {
  TempDir dir;
  Store store(dir / "s.db");
  // Each resolution samples the initial interface differently (<M>(0) grows with dp), and the
  // flow mixes the same at every resolution: <M> differs by the offset, its gain not at all.
  run_study(store, "convergence", "smoke", [](const json& scene) {
    const double offset = (scene["resolution"]["dp_mm"].get<double>() - 1.5) * 0.1;
    RunResult r = result(0, 0, 1);
    r.mixing["one"] = ramp(0.1 + offset, 0.6 + offset, 1, r.t_s);
    return r;
  });
  const json c = evaluate_convergence(store, "smoke");
  ASSERT_EQ(c["rows"].size(), 4u);
  for (const auto& r : c["rows"]) {
    const double dp = r["dp_mm"].get<double>();
    EXPECT_NEAR(r["max_abs_diff_one"].get<double>(), (dp - 1.5) * 0.1, 1e-12) << dp;
    EXPECT_NEAR(r["max_abs_gain_diff_one"].get<double>(), 0.0, 1e-12) << dp;
  }
}

TEST(Trends, AnyResolutionLadderGetsTheConvergenceTable) {
  TempDir dir;
  Store store(dir / "s.db");
  json ladder = json::parse(testing::read_text(kStudies / "convergence.json"));
  ladder["name"] = "my-ladder";
  const ExpandedStudy study = expand_study_text(ladder.dump(), "smoke");
  ASSERT_TRUE(study.ok()) << format_study_errors(study.errors);
  store.submit(study, 1);
  while (auto claim = store.claim_next("test")) {
    const double dp = claim->scene["resolution"]["dp_mm"].get<double>();
    ASSERT_TRUE(store.import_result(claim->run_id, claim->attempt, result(0.5 + dp * 0.1, 0.5, 1),
                                    json::object()));
  }
  const auto record = store.find_study("my-ladder");
  ASSERT_TRUE(record);
  const json c = convergence_of_study(store, *record);
  EXPECT_EQ(c["study"], "my-ladder");
  EXPECT_DOUBLE_EQ(c["reference_dp_mm"].get<double>(), 1.5);
  ASSERT_EQ(c["rows"].size(), 4u);
  EXPECT_NEAR(c["rows"][0]["max_abs_diff_one"].get<double>(), 0.15, 1e-12);  // dp 3 against 1.5
  EXPECT_TRUE(evaluate_convergence(store, "smoke")["rows"].empty());  // no study "convergence"

  // A study that does not vary the resolution is no ladder.
  Store other(dir / "o.db");
  run_study(other, "fig10", "smoke", [](const json&) { return result(0.5, 0.5, 1); });
  EXPECT_TRUE(convergence_of_study(other, *other.find_study("fig10"))["rows"].empty());
}

}  // namespace
}  // namespace twinmix::orchestrator
