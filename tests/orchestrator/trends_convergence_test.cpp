// The convergence table of the trend checker (orchestrator/trends/trends.h) on a synthetic store:
// each resolution against the finest, for the convergence study and any resolution ladder.
#include "orchestrator/trends/trends.h"

#include <gtest/gtest.h>

#include "tests/orchestrator/trends_support.h"

namespace twinmix::orchestrator {
namespace {

using namespace trends_testing;
using testing::TempDir;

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
    r.curves.volume_one = sampled(ramp(0.1 + offset, 0.6 + offset, 1), 1, r.curves.t_s);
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
