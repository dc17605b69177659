// Checkpoints (docs/reliability.md, "Checkpoints"): a run stopped after any step and resumed from
// its last checkpoint ends bit for bit as the run that was never stopped: the same curves,
// diagnostics and error indicators, and the same particles in the last snapshot. In process (a
// crash thrown from the progress callback), through the real program killed by SIGKILL, and
// through the orchestrator killed with its worker and started again.
#include <gtest/gtest.h>
#include <omp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "orchestrator/store/store.h"
#include "solver/io/checkpoint.h"
#include "solver/io/snapshot.h"
#include "solver/run/run.h"
#include "tests/orchestrator/support.h"

using namespace twinmix;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A coarse kneading block with every analysis that keeps state between outputs.
json scene_json() {
  return {{"geometry", {{"element", "kneading"}, {"stagger_deg", 30}}},
          {"resolution", {{"dp_mm", 3.0}}},
          {"time", {{"end_s", 0.3}, {"output_every_s", 0.05}}},
          {"analysis",
           {{"ftle_window_s", 0.1},
            {"fill_profile_bins", 5},
            {"sections_z_mm", {37.5}},
            {"snapshot_times_s", {0.1, 0.3}}}}};
}

scene::Scene resolved(const json& user) {
  const scene::Resolution r = run::validate_scene(user);
  if (!r.ok()) throw std::runtime_error(scene::format_errors(r.errors));
  return r.scene;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("twinmix_checkpoint_" + name + "_" +
                                                  std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// What must not change when a run is stopped and resumed (wall times and dates may).
json physics_of(const json& result) {
  json out = {{"status", result["status"]},       {"steps", result["steps"]},
              {"time_s", result["time_s"]},       {"curves", result["curves"]},
              {"error_indicators", result["error_indicators"]}};
  out["diagnostics"] = result["diagnostics"];
  return out;
}

// The last snapshot's datasets as bit patterns (NaN marks fluid outside a tracked volume, and
// NaN != NaN as a double).
std::vector<std::vector<std::uint64_t>> last_snapshot(const fs::path& dir) {
  std::vector<std::vector<std::uint64_t>> out;
  for (const char* set : {"position", "velocity", "density", "pressure", "id", "mixing_volume_one",
                          "ftle"}) {
    std::size_t rows = 0, columns = 0;
    const std::vector<double> v =
        io::read_dataset((dir / "snapshots/particles_00001.h5").string(), set, rows, columns);
    std::vector<std::uint64_t> bits(v.size());
    std::memcpy(bits.data(), v.data(), v.size() * sizeof(double));
    out.push_back(std::move(bits));
  }
  return out;
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

class Checkpoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new scene::Scene(resolved(scene_json()));
    reference_dir_ = new fs::path(fresh_dir("reference"));
    run::Options o;
    o.out_dir = reference_dir_->string();
    omp_set_num_threads(1);
    reference_ = new json(run::run_scene(*scene_, o));
    omp_set_num_threads(omp_get_num_procs());
    ASSERT_EQ((*reference_)["status"], "completed") << (*reference_)["error"];
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_dir_);
    delete scene_, delete reference_dir_, delete reference_;
  }
  static scene::Scene* scene_;
  static fs::path* reference_dir_;
  static json* reference_;
};
scene::Scene* Checkpoints::scene_ = nullptr;
fs::path* Checkpoints::reference_dir_ = nullptr;
json* Checkpoints::reference_ = nullptr;

struct Crash : std::runtime_error {
  Crash() : std::runtime_error("crash") {}
};

// Runs with a checkpoint after every step and throws from the progress callback at the output
// of crash_at_s: the state of the step before is in the checkpoint, as after a kill.
json run_until_crash(const scene::Scene& sc, const fs::path& dir, double crash_at_s) {
  run::Options o;
  o.out_dir = dir.string();
  o.checkpoint_every_s = 1e-9;
  o.on_progress = [&](const run::Progress& p) {
    if (p.t_s >= crash_at_s) throw Crash();
  };
  return run::run_scene(sc, o);
}

