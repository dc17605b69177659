// The scheduler with local workers, against a fake `twinmix run` (tests/orchestrator/support.h):
// runs execute once, a killed child is retried while the others carry on, unstable results are
// kept, cancellation and restarts lose nothing.
#include "orchestrator/run/scheduler.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <csignal>
#include <cstring>

#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/run_directory.h"
#include "orchestrator/store/sqlite.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::TempDir;

class SchedulerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_ = testing::write_fake_child(dir_);
    testing::write_text(dir_ / "result.json", testing::awkward_result().dump());
    ::setenv("FAKE_RESULT", (dir_ / "result.json").c_str(), 1);
    ::setenv("FAKE_LOG", launches_.c_str(), 1);
    ::setenv("FAKE_SLEEP_S", "0", 1);
    ::unsetenv("FAKE_FAIL");
    ::unsetenv("FAKE_UNSTABLE");
  }
  void TearDown() override {
    for (const char* name :
         {"FAKE_RESULT", "FAKE_LOG", "FAKE_SLEEP_S", "FAKE_FAIL", "FAKE_UNSTABLE"}) {
      ::unsetenv(name);
    }
  }

  std::unique_ptr<Scheduler> scheduler(Store& store, std::size_t slots, int max_attempts = 3) {
    LocalBackendOptions local;
    local.executable = fake_;
    local.slots = slots;
    local.stop_grace = 1000ms;
    SchedulerOptions options;
    options.max_attempts = max_attempts;
    options.tick = 50ms;
    options.progress_flush = 50ms;
    return std::make_unique<Scheduler>(store, std::make_unique<LocalBackend>(local), options);
  }

  std::size_t launch_count() const {
    const std::string log = testing::read_text(launches_);
    return std::size_t(std::count(log.begin(), log.end(), '\n'));
  }

  static ExpandedStudy grid(const std::string& name = "grid") {
    ExpandedStudy s = expand_study(testing::channel_grid_study(name), "");
    EXPECT_TRUE(s.ok()) << format_study_errors(s.errors);
    return s;
  }

  static std::size_t count_events(const StoreReader& store, const std::string& run_id,
                                  const std::string& kind) {
    std::size_t n = 0;
    for (const auto& e : store.events(0, 10000, run_id)) n += e.kind == kind;
    return n;
  }

  TempDir dir_;
  std::string fake_;
  std::string launches_ = dir_ / "launches.log";
};

TEST_F(SchedulerTest, GridRunsOnceEachAndResubmissionStartsNone) {
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 2);
  s->start();
  const ExpandedStudy study = grid();
  EXPECT_EQ(s->submit(study).started(), 6u);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));
  EXPECT_EQ(store.study_status(study.study_id)->counts.completed, 6);
  EXPECT_EQ(launch_count(), 6u);

  const SubmitOutcome again = s->submit(study);
  EXPECT_EQ(again.started(), 0u);
  EXPECT_EQ(again.reused, 6u);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 5s));
  std::this_thread::sleep_for(200ms);  // a few ticks: nothing may start
  EXPECT_EQ(launch_count(), 6u);
  for (const auto& row : store.study_runs(study.study_id)) {
    EXPECT_EQ(row.run.attempt, 1);
    EXPECT_EQ(count_events(store, row.run.run_id, "started"), 1u);
    // The run directory holds the whole input and the output.
    const RunDirectory run_dir(s->runs_root(), row.run.run_id);
    EXPECT_EQ(json::parse(testing::read_text(run_dir.scene_file())), row.run.scene);
    EXPECT_TRUE(std::filesystem::exists(run_dir.result_file()));
    EXPECT_NE(testing::read_text(run_dir.log_file(1)).find("not progress"), std::string::npos);
  }
  // One value of one point changed: exactly one more child.
  json list = {{"name", "list"}, {"base", testing::channel_scene()}, {"points", json::array()}};
  for (const auto& p : study.points) list["points"].push_back(p.parameters);
  list["points"][2]["drive.wall_speed_m_s"] = 1e-5;
  const ExpandedStudy changed = expand_study(list, "");
  ASSERT_TRUE(changed.ok()) << format_study_errors(changed.errors);
  EXPECT_EQ(s->submit(changed).started(), 1u);
  ASSERT_TRUE(s->wait_until_settled(changed.study_id, 30s));
  EXPECT_EQ(launch_count(), 7u);
  EXPECT_EQ(store.study_status(changed.study_id)->counts.completed, 6);

  // The provenance of each run: the child's record, then what the orchestrator knows.
  const auto provenance = store.provenance(study.points[0].run_id);
  ASSERT_EQ(provenance.size(), 1u);
  EXPECT_EQ(provenance[0]["host"], "fake-host");
  EXPECT_EQ(provenance[0]["threads"], 1);
  EXPECT_NE(provenance[0]["command"].get<std::string>().find("--progress jsonl"),
            std::string::npos);
  EXPECT_TRUE(provenance[0]["versions"].contains("sqlite"));
  EXPECT_TRUE(provenance[0]["versions"].contains("cpp_httplib"));
  s->stop();
}

