// `twinmix study` and `twinmix export` as real processes with real `twinmix run` children:
// refusal of a bad study, the dry run, exact curves, explain, and kill -9 of the orchestrator.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <set>

#include "orchestrator/run/run_directory.h"
#include "orchestrator/store/store.h"
#include "orchestrator/study/sha256.h"
#include "orchestrator/study/study.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::read_text;
using testing::run_program;
using testing::TempDir;
using testing::write_text;

const std::string kTwinmix = TWINMIX_BINARY;

// Three small kneading blocks: about a second each, with <M>(t) curves of both volumes.
json kneading_study() {
  return json::parse(R"({
    "name": "kneading-tiny",
    "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 4.0},
             "time": {"end_s": 0.2, "output_every_s": 0.05}},
    "axes": {"geometry.stagger_deg": [60]}})");
}

// The flags every command shares (issue 22): --version is the build's provenance; an unknown
// command or validation case is named; --threads takes a positive integer or is refused.
TEST(Cli, VersionUnknownWordsAndStrictThreads) {
  TempDir dir;
  const auto version = run_program(dir, {kTwinmix, "--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find(TWINMIX_MODEL_VERSION), std::string::npos) << version.out;
  const json record = json::parse(version.out.substr(version.out.find('{')));
  EXPECT_EQ(record["model_version"], TWINMIX_MODEL_VERSION);
  EXPECT_EQ(record["git_commit"].get<std::string>().size(), 40u);
  EXPECT_TRUE(record["versions"].contains("sqlite"));

  const auto unknown = run_program(dir, {kTwinmix, "frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos) << unknown.err;
  const auto no_case = run_program(dir, {kTwinmix, "validate", "nosuch"});
  EXPECT_EQ(no_case.exit_code, 2);
  EXPECT_NE(no_case.err.find("unknown case 'nosuch'"), std::string::npos) << no_case.err;

  write_text(dir / "scene.json", R"({"geometry": {"element": "channel"}})");
  for (const std::string threads : {"0", "-2", "abc", "2x"}) {
    const auto r = run_program(dir, {kTwinmix, "run", dir / "scene.json", "--out", dir / "out",
                                     "--threads", threads});
    EXPECT_EQ(r.exit_code, 1) << threads;
    EXPECT_NE(r.err.find("--threads needs an integer in [1, 1024]"), std::string::npos)
        << threads << ": " << r.err;
  }
}

// A misspelt or foreign option is refused, named, before anything runs: `twinmix run` once
// ran a whole scene with `--dry-run`, an option only `study` has. A value that looks like an
// option (a negative number after --z-mm) is a value, not an option.
TEST(Cli, UnknownOptionsAreRefusedBeforeAnythingRuns) {
  TempDir dir;
  write_text(dir / "scene.json", R"({"geometry": {"element": "channel"}})");
  write_text(dir / "study.json", kneading_study().dump());
  const std::vector<std::vector<std::string>> typos = {
      {"run", dir / "scene.json", "--out", dir / "out", "--dry-run"},
      {"study", dir / "study.json", "--db", dir / "s.db", "--thread-per-run", "2"},
      {"study", "explain", "abcdef", "--db", dir / "s.db", "--json"},
      {"trends", "--db", dir / "s.db", "--teir", "fine"},
      {"export", "--db", dir / "s.db", "--study", "x", "--format", "csv", "--out", "x.csv"},
      {"serve", "--db", dir / "s.db", "--bind", "0.0.0.0"},
      {"validate", "poiseuille", "--dp-mm", "1"},
      {"geometry", dir / "scene.json", "--svgfile", "x.svg"},
      {"scene", "--check", dir / "scene.json", "--strict"},
      {"bench", "--step", "5"},
  };
  for (const auto& typo : typos) {
    std::vector<std::string> argv = {kTwinmix};
    argv.insert(argv.end(), typo.begin(), typo.end());
    const auto r = run_program(dir, argv);
    EXPECT_EQ(r.exit_code, 1) << typo[0] << ": " << r.err;
    EXPECT_NE(r.err.find("unknown option"), std::string::npos) << typo[0] << ": " << r.err;
    EXPECT_NE(r.err.find("accepts:"), std::string::npos) << "lists what it accepts: " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "the run did not start";
  EXPECT_FALSE(std::filesystem::exists(dir / "s.db")) << "the study stored nothing";
  // Known options still work, values that start with '-' included.
  const auto scene = run_program(dir, {kTwinmix, "scene", "--check", dir / "scene.json"});
  EXPECT_EQ(scene.exit_code, 0) << scene.err;
  write_text(dir / "screw.json", R"({"geometry": {"element": "screw", "length_mm": 75}, "resolution": {"dp_mm": 3}})");
  const auto geometry = run_program(
      dir, {kTwinmix, "geometry", dir / "screw.json", "--svg", dir / "x.svg", "--z-mm", "-5"});
  EXPECT_EQ(geometry.exit_code, 0) << geometry.err;
}

TEST(StudyCommand, InvalidStudyIsRefusedWholeAndTheDatabaseIsUnchanged) {
  TempDir dir;
  const std::string db = dir / "s.db";
  {
    Store store(db);  // a database that already holds a study
    store.submit(expand_study(testing::channel_grid_study(), ""), 3);
  }
  const std::string before = sha256_hex(read_text(db));
  write_text(dir / "bad.json", R"({
    "name": "bad",
    "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 4.0}},
    "axes": {"geometry.stagger_deg": [30, 45],
             "fluid.fill_fraction": [1.0, 1.5],
             "geometry.stagger_dgs": [1]}})");
  const auto out = run_program(dir, {kTwinmix, "study", dir / "bad.json", "--db", db});
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.err.find("3 errors"), std::string::npos) << out.err;
  EXPECT_NE(out.err.find(R"(axes["geometry.stagger_dgs"])"), std::string::npos) << out.err;
  EXPECT_NE(out.err.find(R"(axes["fluid.fill_fraction"][1] (scene fluid.fill_fraction))"),
            std::string::npos)
      << out.err;
  EXPECT_NE(out.err.find("non-periodic"), std::string::npos) << out.err;
  EXPECT_EQ(sha256_hex(read_text(db)), before);
  EXPECT_FALSE(std::filesystem::exists(db + "-wal") && std::filesystem::file_size(db + "-wal") > 0);
  EXPECT_FALSE(std::filesystem::exists(db + ".runs"));
  // A refused study does not create a database either.
  const auto fresh =
      run_program(dir, {kTwinmix, "study", dir / "bad.json", "--db", dir / "new.db"});
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.db"));
}

TEST(StudyCommand, DryRunListsIdsParticlesAndCostAndStoresNothing) {
  TempDir dir;
  json spec = kneading_study();
  spec["axes"]["geometry.stagger_deg"] = {30, 60, 90};
  write_text(dir / "k.json", spec.dump());
  const auto out =
      run_program(dir, {kTwinmix, "study", dir / "k.json", "--db", dir / "k.db", "--dry-run"});
  ASSERT_EQ(out.exit_code, 0) << out.err;
  for (const auto& p : expand_study(spec, "").points) {
    EXPECT_NE(out.out.find(p.run_id.substr(0, 16)), std::string::npos) << out.out;
  }
  EXPECT_NE(out.out.find("estimated cost"), std::string::npos);
  EXPECT_EQ(out.out.find(" ? "), std::string::npos) << out.out;  // every point has an estimate
  EXPECT_FALSE(std::filesystem::exists(dir / "k.db"));
}

TEST(StudyCommand, CurvesInTheDatabaseAndTheExportEqualResultJsonExactly) {
  TempDir dir;
  write_text(dir / "k.json", kneading_study().dump());
  const std::string db = dir / "k.db";
  const auto out =
      run_program(dir, {kTwinmix, "study", dir / "k.json", "--db", db, "--workers", "1"});
  ASSERT_TRUE(out.exit_code == 0 || out.exit_code == 3) << out.err << out.out;
  const StoreReader store(db);
  const ExpandedStudy study = expand_study(kneading_study(), "");
  const std::string run_id = study.points[0].run_id;
  const json file =
      json::parse(read_text(RunDirectory(default_runs_root(db), run_id).result_file()));
  ASSERT_TRUE(file["curves"].contains("volume_one")) << file.dump();
  const auto curves = store.curves(run_id);
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& [volume, curve] : curves) {
    const json& values = file["curves"]["volume_" + volume];
    ASSERT_EQ(curve.m.size(), values.size());
    ASSERT_GT(values.size(), 2u);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double t = file["curves"]["t_s"][i].get<double>();
      EXPECT_EQ(std::memcmp(&curve.t_s[i], &t, sizeof t), 0);
      ASSERT_EQ(curve.m[i].has_value(), !values[i].is_null());
      if (!values[i].is_null()) {
        const double m = values[i].get<double>();
        EXPECT_EQ(std::memcmp(&*curve.m[i], &m, sizeof m), 0) << volume << " sample " << i;
      }
    }
  }
  const auto exported = run_program(
      dir, {kTwinmix, "export", "--db", db, "--study", study.study_id, "--format", "json"});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const json e = json::parse(exported.out);
  EXPECT_EQ(e["runs"][0]["curves"]["volume_one"], file["curves"]["volume_one"]);
  EXPECT_EQ(e["runs"][0]["curves"]["volume_two"], file["curves"]["volume_two"]);
  EXPECT_EQ(e["runs"][0]["scene"], file["scene"]);
  const auto csv = run_program(
      dir, {kTwinmix, "export", "--db", db, "--study", "kneading-tiny", "--format", "csv"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("point,run_id,geometry.stagger_deg,status", 0), 0u) << csv.out;
  EXPECT_NE(csv.out.find("0," + run_id + ",60,"), std::string::npos) << csv.out;

  const auto explain =
      run_program(dir, {kTwinmix, "study", "explain", run_id.substr(0, 12), "--db", db});
  ASSERT_EQ(explain.exit_code, 0) << explain.err;
  EXPECT_NE(explain.out.find(run_id + " (matches)"), std::string::npos) << explain.out;
  EXPECT_NE(explain.out.find(R"({"model_version":")"), std::string::npos);
  EXPECT_NE(explain.out.find("git_commit"), std::string::npos);
}

TEST(StudyCommand, KilledOrchestratorResumesWithoutLosingOrRepeatingRuns) {
  TempDir dir;
  json spec = testing::channel_grid_study("resume");
  spec["base"]["time"]["end_s"] = 0.2;  // runs of 2-4 s: a killed one is mid-run
  write_text(dir / "grid.json", spec.dump());
  const std::string db = dir / "g.db";
  const std::vector<std::string> command = {kTwinmix,    "study", dir / "grid.json", "--db", db,
                                            "--workers", "2"};
  const pid_t orchestrator = testing::spawn(command, dir / "first.out", dir / "first.err");
  const testing::KillAtScopeExit kill_at_exit(orchestrator);

  // Wait until some runs are done and others are running, then kill -9 the orchestrator.
  std::set<std::string> completed_before;
  std::vector<pid_t> children;
  const bool mid_study = testing::wait_for(
      [&] {
        if (!std::filesystem::exists(db)) return false;
        try {
          const StoreReader store(db);
          completed_before.clear();
          children.clear();
          for (const auto& row : store.study_runs(expand_study(spec, "").study_id)) {
            if (row.run.status == RunStatus::Completed) completed_before.insert(row.run.run_id);
            if (row.run.status == RunStatus::Running && !row.run.job.empty()) {
              children.push_back(std::stoi(row.run.job));
            }
          }
          return !completed_before.empty() && !children.empty() && completed_before.size() < 5;
        } catch (const StoreError&) {
          return false;  // not created or migrated yet
        }
      },
      60s);
  ASSERT_TRUE(mid_study) << read_text(dir / "first.err");
  ASSERT_EQ(::kill(orchestrator, SIGKILL), 0);
  EXPECT_EQ(testing::wait_exit(orchestrator, 10s), 128 + SIGKILL);
  // Its children die with it at once (they would otherwise go on writing into their run
  // directories for seconds).
  for (pid_t child : children) {
    EXPECT_TRUE(testing::wait_for([&] { return testing::process_gone(child); }, 1s)) << child;
  }
  std::map<std::string, int> attempts_before;
  {
    const StoreReader store(db);
    for (const auto& id : completed_before) attempts_before[id] = store.run(id)->attempt;
  }

  const auto second = run_program(dir, command, 120s);
  ASSERT_EQ(second.exit_code, 0) << second.err << second.out;
  const StoreReader store(db);
  EXPECT_EQ(store.integrity_check(), "ok");
  const auto rows = store.study_runs(expand_study(spec, "").study_id);
  ASSERT_EQ(rows.size(), 6u);
  std::size_t requeued = 0;
  for (const auto& row : rows) {
    EXPECT_EQ(row.run.status, RunStatus::Completed) << row.run.run_id << " " << row.run.error;
    std::size_t started = 0;
    for (const auto& e : store.events(0, 10000, row.run.run_id)) {
      started += e.kind == "started";
      requeued += e.kind == "requeued";
    }
    if (completed_before.count(row.run.run_id)) {
      EXPECT_EQ(row.run.attempt, attempts_before[row.run.run_id]);  // not run again
      EXPECT_EQ(started, std::size_t(row.run.attempt));
    }
  }
  EXPECT_GE(requeued, children.size());  // the interrupted runs went back to the queue
}

}  // namespace
}  // namespace twinmix::orchestrator