TEST_F(Checkpoints, ResumedRunEndsBitForBitAsTheUninterruptedOne) {
  const fs::path dir = fresh_dir("resume");
  const json crashed = run_until_crash(*scene_, dir, 0.15);
  ASSERT_EQ(crashed["status"], "failed");
  ASSERT_TRUE(fs::exists(dir / io::kCheckpointFile)) << "a failed run keeps its checkpoint";
  const io::Checkpoint c = io::read_checkpoint((dir / io::kCheckpointFile).string());
  // The checkpoint holds the step before the crash: between two output times.
  EXPECT_GT(c.state["time_s"].get<double>(), 0.1);
  EXPECT_LT(c.state["time_s"].get<double>(), 0.15);

  run::Options o;
  o.out_dir = dir.string();
  o.checkpoint_every_s = 1e-9;
  const json resumed = run::run_scene(*scene_, o);  // 2 threads (the reference ran on 1)
  ASSERT_EQ(resumed["status"], "completed") << resumed["error"];
  EXPECT_EQ(resumed["checkpoints"]["resumed_from"]["t_s"], c.state["time_s"]);
  EXPECT_GT(resumed["checkpoints"]["written"].get<int>(), 0);
  EXPECT_EQ(physics_of(resumed), physics_of(*reference_));
  EXPECT_EQ(last_snapshot(dir), last_snapshot(*reference_dir_));
  EXPECT_EQ(read_json(dir / "result.json")["curves"], (*reference_)["curves"]);
  EXPECT_FALSE(fs::exists(dir / io::kCheckpointFile)) << "a completed run removes its checkpoint";
  fs::remove_all(dir);
}

// A free surface with the settled start: the resumed run takes the settled start's record from
// the checkpoint instead of settling again (which the restore would overwrite), and ends bit for
// bit as the uninterrupted run.
TEST(CheckpointsOfASettledStart, ResumeDoesNotSettleAgain) {
  const scene::Scene sc = resolved({{"geometry", {{"element", "screw"}, {"length_mm", 75}}},
                                    {"fluid", {{"fill_fraction", 0.5}}},
                                    {"resolution", {{"dp_mm", 3.0}, {"settle_s", 0.05}}},
                                    {"time", {{"end_s", 0.1}, {"output_every_s", 0.025}}}});
  const fs::path ref_dir = fresh_dir("settled_reference"), dir = fresh_dir("settled");
  run::Options o;
  o.out_dir = ref_dir.string();
  const json reference = run::run_scene(sc, o);
  ASSERT_EQ(reference["status"], "completed") << reference["error"];
  ASSERT_TRUE(reference["diagnostics"].contains("settled_start"));
  EXPECT_TRUE(reference["checkpoints"]["resumed_from"].is_null());

  ASSERT_EQ(run_until_crash(sc, dir, 0.05)["status"], "failed");
  ASSERT_TRUE(fs::exists(dir / io::kCheckpointFile));
  o.out_dir = dir.string();
  o.checkpoint_every_s = 1e-9;
  const json resumed = run::run_scene(sc, o);
  ASSERT_EQ(resumed["status"], "completed") << resumed["error"];
  EXPECT_EQ(resumed["checkpoints"]["resumed_from"]["settled_start"], "restored");
  EXPECT_EQ(physics_of(resumed), physics_of(reference));
  fs::remove_all(ref_dir), fs::remove_all(dir);
}

TEST_F(Checkpoints, CheckpointOfAnotherSceneOrAnUnreadableOneIsIgnoredWithAWarning) {
  const fs::path dir = fresh_dir("other");
  json other = scene_json();
  other["geometry"]["stagger_deg"] = 60;
  ASSERT_EQ(run_until_crash(resolved(other), dir, 0.1)["status"], "failed");
  run::Options o;
  o.out_dir = dir.string();
  json r = run::run_scene(*scene_, o);
  EXPECT_TRUE(r["checkpoints"]["resumed_from"].is_null());
  EXPECT_NE(r["warnings"].dump().find("is of another scene: ignored"), std::string::npos)
      << r["warnings"];
  EXPECT_EQ(physics_of(r), physics_of(*reference_));

  // Truncated (a disk that lost the end of the file): ignored as well, and the run starts afresh.
  ASSERT_EQ(run_until_crash(*scene_, dir, 0.1)["status"], "failed");
  const fs::path cp = dir / io::kCheckpointFile;
  fs::resize_file(cp, fs::file_size(cp) / 2);
  r = run::run_scene(*scene_, o);
  EXPECT_TRUE(r["checkpoints"]["resumed_from"].is_null());
  EXPECT_NE(r["warnings"].dump().find("cannot be used"), std::string::npos) << r["warnings"];
  EXPECT_EQ(physics_of(r), physics_of(*reference_));
  fs::remove_all(dir);
}

