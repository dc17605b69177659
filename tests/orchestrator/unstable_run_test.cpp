// An unstable run as `twinmix run` reports it (status "unstable", the reason in "error" and the
// where and when in "instability"; solver/run/run.cpp): the scheduler stores it with its reason,
// records an "unstable" event that says what went out of bounds, and does not run it again, not
// even when the study is submitted a second time.
#include <gtest/gtest.h>

#include <algorithm>

#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::TempDir;

// The fake child turns the first "completed" into "unstable" (FAKE_UNSTABLE) and exits 3.
json unstable_result() {
  json r = testing::awkward_result();
  r["instability"] = {{"t_s", 0.25},
                      {"step", 50},
                      {"particle", 124},
                      {"position_m", {0.01, -0.02, 0.03}},
                      {"what", "fluid particle inside a solid: 1.3 dp behind the wall surface "
                               "exceeds 1 dp"}};
  r["error"] = "unstable at t = 0.250000 s, step 50, particle 124: fluid particle inside a "
               "solid: 1.3 dp behind the wall surface exceeds 1 dp";
  return r;
}

TEST(UnstableRun, IsStoredWithItsReasonAndNotRetried) {
  TempDir dir;
  const std::string fake = testing::write_fake_child(dir);
  const std::string launches = dir / "launches.log";
  testing::write_text(dir / "result.json", unstable_result().dump());
  ::setenv("FAKE_RESULT", (dir / "result.json").c_str(), 1);
  ::setenv("FAKE_LOG", launches.c_str(), 1);
  ::setenv("FAKE_SLEEP_S", "0", 1);
  ::unsetenv("FAKE_FAIL");
  ExpandedStudy study = expand_study(testing::channel_grid_study("unstable"), "");
  ASSERT_TRUE(study.ok());
  study.points.resize(1);
  const std::string run_id = study.points[0].run_id;
  ::setenv("FAKE_UNSTABLE", run_id.c_str(), 1);

  Store store(dir / "s.db");
  LocalBackendOptions local;
  local.executable = fake;
  local.slots = 1;
  SchedulerOptions options;
  options.max_attempts = 3;
  options.tick = 50ms;
  options.progress_flush = 50ms;
  Scheduler s(store, std::make_unique<LocalBackend>(local), options);
  s.start();
  s.submit(study);
  ASSERT_TRUE(s.wait_until_settled(study.study_id, 30s));
  s.submit(study);  // a second submission finds the run settled
  ASSERT_TRUE(s.wait_until_settled(study.study_id, 30s));
  s.stop();

  const auto run = store.run(run_id);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->status, RunStatus::Unstable);
  EXPECT_EQ(run->attempt, 1);
  EXPECT_EQ(run->failures, 0);
  EXPECT_EQ(run->error, unstable_result()["error"].get<std::string>());
  std::size_t unstable_events = 0;
  for (const auto& e : store.events(0, 1000, run_id)) {
    EXPECT_NE(e.kind, "retry");
    if (e.kind != "unstable") continue;
    ++unstable_events;
    EXPECT_NE(e.message.find("inside a solid"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("particle 124"), std::string::npos) << e.message;
  }
  EXPECT_EQ(unstable_events, 1u);
  const std::string log = testing::read_text(launches);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1);  // launched once
  for (const char* name :
       {"FAKE_RESULT", "FAKE_LOG", "FAKE_SLEEP_S", "FAKE_UNSTABLE"}) {
    ::unsetenv(name);
  }
}

}  // namespace
}  // namespace twinmix::orchestrator
