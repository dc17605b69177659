// The scheduler with the SLURM backend on a real single-node cluster (slurm_cluster.h), against
// the fake `twinmix run` of support.h: the throttle of a job array holds, a task killed by
// scancel is recorded as cancelled by SLURM and retried (or failed when no attempt is left) while
// the study completes, and cancelling a study cancels its jobs.
#include "orchestrator/slurm/slurm_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "orchestrator/run/scheduler.h"
#include "tests/orchestrator/slurm_cluster.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::TempDir;

constexpr auto kSettleTimeout = 120s;

class SlurmBackendTest : public testing::SlurmClusterTest {
 protected:
  void SetUp() override {
    SlurmClusterTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    fake_ = testing::write_fake_child(dir_);
    // Every start and end of a run, with its time in ns, to measure how many ran at once.
    timed_fake_ = dir_ / "timed-fake";
    testing::write_text(timed_fake_, "#!/bin/sh\necho \"start $(date +%s%N)\" >> " + times_ + "\n" +
                                         fake_ + " \"$@\"\nrc=$?\necho \"end $(date +%s%N)\" >> " +
                                         times_ + "\nexit $rc\n");
    std::filesystem::permissions(timed_fake_, std::filesystem::perms::owner_all);
    testing::write_text(dir_ / "result.json", testing::awkward_result().dump());
    // sbatch passes the environment on to the tasks (--export=ALL, its default).
    ::setenv("FAKE_RESULT", (dir_ / "result.json").c_str(), 1);
    ::setenv("FAKE_SLEEP_S", "0", 1);
    ::unsetenv("FAKE_FAIL");
    ::unsetenv("FAKE_UNSTABLE");
    ::unsetenv("FAKE_LOG");
  }
  void TearDown() override {
    for (const char* name : {"FAKE_RESULT", "FAKE_SLEEP_S"}) ::unsetenv(name);
  }

  std::unique_ptr<Scheduler> scheduler(Store& store, int throttle, int max_attempts = 3) {
    SlurmBackendOptions slurm;
    slurm.executable = timed_fake_;
    slurm.throttle = throttle;
    slurm.state_poll = 300ms;
    slurm.log_poll = 100ms;
    SchedulerOptions options;
    options.max_attempts = max_attempts;
    options.tick = 50ms;
    options.progress_flush = 50ms;
    return std::make_unique<Scheduler>(store, std::make_unique<SlurmBackend>(slurm), options);
  }

  // `count` channel runs that no other study of the test shares (`seed` sets the viscosity).
  static ExpandedStudy study(const std::string& name, int count, int seed) {
    json points = json::array();
    for (int i = 0; i < count; ++i)
      points.push_back({{"fluid.viscosity_pa_s", 1e-3 * (1 + seed * 100 + i)}});
    const json spec = {
        {"name", name}, {"design", "list"}, {"base", testing::channel_scene()}, {"points", points}};
    ExpandedStudy s = expand_study(spec, "");
    EXPECT_TRUE(s.ok()) << format_study_errors(s.errors);
    return s;
  }

  // The most runs that were between their start and their end at the same time.
  int max_concurrent_runs() const {
    std::vector<std::pair<long long, int>> edges;
    std::istringstream in(testing::read_text(times_));
    std::string kind;
    long long ns = 0;
    while (in >> kind >> ns) edges.emplace_back(ns, kind == "start" ? 1 : -1);
    std::sort(edges.begin(), edges.end());  // an end before a start at the same ns
    int now = 0, most = 0;
    for (const auto& [t, change] : edges) most = std::max(most, now += change);
    return most;
  }

  static std::size_t count_events(const StoreReader& store, const std::string& run_id,
                                  const std::string& kind, const std::string& text) {
    std::size_t n = 0;
    for (const auto& e : store.events(0, 10000, run_id))
      n += e.kind == kind && e.message.find(text) != std::string::npos;
    return n;
  }

  static std::string first_running_job(const StoreReader& store, const ExpandedStudy& s) {
    for (const auto& p : s.points) {
      const auto run = store.run(p.run_id);
      if (run && run->status == RunStatus::Running && run->sim_time_s) return run->job;
    }
    return "";
  }

  TempDir dir_;
  std::string fake_, timed_fake_, times_ = dir_ / "times.log";
};

TEST_F(SlurmBackendTest, ThrottleLimitsHowManyTasksRunAtOnce) {
  Store store(dir_ / "s.db");
  ::setenv("FAKE_SLEEP_S", "1", 1);
  {
    auto s = scheduler(store, 1);
    s->start();
    const ExpandedStudy throttled = study("throttled", 4, 1);
    s->submit(throttled);
    ASSERT_TRUE(s->wait_until_settled(throttled.study_id, kSettleTimeout));
    EXPECT_EQ(store.study_status(throttled.study_id)->counts.completed, 4);
    EXPECT_EQ(max_concurrent_runs(), 1) << testing::read_text(times_);
    // One array for the study, named after it, each run a task of it.
    const auto first = store.run(throttled.points[0].run_id);
    EXPECT_EQ(first->backend, "slurm");
    EXPECT_EQ(first->job.substr(first->job.find('_')), "_0");
    for (const auto& p : throttled.points) {
      const std::string job = store.run(p.run_id)->job;
      EXPECT_EQ(job.substr(0, job.find('_')), first->job.substr(0, first->job.find('_')));
    }
    s->stop();
  }
  // The same node runs two at once when nothing holds it back: the measurement can see it.
  std::filesystem::remove(times_);
  auto s = scheduler(store, 0);
  s->start();
  const ExpandedStudy free_running = study("unthrottled", 4, 2);
  s->submit(free_running);
  ASSERT_TRUE(s->wait_until_settled(free_running.study_id, kSettleTimeout));
  EXPECT_EQ(store.study_status(free_running.study_id)->counts.completed, 4);
  EXPECT_EQ(max_concurrent_runs(), 2) << testing::read_text(times_);
}

