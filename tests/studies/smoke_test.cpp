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

TEST(SmokeStudies, Fig09AndThePitchSweepRunAndTheirRobustClaimsHold) {
  testing::TempDir dir;
  const std::string db = dir / "smoke.db";
  ASSERT_EQ(run_study("fig09", db), 0) << testing::read_text(db + ".fig09.log");
  ASSERT_EQ(run_study("fig10", db), 0) << testing::read_text(db + ".fig10.log");

  const Store store(db, Store::Access::ReadOnly);
  const json report = evaluate_trends(store, "smoke");
  // Every claim of the two studies was evaluated on completed runs.
  for (const auto& row : report["claims"]) {
    const std::string study = row["study"];
    if (study == "fig09" || study == "fig10") {
      EXPECT_NE(row["verdict"], kVerdictNotRun) << row.dump();
    }
  }
  // What even 3 mm particles resolve: the kneading block mixes axially faster than across, and
  // the right-handed screw conveys toward +z.
  EXPECT_TRUE(holds(report, "kneading_axial_dominant")) << verdict(report, "kneading_axial_dominant");
  EXPECT_TRUE(holds(report, "screws_convey_plus_z")) << verdict(report, "screws_convey_plus_z");
}

}  // namespace
}  // namespace twinmix::orchestrator