TEST_F(SchedulerTest, CurvesInTheDatabaseEqualEachResultFileExactly) {
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 2);
  s->start();
  const ExpandedStudy study = grid();
  s->submit(study);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));
  for (const auto& point : study.points) {
    const RunDirectory run_dir(s->runs_root(), point.run_id);
    const json file = json::parse(testing::read_text(run_dir.result_file()));
    const auto curves = store.curves(point.run_id);
    for (const auto& [volume, curve] : curves) {
      const json& values = file["curves"]["volume_" + volume];
      ASSERT_EQ(curve.m.size(), values.size());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const double t = file["curves"]["t_s"][i].get<double>();
        EXPECT_EQ(std::memcmp(&curve.t_s[i], &t, sizeof t), 0);
        ASSERT_EQ(curve.m[i].has_value(), !values[i].is_null());
        if (values[i].is_null()) continue;
        const double m = values[i].get<double>();
        EXPECT_EQ(std::memcmp(&*curve.m[i], &m, sizeof m), 0) << volume << " " << i;
      }
    }
    EXPECT_EQ(curves.size(), 2u);
  }
}

TEST_F(SchedulerTest, KilledChildIsRecordedWithItsSignalRetriedAndOthersCarryOn) {
  ::setenv("FAKE_SLEEP_S", "1", 1);
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 2);
  s->start();
  ExpandedStudy study = grid();
  study.points.resize(3);
  s->submit(study);
  const std::string victim = study.points[0].run_id;
  const auto pid_file = RunDirectory(s->runs_root(), victim).path() / "pid";
  ASSERT_TRUE(testing::wait_for([&] { return std::filesystem::exists(pid_file); }, 10s));
  pid_t pid = 0;
  ASSERT_TRUE(testing::wait_for(
      [&] { return (pid = std::atoi(testing::read_text(pid_file).c_str())) > 0; }, 5s));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));

  const auto run = store.run(victim);
  EXPECT_EQ(run->status, RunStatus::Completed);
  EXPECT_EQ(run->attempt, 2);
  EXPECT_EQ(run->failures, 1);
  bool recorded = false;
  for (const auto& e : store.events(0, 1000, victim)) {
    if (e.kind != "retry") continue;
    recorded = e.detail.value("signal", 0) == SIGKILL && e.attempt == 1 &&
               e.message.find("killed by signal 9") != std::string::npos;
  }
  EXPECT_TRUE(recorded);
  const auto provenance = store.provenance(victim);
  ASSERT_EQ(provenance.size(), 2u);  // the failed attempt keeps its own record
  for (std::size_t i = 1; i < study.points.size(); ++i) {
    const auto other = store.run(study.points[i].run_id);
    EXPECT_EQ(other->status, RunStatus::Completed);
    EXPECT_EQ(other->attempt, 1);
  }
}

