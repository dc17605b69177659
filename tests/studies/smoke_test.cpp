// The smoke tier of shipped studies through the real `twinmix study` (a child process running the
// real solver), then the trend checker on what it stored: the pipeline from study file to verdict,
// and the claims that hold at this tier (docs/trends.md says which and why).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "orchestrator/store/store.h"
#include "orchestrator/trends/trends.h"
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
  return verdict(report, id).rfind(to_string(Verdict::Holds), 0) == 0;
}

// fig09, the pitch sweep (fig10) and the kneading-gap sweep (fig12): the claims that hold at the
// smoke tier (docs/trends.md, "Measured: smoke tier") are theirs.
TEST(SmokeStudies, Fig09ThePitchAndTheKneadingGapSweepsRunAndTheClaimsThatHoldHold) {
  testing::TempDir dir;
  const std::string db = dir / "smoke.db";
  for (const std::string name : {"fig09", "fig10", "fig12"}) {
    ASSERT_EQ(run_study(name, db), 0) << testing::read_text(db + "." + name + ".log");
  }

  const StoreReader store(db);
  const json report = evaluate_trends(store, "smoke");
  // Every claim of these studies alone was evaluated on completed runs: decided, or inconclusive
  // for a stated reason (a window, L, a slack), never "not run".
  for (const auto& row : report["claims"]) {
    const std::string study = row["study"];
    if (study == "fig09" || study == "fig10" || study == "fig12") {
      EXPECT_NE(row["verdict"], Verdict::NotRun) << row.dump();
      if (row["verdict"] == Verdict::Inconclusive) {
        EXPECT_FALSE(row["note"].get<std::string>().empty()) << row.dump();
      }
      EXPECT_TRUE(row["max_density_deviation"].is_number()) << row.dump();
    }
  }
  // What holds at this tier with 10 s runs (docs/trends.md, "Measured: smoke tier", session 6:
  // water, the wall background pressure and V = 3 omega R_t, no raised bounds): the kneading block
  // mixes axially faster than across (k 0.325 against 0.047), its cross-channel rate grows with the
  // gap (0.0445, 0.0466, 0.0545: the narrowest margin of the six) and its axial rate barely
  // changes (-0.04 against +0.22), the lead matters more axially (+1.27 against -0.03), and the
  // right-handed screw conveys toward +z (7.9 mm/s) with a nearly uniform axial velocity
  // (standard deviation 0.21 mm/s, the kneading plane's 4.1). Not asserted: the claims that fail
  // or are inconclusive here; their verdicts are decided above.
  for (const std::string id : {"kneading_axial_dominant", "gap_increases_kneading_cross",
                               "gap_kneading_axial_weak", "pitch_axial_stronger",
                               "screws_convey_plus_z", "screw_axial_homogeneous"}) {
    EXPECT_TRUE(holds(report, id)) << id << ": " << verdict(report, id);
  }
}

}  // namespace
}  // namespace twinmix::orchestrator
