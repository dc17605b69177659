// Faults around the workers and the database while a study runs: a worker killed by SIGKILL, a
// run that runs out of memory, another process holding a read transaction or an exclusive lock
// on the database, and the disk of the database filling up. After each one the database passes
// PRAGMA integrity_check, every completed result is there, and the scheduler runs a new study.
#include <sys/mount.h>

#include <atomic>
#include <cstring>
#include <fstream>

#include "orchestrator/run/run_directory.h"
#include "orchestrator/study/admission.h"
#include "tests/reliability/fault_support.h"

namespace twinmix::reliability {
namespace {

using orc::RunStatus;

pid_t pid_of_run(const orc::Scheduler& s, const std::string& run_id) {
  const auto pid_file = orc::RunDirectory(s.runs_root(), run_id).path() / "pid";
  pid_t pid = 0;
  orc::testing::wait_for(
      [&] { return (pid = std::atoi(orc::testing::read_text(pid_file).c_str())) > 0; }, 10s);
  return pid;
}

// See also SchedulerTest.KilledChildIsRecordedWithItsSignalRetriedAndOthersCarryOn (the retry
// and its record) and StudyCommand.KilledOrchestratorResumesWithoutLosingOrRepeatingRuns.
TEST_F(FaultTest, WorkerKilledBySigkillIsRetriedAndNothingIsLost) {
  ::setenv("FAKE_SLEEP_S", "1", 1);
  orc::Store store(dir_ / "s.db");
  auto s = scheduler(store, 2);
  s->start();
  const orc::ExpandedStudy grid = study("killed", 3);
  s->submit(grid);
  const pid_t victim = pid_of_run(*s, grid.points[0].run_id);
  ASSERT_GT(victim, 0);
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  ASSERT_TRUE(s->wait_until_settled(grid.study_id, 30s));
  expect_completed(store, run_ids(grid));
  EXPECT_EQ(store.run(grid.points[0].run_id)->failures, 1);
  expect_integrity(store);
  ::setenv("FAKE_SLEEP_S", "0", 1);
  expect_still_working(store, *s);
}

TEST_F(FaultTest, RunOutOfMemoryFailsAloneWithItsReasonAndTheOthersComplete) {
  constexpr std::size_t kLimit = std::size_t(256) << 20;
  orc::Store store(dir_ / "s.db");
  auto s = scheduler(store, 2, /*max_attempts=*/2, kLimit);
  s->start();
  const orc::ExpandedStudy grid = study("hungry", 4);
  const std::string hog = grid.points[1].run_id;
  ::setenv("FAKE_HOG", hog.substr(0, 16).c_str(), 1);
  s->submit(grid);
  ASSERT_TRUE(s->wait_until_settled(grid.study_id, 60s));
  const auto run = store.run(hog);
  EXPECT_EQ(run->status, RunStatus::Failed);
  EXPECT_EQ(run->failures, 2);
  EXPECT_EQ(run->error.rfind("exit status 2", 0), 0u) << run->error;
  std::string tail;  // the child's own words are kept with the failure
  for (const auto& e : store.events(0, 1000, hog))
    if (e.kind == "failed") tail = e.detail.value("log_tail", "");
  EXPECT_NE(tail.find("out of memory"), std::string::npos) << tail;
  std::vector<std::string> others = run_ids(grid);
  others.erase(others.begin() + 1);
  expect_completed(store, others);
  expect_integrity(store);
  expect_still_working(store, *s);
}

// With no limit configured, each run gets one from its estimate (admission.h): the channel run
// here is estimated at well under 100 MiB, so its limit is about 0.6 GiB and the hog stops there.
TEST_F(FaultTest, RunWithoutAConfiguredLimitGetsOneFromItsEstimate) {
  if (!orc::kDefaultRunMemoryLimits)
    GTEST_SKIP() << "an AddressSanitizer build launches its runs without a default limit (admission.h)";
  orc::Store store(dir_ / "s.db");
  auto s = scheduler(store, 1, /*max_attempts=*/1, /*memory_limit_bytes=*/0);
  s->start();
  const orc::ExpandedStudy grid = study("estimated", 1);
  const double limit = orc::run_memory_limit_bytes(grid.points[0].scene, 1);
  EXPECT_GT(limit, 400.0 * (1 << 20));
  EXPECT_LT(limit, 800.0 * (1 << 20));
  ::setenv("FAKE_HOG", grid.points[0].run_id.substr(0, 16).c_str(), 1);
  s->submit(grid);
  ASSERT_TRUE(s->wait_until_settled(grid.study_id, 60s));
  EXPECT_EQ(store.run(grid.points[0].run_id)->status, RunStatus::Failed);
  std::string tail;
  for (const auto& e : store.events(0, 1000, grid.points[0].run_id))
    if (e.kind == "failed") tail = e.detail.value("log_tail", "");
  EXPECT_NE(tail.find("out of memory"), std::string::npos) << tail;
  expect_integrity(store);
}

TEST_F(FaultTest, ReaderHoldingAReadTransactionBlocksNoResult) {
  orc::Store store(dir_ / "s.db");
  SqliteShell reader(dir_, dir_ / "s.db");
  ASSERT_TRUE(reader.started());
  ASSERT_TRUE(reader.run("BEGIN; SELECT count(*) FROM runs;", "reading")) << reader.output();
  auto s = scheduler(store, 2);
  s->start();
  const orc::ExpandedStudy grid = study("read-locked", 4);
  s->submit(grid);
  ASSERT_TRUE(s->wait_until_settled(grid.study_id, 30s));  // while the reader holds its snapshot
  expect_completed(store, run_ids(grid));
  ASSERT_TRUE(reader.run("SELECT count(*) FROM runs; COMMIT;", "done"));
  EXPECT_EQ(reader.output(), "0\nreading\n0\ndone\n");  // it kept its snapshot throughout
  expect_integrity(store);
  expect_still_working(store, *s);
}

// Another process takes the write lock while two runs compute and holds it until both have
// ended: their results wait (writes fail meanwhile), and once it lets go every result is
// imported and the queued runs run. Found two bugs: a claim that hit the lock dropped the runs
// already claimed in that pass, and a job id the store refused just after a launch lost the
// other runs launched with it (SchedulerTest.ALockJustAfterALaunchLosesNoRunOfTheBatch).
TEST_F(FaultTest, ExclusiveLockOfAnotherProcessDelaysResultsAndLosesNone) {
  // A busy timeout far below the lock's length, so that writes really fail while it is held.
  orc::Store store(dir_ / "s.db", 100ms);
  // The runs end once the gate exists, which is after the lock is taken. Set before start():
  // each launch copies the environment on the scheduler's thread.
  const std::string gate = dir_ / "gate";
  ::setenv("FAKE_GATE", gate.c_str(), 1);
  auto s = scheduler(store, 2);
  s->start();
  const orc::ExpandedStudy grid = study("locked", 4);
  {
    SqliteShell locker(dir_, dir_ / "s.db");
    ASSERT_TRUE(locker.started());
    s->submit(grid);
    std::vector<std::string> running;
    ASSERT_TRUE(orc::testing::wait_for(
        [&] {
          running.clear();
          for (const auto& row : store.study_runs(grid.study_id))
            if (row.run.status == RunStatus::Running) running.push_back(row.run.run_id);
          return running.size() == 2;
        },
        10s));
    ASSERT_TRUE(locker.run("BEGIN EXCLUSIVE;", "locked")) << locker.output();
    ASSERT_FALSE(locker.errors()) << "the lock was not taken: " << locker.output();
    // Both runs end while it is held; their results cannot be written yet.
    orc::testing::write_text(gate, "open");
    for (const auto& run_id : running) {
      const pid_t pid = pid_of_run(*s, run_id);
      ASSERT_GT(pid, 0) << run_id;
      ASSERT_TRUE(orc::testing::wait_for([&] { return orc::testing::process_gone(pid); }, 30s))
          << run_id;
    }
    EXPECT_THROW(store.add_event("probe", "a write while locked"), orc::StoreError);
    const auto held = store.study_status(grid.study_id);  // reads go on under WAL
    EXPECT_EQ(held->counts.completed, 0);
    EXPECT_EQ(held->counts.running, 2);
    ASSERT_TRUE(locker.run("COMMIT;", "released"));
    ASSERT_FALSE(locker.errors()) << locker.output();
  }
  ASSERT_TRUE(s->wait_until_settled(grid.study_id, 30s));
  expect_completed(store, run_ids(grid));
  expect_integrity(store);
  expect_still_working(store, *s);
}

// Fills a filesystem: a file grows until the disk refuses another byte.
void fill(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  const std::string block(4096, 'f');
  while (out.write(block.data(), block.size())) {
  }
}

TEST_F(FaultTest, DiskFullWhileWritingResultsDelaysThemAndLosesNone) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const std::string disk = dir_ / "disk";
  std::filesystem::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=8m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  struct Unmount {
    std::string path;
    ~Unmount() { ::umount2(path.c_str(), MNT_DETACH); }
  } unmount{disk};
  {
    orc::Store store(disk + "/s.db");
    auto s = scheduler(store, 2);
    std::atomic<int> store_errors{0};
    s->set_listener([&](const orc::SchedulerEvent& e) {
      if (e.kind == orc::SchedulerEvent::Kind::Error) ++store_errors;
    });
    s->start();
    const orc::ExpandedStudy before = study("before-full", 2);
    s->submit(before);
    ASSERT_TRUE(s->wait_until_settled(before.study_id, 30s));

    ::setenv("FAKE_SLEEP_S", "1", 1);
    const orc::ExpandedStudy grid = study("disk-full", 3);
    s->submit(grid);
    ASSERT_TRUE(orc::testing::wait_for(
        [&] { return store.study_status(grid.study_id)->counts.running == 2; }, 10s));
    {  // an empty write-ahead log, so that no write finds room in it
      SqliteShell shell(dir_, disk + "/s.db");
      ASSERT_TRUE(shell.run("PRAGMA wal_checkpoint(TRUNCATE);", "checkpointed")) << shell.output();
    }
    fill(disk + "/filler");  // the running runs end while no result can be written
    EXPECT_TRUE(orc::testing::wait_for([&] { return store_errors.load() > 0; }, 20s))
        << "no write failed: the disk was not full for the store";
    EXPECT_THROW(store.add_event("probe", std::string(1 << 20, 'x')), orc::StoreError);
    std::filesystem::remove(disk + "/filler");
    ASSERT_TRUE(s->wait_until_settled(grid.study_id, 30s));
    expect_completed(store, run_ids(before));
    expect_completed(store, run_ids(grid));
    expect_integrity(store);
    ::setenv("FAKE_SLEEP_S", "0", 1);
    expect_still_working(store, *s);
    s->stop();
  }
  orc::Store reopened(disk + "/s.db");
  expect_integrity(reopened);
}

}  // namespace
}  // namespace twinmix::reliability
