// The smoke tier of shipped studies through the real `twinmix study` (a child process running the
// real solver), then the trend checker on what it stored: the pipeline from study file to verdict,
// and the claims that hold at this tier (docs/trends.md says which and why).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "orchestrator/store.h"
#include "orchestrator/trends.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

int run_study(const std::string& name, const std::string& db) {
  const std::string command = std::string(TWINMIX_BINARY) + " study " + TWINMIX_SOURCE_DIR +
                              "/studies/" + name + ".json --db " + db +
                              " --tier smoke --workers 2 --threads-per-run 1 > " + db + "." +
                              name + ".log 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string verdict(const json& report, const std::string& id) {
  for (const auto& row : report["claims"]) {
    if (row["id"] == id) return row["verdict"].get<std::string>() + " (" + row["summary"].get<std::string>() + ")";
  }
  return "missing";
}

bool holds(const json& report, const std::string& id) {
  return verdict(report, id).rfind(kVerdictHolds, 0) == 0;
}

// fig09, the pitch sweep (fig10) and the kneading-gap sweep (fig12): every claim that holds at the
// smoke tier (docs/trends.md, "Measured: smoke tier") belongs to one of them.
TEST(SmokeStudies, Fig09ThePitchAndTheKneadingGapSweepsRunAndTheClaimsThatHoldHold) {
  testing::TempDir dir;
  const std::string db = dir / "smoke.db";
  for (const std::string name : {"fig09", "fig10", "fig12"}) {
    ASSERT_EQ(run_study(name, db), 0) << testing::read_text(db + "." + name + ".log");
  }

  const Store store(db, Store::Access::ReadOnly);
  const json report = evaluate_trends(store, "smoke");
  // Every claim of these studies alone was evaluated on completed runs.
  for (const auto& row : report["claims"]) {
    const std::string study = row["study"];
    if (study == "fig09" || study == "fig10" || study == "fig12") {
      EXPECT_NE(row["verdict"], kVerdictNotRun) << row.dump();
    }
  }
  // What even 3 mm particles resolve: the kneading block mixes axially faster than across, and
  // the right-handed screw conveys toward +z.
  EXPECT_TRUE(holds(report, "kneading_axial_dominant")) << verdict(report, "kneading_axial_dominant");
  EXPECT_TRUE(holds(report, "screws_convey_plus_z")) << verdict(report, "screws_convey_plus_z");
  // Not asserted: the peak-speed ratio (kneading_speed_3x_screw) sits inside its own noise at
  // this tier. The kneading section's peak is one particle's speed; the same build gave ratios
  // 1.93 and 2.70 (kneading 18.8 and 25.9 mm/s) for time.cfl 0.5 and 0.499, against the claim's
  // 2 to 4.5 (docs/trends.md, "Smoke tier"). Its verdict is still decided above.
  // The kneading block's axial mixing barely changes with the gap. Not asserted: its cross-channel
  // mixing growing with the gap (gap_increases_kneading_cross) orders three gains that differ by
  // a few per cent at this tier: 0.106, 0.105, 0.110 at gaps 1, 1.5, 3 mm with the density
  // diffusion of issue 20, a verdict that flipped with it (docs/trends.md, "Smoke tier"; the
  // claims' slack on such orderings is issue 21's). Its verdict is still decided above.
  EXPECT_TRUE(holds(report, "gap_kneading_axial_weak")) << verdict(report, "gap_kneading_axial_weak");
}

}  // namespace
}  // namespace twinmix::orchestrator