TEST_F(SchedulerTest, UnstableIsAResultAndFailuresStopAfterMaxAttempts) {
  ExpandedStudy study = grid();
  study.points.resize(3);
  ::setenv("FAKE_UNSTABLE", study.points[0].run_id.c_str(), 1);
  ::setenv("FAKE_FAIL", study.points[1].run_id.c_str(), 1);
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 2, 2);
  s->start();
  s->submit(study);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));
  const auto unstable = store.run(study.points[0].run_id);
  EXPECT_EQ(unstable->status, RunStatus::Unstable);
  EXPECT_EQ(unstable->attempt, 1);  // not retried
  EXPECT_EQ(store.curves(unstable->run_id).size(), 2u);
  const auto failed = store.run(study.points[1].run_id);
  EXPECT_EQ(failed->status, RunStatus::Failed);
  EXPECT_EQ(failed->attempt, 2);
  EXPECT_EQ(failed->exit_code, 1);
  EXPECT_NE(failed->error.find("deliberate failure"), std::string::npos) << failed->error;
  EXPECT_EQ(store.run(study.points[2].run_id)->status, RunStatus::Completed);
  EXPECT_EQ(launch_count(), 4u);
}

TEST_F(SchedulerTest, CancelStopsRunningAndQueuedRuns) {
  ::setenv("FAKE_SLEEP_S", "30", 1);
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 1);
  s->start();
  ExpandedStudy study = grid();
  study.points.resize(3);
  s->submit(study);
  // The child is up (it has logged its launch and is sleeping), not merely claimed.
  ASSERT_TRUE(testing::wait_for([&] { return launch_count() == 1; }, 10s));
  const auto started = std::chrono::steady_clock::now();
  const CancelOutcome out = s->cancel(study.study_id);
  EXPECT_EQ(out.cancelled_running.size(), 1u);
  EXPECT_EQ(out.cancelled_queued, 2u);
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 10s));
  EXPECT_EQ(store.study_status(study.study_id)->counts.cancelled, 3);
  // The child is stopped (SIGTERM to its group), not waited for.
  const std::string stopped = study.points[0].run_id;
  ASSERT_TRUE(testing::wait_for([&] { return count_events(store, stopped, "stopped") == 1; }, 5s));
  EXPECT_LT(std::chrono::steady_clock::now() - started, 5s);
  EXPECT_EQ(launch_count(), 1u);
}

// Launches like the local backend, then takes the database's write lock (BEGIN EXCLUSIVE on a
// connection of its own) before the scheduler records what it launched, and holds it until
// release: as when another process locks the database just after a launch. Both SQL calls run on
// the scheduler's thread, the only one that calls the backend.
class LockAfterLaunchBackend : public LocalBackend {
 public:
  LockAfterLaunchBackend(LocalBackendOptions options, const std::string& db)
      : LocalBackend(std::move(options)), locker_(db, Database::Access::ReadWrite) {}
  std::vector<LaunchOutcome> launch_batch(const std::vector<LaunchRequest>& requests) override {
    std::vector<LaunchOutcome> out = LocalBackend::launch_batch(requests);
    if (!locked_once_) {
      locker_.exec("BEGIN EXCLUSIVE");
      locked_once_ = true;
      launched_in_locked_batch = requests.size();
    }
    return out;
  }
  std::vector<BackendEvent> poll(std::chrono::milliseconds timeout) override {
    if (release && locked_once_ && !released) {
      locker_.exec("COMMIT");
      released = true;
    }
    return LocalBackend::poll(timeout);
  }
  std::atomic<bool> release{false}, released{false};
  std::atomic<std::size_t> launched_in_locked_batch{0};

 private:
  Database locker_;
  bool locked_once_ = false;
};