// The real program, killed by SIGKILL once its first checkpoint is on disk, then started again
// with the same command: it resumes and writes the result of the uninterrupted run.
TEST_F(Checkpoints, ProgramKilledBySigkillResumesFromItsCheckpoint) {
  const fs::path dir = fresh_dir("sigkill");
  {
    std::ofstream(dir / "scene.json") << scene_json().dump();
  }
  auto launch = [&] {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string scene = (dir / "scene.json").string(), out = dir.string(),
                        log = (dir / "run.log").string();
      std::freopen(log.c_str(), "a", stderr);
      std::freopen("/dev/null", "w", stdout);
      ::execl(TWINMIX_BINARY, TWINMIX_BINARY, "run", scene.c_str(), "--out", out.c_str(),
              "--threads", "1", "--progress", "jsonl", "--checkpoint-every-s", "0.000001",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  };
  const pid_t first = launch();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / io::kCheckpointFile) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(first, SIGKILL);
  int status = 0;
  ::waitpid(first, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  ASSERT_TRUE(fs::exists(dir / io::kCheckpointFile));
  EXPECT_FALSE(fs::exists(dir / "result.json"));

  const pid_t second = launch();
  ::waitpid(second, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const json resumed = read_json(dir / "result.json");
  EXPECT_FALSE(resumed["checkpoints"]["resumed_from"].is_null());
  EXPECT_EQ(physics_of(resumed), physics_of(*reference_));
  EXPECT_EQ(last_snapshot(dir), last_snapshot(*reference_dir_));
  fs::remove_all(dir);
}

// A whole study process killed by SIGKILL (its worker dies with it, PR_SET_PDEATHSIG) once the
// run's first checkpoint is on disk, like a machine that crashed: started again, the
// orchestrator queues the interrupted run again, the new attempt resumes from the checkpoint,
// and the stored result is the uninterrupted run's.
TEST_F(Checkpoints, OrchestratorRestartedAfterACrashResumesTheRunFromItsCheckpoint) {
  namespace ot = orchestrator::testing;
  ot::TempDir dir;
  const json spec = {{"name", "checkpointed"},
                     {"base", scene_json()},
                     {"design", "list"},
                     {"points", {{{"geometry.stagger_deg", 30}}}}};
  ot::write_text(dir.path() / "study.json", spec.dump());
  const std::vector<std::string> study = {TWINMIX_BINARY,      "study",
                                          dir / "study.json",  "--db",
                                          dir / "s.db",        "--runs-dir",
                                          dir / "runs",        "--workers",
                                          "1",                 "--checkpoint-every-s",
                                          "0.000001"};
  const pid_t first = ot::spawn(study, dir / "out-1", dir / "err-1");
  fs::path checkpoint;
  ASSERT_TRUE(ot::wait_for(
      [&] {
        std::error_code ec;
        for (const auto& run : fs::directory_iterator(dir.path() / "runs", ec)) {
          if (fs::exists(run.path() / io::kCheckpointFile)) checkpoint = run.path() / io::kCheckpointFile;
        }
        return !checkpoint.empty();
      },
      std::chrono::seconds(60)));
  ASSERT_EQ(::kill(first, SIGKILL), 0);
  ASSERT_EQ(ot::wait_exit(first, std::chrono::seconds(10)), 128 + SIGKILL);
  const fs::path run_dir = checkpoint.parent_path();
  ASSERT_TRUE(ot::wait_for([&] { return !fs::exists(run_dir / "result.json"); },
                           std::chrono::seconds(5)));

  const pid_t second = ot::spawn(study, dir / "out-2", dir / "err-2");
  ASSERT_EQ(ot::wait_exit(second, std::chrono::seconds(120)), 0) << ot::read_text(dir / "err-2");
  const json resumed = read_json(run_dir / "result.json");
  EXPECT_FALSE(resumed["checkpoints"]["resumed_from"].is_null());
  EXPECT_EQ(physics_of(resumed), physics_of(*reference_));
  EXPECT_EQ(last_snapshot(run_dir), last_snapshot(*reference_dir_));

  orchestrator::Store store(dir / "s.db");
  EXPECT_EQ(store.integrity_check(), "ok");
  const auto run = store.run(run_dir.filename().string());
  ASSERT_TRUE(run);
  EXPECT_EQ(run->status, orchestrator::RunStatus::Completed);
  EXPECT_EQ(run->attempt, 2) << "one attempt interrupted by the crash, one resumed";
  const orchestrator::Curve stored = store.curves(run->run_id).at("one");
  const json expected = (*reference_)["curves"]["volume_one"];
  ASSERT_EQ(stored.m.size(), expected.size());
  for (std::size_t k = 0; k < stored.m.size(); ++k) {
    ASSERT_TRUE(stored.m[k].has_value());
    EXPECT_EQ(*stored.m[k], expected[k].get<double>()) << "output " << k;
  }
}

}  // namespace
