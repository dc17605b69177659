// What the fault tests share: a scheduler over the fake `twinmix run` of
// tests/orchestrator/support.h (plus a memory hog), the checks that every fault must pass (the
// database passes PRAGMA integrity_check, no completed result is lost, the service still runs a
// new study) and a sqlite3 shell of another process that holds locks on the database.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"
#include "tests/orchestrator/support.h"

namespace twinmix::reliability {

namespace orc = twinmix::orchestrator;
using namespace std::chrono_literals;
using orc::testing::TempDir;

class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    orc::testing::write_text(dir_ / "result.json", orc::testing::awkward_result().dump());
    ::setenv("FAKE_RESULT", (dir_ / "result.json").c_str(), 1);
    ::setenv("FAKE_SLEEP_S", "0", 1);
    for (const char* name : {"FAKE_LOG", "FAKE_FAIL", "FAKE_UNSTABLE", "FAKE_HOG", "FAKE_GATE"})
      ::unsetenv(name);
    // The fake child, and in front of it a run that allocates until it cannot (FAKE_HOG: run id
    // prefix); mawk then says "out of memory" and exits 2, as a real run's bad_alloc would.
    const std::string fake = orc::testing::write_fake_child(dir_);
    child_ = dir_ / "fake-with-hog";
    orc::testing::write_text(child_, "#!/bin/sh\nid=$(basename \"$4\")\n"
                                     "if [ -n \"$FAKE_HOG\" ] && [ \"${id#$FAKE_HOG}\" != \"$id\" ]; then\n"
                                     "  awk 'BEGIN { s = \"x\"; for (;;) s = s s }'\n  exit $?\nfi\n"
                                     "exec " + fake + " \"$@\"\n");
    std::filesystem::permissions(child_, std::filesystem::perms::owner_all);
  }
  void TearDown() override {
    for (const char* name : {"FAKE_RESULT", "FAKE_SLEEP_S", "FAKE_HOG", "FAKE_GATE"}) ::unsetenv(name);
  }

  std::unique_ptr<orc::Scheduler> scheduler(orc::Store& store, std::size_t slots,
                                            int max_attempts = 3,
                                            std::size_t memory_limit_bytes = 0) {
    orc::LocalBackendOptions local;
    local.executable = child_;
    local.slots = slots;
    local.stop_grace = 1000ms;
    local.memory_limit_bytes = memory_limit_bytes;
    orc::SchedulerOptions options;
    options.max_attempts = max_attempts;
    options.tick = 50ms;
    options.progress_flush = 50ms;
    options.runs_root = dir_ / "runs";
    return std::make_unique<orc::Scheduler>(store, std::make_unique<orc::LocalBackend>(local),
                                            options);
  }

  // `points` channel runs; the name keeps two studies of a test apart.
  static orc::ExpandedStudy study(const std::string& name, std::size_t points) {
    nlohmann::json spec = orc::testing::channel_grid_study(name);
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t i = 0; i < points; ++i) values.push_back(1e-3 * double(i + 1));
    spec["axes"] = {{"fluid.viscosity_pa_s", values}};
    spec["base"]["drive"]["wall_speed_m_s"] = name.size() * 1e-6;  // distinct runs per name
    orc::ExpandedStudy s = orc::expand_study(spec, "");
    EXPECT_TRUE(s.ok()) << orc::format_study_errors(s.errors);
    return s;
  }

  static std::vector<std::string> run_ids(const orc::ExpandedStudy& s) {
    std::vector<std::string> ids;
    for (const auto& p : s.points) ids.push_back(p.run_id);
    return ids;
  }

  // The three promises of docs/reliability.md after any fault.
  static void expect_integrity(const orc::Store& store) {
    EXPECT_EQ(store.integrity_check(), "ok");
  }
  static void expect_completed(const orc::Store& store, const std::vector<std::string>& ids) {
    const auto expected_curve = orc::testing::awkward_result()["curves"]["t_s"].size();
    for (const auto& id : ids) {
      const auto run = store.run(id);
      ASSERT_TRUE(run) << id;
      EXPECT_EQ(run->status, orc::RunStatus::Completed) << id << ": " << run->error;
      const auto curves = store.curves(id);
      ASSERT_EQ(curves.count("one"), 1u) << id;
      EXPECT_EQ(curves.at("one").t_s.size(), expected_curve) << id;
    }
  }
  void expect_still_working(orc::Store& store, orc::Scheduler& s) {
    const orc::ExpandedStudy after = study("after-the-fault", 2);
    s.submit(after);
    ASSERT_TRUE(s.wait_until_settled(after.study_id, 30s));
    expect_completed(store, run_ids(after));
  }

  TempDir dir_;
  std::string child_;
};

// A sqlite3 shell of its own (another process) on the database, fed through a pipe, so that a
// test can open a transaction in it, do something else, and end the transaction later.
class SqliteShell {
 public:
  explicit SqliteShell(const TempDir& dir, const std::string& db) : out_(dir / "sqlite3.out") {
    int in[2];
    if (::pipe(in) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], 0);
    posix_spawn_file_actions_addclose(&actions, in[1]);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, out_.c_str(), O_WRONLY | O_APPEND, 0644);
    std::vector<char*> argv = {const_cast<char*>("sqlite3"), const_cast<char*>(db.c_str()), nullptr};
    const int rc = posix_spawnp(&pid_, "sqlite3", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    in_ = in[1];
    if (rc != 0) pid_ = -1;
    // Without a busy timeout the shell fails a BEGIN EXCLUSIVE that meets one of the scheduler's
    // short writes ("database is locked"), and goes on to print the marker all the same.
    const std::string timeout = ".timeout " + std::to_string(kBusyTimeoutMs) + "\n";
    if (pid_ > 0 && ::write(in_, timeout.data(), timeout.size()) != ssize_t(timeout.size()))
      pid_ = -1;
  }
  ~SqliteShell() {
    if (in_ >= 0) ::close(in_);  // end of input: the shell ends its transaction and exits
    if (pid_ > 0 && orc::testing::wait_exit(pid_, 5s) < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  // Sends SQL and waits until the shell has printed `marker` (a SELECT of it at the end). The
  // shell goes on after an error, so a caller that needs the SQL to have worked checks errors().
  bool run(const std::string& sql, const std::string& marker) {
    const std::string text = sql + "\nSELECT '" + marker + "';\n";
    if (::write(in_, text.data(), text.size()) != ssize_t(text.size())) return false;
    return orc::testing::wait_for(
        [&] { return orc::testing::read_text(out_).find(marker) != std::string::npos; }, 10s);
  }
  std::string output() const { return orc::testing::read_text(out_); }
  // True when the shell reported an error ("Runtime error near line N: ...", "Parse error ...").
  bool errors() const {
    const std::string text = output();
    return text.find("error") != std::string::npos || text.find("Error") != std::string::npos;
  }

 private:
  static constexpr int kBusyTimeoutMs = 10000;

  std::string out_;
  pid_t pid_ = -1;
  int in_ = -1;
};

}  // namespace twinmix::reliability