// Found by the exclusive-lock fault test: the store refused the job id of the first run of a
// launch batch, the exception left the pass, and the second run, already launched, was never
// tracked: it stayed `running` in the store with nobody waiting for it.
TEST_F(SchedulerTest, ALockJustAfterALaunchLosesNoRunOfTheBatch) {
  ::setenv("FAKE_SLEEP_S", "30", 1);
  Store store(dir_ / "s.db", 100ms);  // writes fail while it is locked
  LocalBackendOptions local;
  local.executable = fake_;
  local.slots = 2;
  local.stop_grace = 1000ms;
  auto backend = std::make_unique<LockAfterLaunchBackend>(local, dir_ / "s.db");
  LockAfterLaunchBackend& locking = *backend;
  SchedulerOptions options;
  options.tick = 50ms;
  options.progress_flush = 50ms;
  Scheduler s(store, std::move(backend), options);
  std::atomic<int> refused_writes{0};
  s.set_listener([&](const SchedulerEvent& e) {
    if (e.kind == SchedulerEvent::Kind::Error) ++refused_writes;
  });
  ExpandedStudy study = grid();
  study.points.resize(2);
  s.submit(study);  // before start(): the first pass claims both runs and launches them together
  s.start();
  ASSERT_TRUE(testing::wait_for([&] { return refused_writes >= 2; }, 10s));
  EXPECT_EQ(locking.launched_in_locked_batch, 2u);
  locking.release = true;
  // Both children sleep 30 s, so both are still running when the store accepts writes again.
  for (const auto& point : study.points) {
    const auto pid_file = RunDirectory(s.runs_root(), point.run_id).path() / "pid";
    ASSERT_TRUE(testing::wait_for(
        [&] {
          const int pid = std::atoi(testing::read_text(pid_file).c_str());
          return pid > 0 && store.run(point.run_id)->job == std::to_string(pid);
        },
        10s))
        << point.run_id << ": its job id never reached the store";
  }
  EXPECT_TRUE(locking.released);
  // Every run of the batch is tracked, so the cancel stops both children.
  EXPECT_EQ(s.cancel(study.study_id).cancelled_running.size(), 2u);
  for (const auto& point : study.points) {
    EXPECT_TRUE(testing::wait_for(
        [&] { return count_events(store, point.run_id, "stopped") == 1; }, 10s))
        << point.run_id;
  }
}

TEST_F(SchedulerTest, CancelFromAnotherProcessStopsASilentRun) {
  ::setenv("FAKE_SLEEP_S", "30", 1);  // prints no progress while it sleeps
  Store store(dir_ / "s.db");
  auto s = scheduler(store, 1);
  s->start();
  ExpandedStudy study = grid();
  study.points.resize(1);
  s->submit(study);
  ASSERT_TRUE(testing::wait_for([&] { return launch_count() == 1; }, 10s));
  std::this_thread::sleep_for(200ms);  // its first progress line is written and flushed
  Store other(store.path());           // as `twinmix study cancel` does, on its own connection
  ASSERT_EQ(other.cancel_study(study.study_id).cancelled_running.size(), 1u);
  const std::string run_id = study.points[0].run_id;
  EXPECT_TRUE(testing::wait_for([&] { return count_events(store, run_id, "stopped") == 1; }, 6s));
  EXPECT_EQ(store.run(run_id)->status, RunStatus::Cancelled);
}

TEST_F(SchedulerTest, StopRequeuesRunningRunsAndTheNextStartFinishesThem) {
  ::setenv("FAKE_SLEEP_S", "30", 1);
  Store store(dir_ / "s.db");
  ExpandedStudy study = grid();
  study.points.resize(2);
  {
    auto s = scheduler(store, 2);
    s->start();
    s->submit(study);
    ASSERT_TRUE(testing::wait_for(
        [&] { return store.study_status(study.study_id)->counts.running == 2; }, 10s));
    s->stop();
  }
  EXPECT_EQ(store.study_status(study.study_id)->counts.queued, 2);
  EXPECT_EQ(store.run(study.points[0].run_id)->failures, 0);
  ::setenv("FAKE_SLEEP_S", "0", 1);
  auto s = scheduler(store, 2);
  s->start();
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));
  EXPECT_EQ(store.study_status(study.study_id)->counts.completed, 2);
}