TEST_F(SlurmBackendTest, TaskKilledByScancelIsRecordedCancelledRetriedAndTheStudyCompletes) {
  Store store(dir_ / "s.db");
  ::setenv("FAKE_SLEEP_S", "3", 1);
  auto s = scheduler(store, 0, 3);
  s->start();
  const ExpandedStudy st = study("scancelled", 2, 3);
  s->submit(st);
  std::string job;
  ASSERT_TRUE(
      testing::wait_for([&] { return !(job = first_running_job(store, st)).empty(); }, 60s));
  // Someone on the cluster (an admin, the user) kills the task behind twinmix's back.
  ASSERT_TRUE(run_process({"scancel", job}, 30s).ok());
  ASSERT_TRUE(s->wait_until_settled(st.study_id, kSettleTimeout));
  EXPECT_EQ(store.study_status(st.study_id)->counts.completed, 2);
  std::string cancelled_run;
  for (const auto& p : st.points)
    if (store.run(p.run_id)->attempt == 2) cancelled_run = p.run_id;
  ASSERT_FALSE(cancelled_run.empty());
  const auto run = store.run(cancelled_run);
  EXPECT_EQ(run->failures, 1);
  EXPECT_EQ(count_events(store, cancelled_run, "retry", "SLURM task " + job + " CANCELLED"), 1u);
  const auto provenance = store.provenance(cancelled_run);
  ASSERT_EQ(provenance.size(), 2u);
  EXPECT_NE(provenance[0]["exit"]["error"].get<std::string>().find("CANCELLED"), std::string::npos)
      << provenance[0].dump();
  EXPECT_EQ(provenance[0]["job"], job);
}

TEST_F(SlurmBackendTest, TaskKilledByScancelWithNoAttemptLeftIsReportedFailed) {
  Store store(dir_ / "s.db");
  ::setenv("FAKE_SLEEP_S", "3", 1);
  auto s = scheduler(store, 0, 1);
  s->start();
  const ExpandedStudy st = study("no-retry", 2, 4);
  s->submit(st);
  std::string job;
  ASSERT_TRUE(
      testing::wait_for([&] { return !(job = first_running_job(store, st)).empty(); }, 60s));
  ASSERT_TRUE(run_process({"scancel", job}, 30s).ok());
  ASSERT_TRUE(s->wait_until_settled(st.study_id, kSettleTimeout));
  const auto counts = store.study_status(st.study_id)->counts;
  EXPECT_EQ(counts.completed, 1);
  EXPECT_EQ(counts.failed, 1);
  for (const auto& p : st.points) {
    const auto run = store.run(p.run_id);
    if (run->status != RunStatus::Failed) continue;
    EXPECT_NE(run->error.find("CANCELLED"), std::string::npos) << run->error;
    EXPECT_EQ(count_events(store, p.run_id, "failed", "CANCELLED"), 1u);
  }
}

TEST_F(SlurmBackendTest, CancellingTheStudyCancelsItsJobs) {
  Store store(dir_ / "s.db");
  ::setenv("FAKE_SLEEP_S", "30", 1);
  auto s = scheduler(store, 1);
  s->start();
  const ExpandedStudy st = study("cancel-me", 3, 5);
  s->submit(st);
  std::string job;
  ASSERT_TRUE(
      testing::wait_for([&] { return !(job = first_running_job(store, st)).empty(); }, 60s));
  const auto started = std::chrono::steady_clock::now();
  s->cancel(st.study_id);
  ASSERT_TRUE(s->wait_until_settled(st.study_id, kSettleTimeout));
  EXPECT_EQ(store.study_status(st.study_id)->counts.cancelled, 3);
  // The store says cancelled at once; the cluster lets go of the tasks within its KillWait.
  const std::string array = job.substr(0, job.find('_'));
  ProcessOutput queue;
  const bool gone = testing::wait_for(
      [&] {
        queue = run_process(
            {"squeue", "--noheader", "--array", "--jobs=" + array, "--format=%i %T"}, 30s);
        return queue.out.find("RUNNING") == std::string::npos &&
               queue.out.find("PENDING") == std::string::npos &&
               queue.out.find("COMPLETING") == std::string::npos;
      },
      20s);
  EXPECT_TRUE(gone) << queue.out;
  EXPECT_LT(std::chrono::steady_clock::now() - started, 25s);  // not the 30 s of the run
  // And the scheduler saw each of them end.
  EXPECT_TRUE(testing::wait_for(
      [&] {
        for (const auto& p : st.points)
          if (count_events(store, p.run_id, "stopped", "") != 1) return false;
        return true;
      },
      10s));
}

}  // namespace
}  // namespace twinmix::orchestrator