TEST_F(SchedulerTest, RestartImportsFinishedResultsAndRequeuesInterruptedRuns) {
  Store store(dir_ / "s.db");
  ExpandedStudy study = grid();
  study.points.resize(2);
  store.submit(study, 3);
  // A dead orchestrator left both running; one had written its whole result.
  const auto finished = store.claim_next("local");
  const auto interrupted = store.claim_next("local");
  const RunDirectory dir(default_runs_root(store.path()), finished->run_id);
  dir.prepare(finished->scene);
  testing::write_text(dir.result_file(), testing::awkward_result().dump());

  auto s = scheduler(store, 2);
  s->start();
  ASSERT_TRUE(s->wait_until_settled(study.study_id, 30s));
  EXPECT_EQ(store.run(finished->run_id)->status, RunStatus::Completed);
  EXPECT_EQ(store.run(finished->run_id)->attempt, 1);
  EXPECT_EQ(store.run(interrupted->run_id)->status, RunStatus::Completed);
  EXPECT_EQ(store.run(interrupted->run_id)->attempt, 2);
  EXPECT_EQ(store.run(interrupted->run_id)->failures, 0);
  EXPECT_EQ(launch_count(), 1u);  // only the interrupted one ran again
}

TEST_F(SchedulerTest, ASilentChildDiesWithItsOrchestrator) {
  ::setenv("FAKE_SLEEP_S", "30", 1);  // writes nothing while it sleeps: no SIGPIPE to end it
  ExpandedStudy study = grid();
  study.points.resize(1);
  const pid_t orchestrator = ::fork();
  ASSERT_GE(orchestrator, 0);
  if (orchestrator == 0) {  // an orchestrator process of its own, killed below
    Store store(dir_ / "s.db");
    auto s = scheduler(store, 1);
    s->start();
    s->submit(study);
    std::this_thread::sleep_for(60s);
    ::_exit(0);
  }
  const auto pid_file =
      RunDirectory(default_runs_root(dir_ / "s.db"), study.points[0].run_id).path() / "pid";
  pid_t child = 0;
  const bool started = testing::wait_for(
      [&] {
        child = std::atoi(testing::read_text(pid_file).c_str());
        return child > 0 && launch_count() == 1;
      },
      10s);
  ::kill(orchestrator, SIGKILL);
  ::waitpid(orchestrator, nullptr, 0);
  ASSERT_TRUE(started);
  EXPECT_TRUE(testing::wait_for([&] { return testing::process_gone(child); }, 1s));
  ::kill(-child, SIGKILL);  // its `sleep`, in the child's process group
}

TEST_F(SchedulerTest, WorkersRunAtTheNicenessOfTheBackend) {
  constexpr int kNice = 7;
  Store store(dir_ / "s.db");
  LocalBackendOptions local;
  local.executable = fake_;
  local.nice = kNice;
  SchedulerOptions options;
  options.tick = 50ms;
  Scheduler s(store, std::make_unique<LocalBackend>(local), options);
  s.start();
  ExpandedStudy study = grid();
  study.points.resize(1);
  s.submit(study);
  ASSERT_TRUE(s.wait_until_settled(study.study_id, 10s));
  errno = 0;
  const int own = ::getpriority(PRIO_PROCESS, 0);
  ASSERT_EQ(errno, 0);
  const auto nice_file = RunDirectory(s.runs_root(), study.points[0].run_id).path() / "nice";
  EXPECT_EQ(std::atoi(testing::read_text(nice_file).c_str()), std::min(19, own + kNice));
}

TEST_F(SchedulerTest, OneOrchestratorPerDatabase) {
  Store store(dir_ / "s.db");
  auto first = scheduler(store, 1);
  first->start();
  auto second = scheduler(store, 1);
  EXPECT_THROW(second->start(), std::runtime_error);
  first->stop();
  EXPECT_NO_THROW(second->start());
}

TEST_F(SchedulerTest, AMissingProgramFailsTheRunNotTheScheduler) {
  Store store(dir_ / "s.db");
  LocalBackendOptions local;
  local.executable = dir_ / "no-such-program";
  SchedulerOptions options;
  options.max_attempts = 2;
  options.tick = 50ms;
  Scheduler s(store, std::make_unique<LocalBackend>(local), options);
  s.start();
  ExpandedStudy study = grid();
  study.points.resize(1);
  s.submit(study);
  ASSERT_TRUE(s.wait_until_settled(study.study_id, 10s));
  const auto run = store.run(study.points[0].run_id);
  EXPECT_EQ(run->status, RunStatus::Failed);
  EXPECT_EQ(run->exit_code, 127);
}

}  // namespace
}  // namespace twinmix::orchestrator
