// The SQLite store: schema and migrations, submission semantics, the failure policy,
// cancellation, exact curves and the views of docs/database.md.
#include "orchestrator/store/store.h"

#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "orchestrator/store/schema.h"
#include "orchestrator/study/study.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using testing::channel_grid_study;
using testing::TempDir;

ExpandedStudy grid(const std::string& name = "grid") {
  ExpandedStudy s = expand_study(channel_grid_study(name), "");
  EXPECT_TRUE(s.ok()) << format_study_errors(s.errors);
  return s;
}

std::string one_value(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
  std::string out;
  if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0)) {
    out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  }
  sqlite3_finalize(s);
  return out;
}

// Runs every queued run of the store to completion with this result.
void complete_all(Store& store, const RunResult& result) {
  while (auto claim = store.claim_next("test")) {
    ASSERT_TRUE(store.import_result(claim->run_id, claim->attempt, result, json::object()));
  }
}

RunResult result_with_curve(std::vector<double> t, std::vector<std::optional<double>> m) {
  RunResult r;
  r.status = run::result::Status::Completed;
  r.curves.t_s = std::move(t);
  r.curves.volume_one = m;
  r.curves.volume_two = std::move(m);
  return r;
}

TEST(Store, NewDatabaseIsMigratedInWalModeAndReopens) {
  TempDir dir;
  const std::string db = dir / "s.db";
  EXPECT_THROW(StoreReader{db}, StoreError);  // nothing there yet
  {
    Store store(db);
    EXPECT_EQ(store.schema_version(), latest_schema_version());
    store.submit(grid(), 3);
  }
  Store again(db);
  EXPECT_EQ(again.schema_version(), latest_schema_version());
  EXPECT_EQ(again.studies().size(), 1u);
  Database raw(db, Database::Access::ReadOnly);
  EXPECT_EQ(one_value(raw.handle(), "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(one_value(raw.handle(), "SELECT COUNT(*) FROM runs"), "6");
  const StoreReader reader(db);
  EXPECT_EQ(reader.integrity_check(), "ok");
}

TEST(Store, ResubmissionStartsNothingAndOneChangedValueStartsOne) {
  TempDir dir;
  Store store(dir / "s.db");
  const SubmitOutcome first = store.submit(grid(), 3);
  EXPECT_FALSE(first.existed);
  EXPECT_EQ(first.runs, 6u);
  EXPECT_EQ(first.queued, 6u);
  complete_all(store, result_with_curve({0, 1}, {0.1, 0.2}));

  const SubmitOutcome again = store.submit(grid(), 3);
  EXPECT_TRUE(again.existed);
  EXPECT_EQ(again.started(), 0u);
  EXPECT_EQ(again.reused, 6u);
  EXPECT_FALSE(store.claim_next("test").has_value());

  // One scene value changed: a list study of the same six points but one.
  json list = {{"name", "list"}, {"base", testing::channel_scene()}, {"points", json::array()}};
  for (const auto& p : grid().points) list["points"].push_back(p.parameters);
  list["points"][4]["fluid.viscosity_pa_s"] = 4e-3;
  const ExpandedStudy changed = expand_study(list, "");
  ASSERT_TRUE(changed.ok()) << format_study_errors(changed.errors);
  const SubmitOutcome third = store.submit(changed, 3);
  EXPECT_EQ(third.queued, 1u);
  EXPECT_EQ(third.reused, 5u);
}

TEST(Store, FailedAttemptsAreRetriedThenFailedAndResubmissionRetriesAgain) {
  TempDir dir;
  Store store(dir / "s.db");
  ExpandedStudy s = grid();
  s.points.resize(1);
  store.submit(s, 2);
  Failure f;
  f.signal = 9;
  f.error = "killed by signal 9";
  auto claim = store.claim_next("test");
  EXPECT_EQ(store.record_failure(claim->run_id, claim->attempt, f, json::object()),
            RunStatus::Queued);
  claim = store.claim_next("test");
  EXPECT_EQ(claim->attempt, 2);
  f.signal.reset();
  f.exit_code = 1;
  EXPECT_EQ(store.record_failure(claim->run_id, claim->attempt, f, json::object()),
            RunStatus::Failed);
  auto run = store.run(claim->run_id);
  EXPECT_EQ(run->status, RunStatus::Failed);
  EXPECT_EQ(run->exit_code, 1);
  EXPECT_EQ(run->failures, 2);
  // The first failure is in the event log with its signal.
  bool saw_signal = false;
  for (const auto& e : store.events(0, 100, claim->run_id)) {
    if (e.kind == "retry" && e.detail.value("signal", 0) == 9) saw_signal = true;
  }
  EXPECT_TRUE(saw_signal);
  // A stale report for an old attempt changes nothing.
  EXPECT_EQ(store.record_failure(claim->run_id, 1, f, json::object()), RunStatus::Failed);
  EXPECT_EQ(store.submit(s, 2).requeued, 1u);
  EXPECT_EQ(store.claim_next("test")->attempt, 3);
}

TEST(Store, CancelLeavesRunsThatAnotherLiveStudyNeeds) {
  TempDir dir;
  Store store(dir / "s.db");
  const ExpandedStudy a = grid("a");
  ExpandedStudy b = expand_study(channel_grid_study("b"), "");  // same runs, another study
  b.spec["description"] = "another";
  b.study_id = "bbbbbbbbbbbbbbbb";
  store.submit(a, 3);
  store.submit(b, 3);
  const auto running = store.claim_next("test");
  CancelOutcome out = store.cancel_study(a.study_id);
  EXPECT_TRUE(out.found);
  EXPECT_EQ(out.cancelled_queued, 0u);  // study b still wants them all
  EXPECT_TRUE(out.cancelled_running.empty());
  out = store.cancel_study(b.study_id);
  EXPECT_EQ(out.cancelled_queued, 5u);
  ASSERT_EQ(out.cancelled_running.size(), 1u);
  EXPECT_EQ(out.cancelled_running[0].first, running->run_id);
  EXPECT_FALSE(store.record_progress(running->run_id, running->attempt, {}));  // told to stop
  EXPECT_FALSE(store.cancel_study("no-such-study").found);
  EXPECT_TRUE(store.study_status(a.study_id)->counts.settled());
  // Cancelled before any run made progress: the study's progress is what was computed, 0.
  EXPECT_EQ(store.study_status(b.study_id)->counts.cancelled, 6u);
  EXPECT_DOUBLE_EQ(store.study_status(b.study_id)->progress, 0.0);
  EXPECT_EQ(store.submit(a, 3).requeued, 6u);  // submitting again revives it
}

// `twinmix study` claims only its own study's runs: another study queued in the same database
// earlier waits, and its runs are still there for their own orchestrator.
TEST(Store, ClaimingForOneStudyLeavesAnotherStudysQueuedRuns) {
  TempDir dir;
  Store store(dir / "s.db");
  const ExpandedStudy first = grid("first");
  json other_spec = channel_grid_study("other");
  other_spec["base"]["fluid"]["viscosity_pa_s"] = 4e-3;  // other runs: another base
  other_spec["axes"].erase("fluid.viscosity_pa_s");
  const ExpandedStudy other = expand_study(other_spec, "");
  ASSERT_TRUE(other.ok()) << format_study_errors(other.errors);
  store.submit(first, 3);  // queued first: first in line for a claim of any study
  store.submit(other, 3);
  std::set<std::string> claimed;
  while (auto claim = store.claim_next("test", other.study_id)) claimed.insert(claim->run_id);
  std::set<std::string> others;
  for (const auto& p : other.points) others.insert(p.run_id);
  EXPECT_EQ(claimed, others);
  EXPECT_EQ(std::size_t(store.study_status(first.study_id)->counts.queued), first.points.size());
  const auto any = store.claim_next("test");  // no study named: the first study's runs
  ASSERT_TRUE(any.has_value());
  EXPECT_EQ(others.count(any->run_id), 0u);
}

TEST(Store, CurvesAreStoredBitForBit) {
  TempDir dir;
  Store store(dir / "s.db");
  ExpandedStudy s = grid();
  s.points.resize(1);
  store.submit(s, 3);
  const ResultRead read = parse_result(testing::awkward_result());
  ASSERT_TRUE(read.result) << read.error;
  const auto claim = store.claim_next("test");
  ASSERT_TRUE(store.import_result(claim->run_id, claim->attempt, *read.result, json::object()));
  const auto curves = store.curves(claim->run_id);
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& [volume, curve] : curves) {
    const auto& expected =
        volume == "one" ? read.result->curves.volume_one : read.result->curves.volume_two;
    ASSERT_EQ(curve.m.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(std::memcmp(&curve.t_s[i], &read.result->curves.t_s[i], sizeof(double)), 0);
      ASSERT_EQ(curve.m[i].has_value(), expected[i].has_value());
      if (expected[i]) {
        EXPECT_EQ(std::memcmp(&*curve.m[i], &*expected[i], sizeof(double)), 0);
      }
    }
  }
  const auto run = store.run(claim->run_id);
  EXPECT_EQ(run->status, RunStatus::Completed);
  EXPECT_EQ(run->particles_fluid, 1000);
  EXPECT_EQ(run->progress, 1.0);
  std::map<std::string, std::optional<double>> metrics;
  for (const auto& [name, value] : store.metrics(claim->run_id)) metrics[name] = value;
  EXPECT_EQ(metrics.at("error_indicators.couette_l2"), 0.012);
  EXPECT_EQ(metrics.at("diagnostics.max_density_deviation"), 0.0031);
  EXPECT_EQ(metrics.count("diagnostics.note"), 0u);
}

TEST(Store, ViewsGiveFinalMixingAndInterpolatedTimesToReachLevels) {
  TempDir dir;
  Store store(dir / "s.db");
  ExpandedStudy s = grid();
  store.submit(s, 3);
  auto claim = store.claim_next("test");
  // <M> crosses 0.8 between t = 1 (0.5) and t = 2 (1.0): t = 1.6; 0.9 at t = 1.8.
  store.import_result(claim->run_id, claim->attempt,
                      result_with_curve({0, 1, 2, 3}, {0, 0.5, 1.0, 0.95}), json::object());
  const auto figures = store.mixing_figures(claim->run_id);
  ASSERT_EQ(figures.count("one"), 1u);
  EXPECT_EQ(figures.at("one").final_m, 0.95);
  EXPECT_EQ(figures.at("one").final_t_s, 3.0);
  EXPECT_NEAR(*figures.at("one").t_m08_s, 1.6, 1e-12);
  EXPECT_NEAR(*figures.at("one").t_m09_s, 1.8, 1e-12);
  claim = store.claim_next("test");
  store.import_result(claim->run_id, claim->attempt, result_with_curve({0, 1}, {0.1, 0.2}),
                      json::object());
  EXPECT_FALSE(store.mixing_figures(claim->run_id).at("one").t_m08_s.has_value());  // never

  // The per-study view has the parameters as columns.
  Database raw(store.path(), Database::Access::ReadOnly);
  const std::string view = study_view_name(s.study_id);
  EXPECT_EQ(one_value(raw.handle(), "SELECT COUNT(*) FROM \"" + view + "\""), "6");
  EXPECT_EQ(one_value(raw.handle(),
                      "SELECT \"fluid.viscosity_pa_s\" FROM \"" + view + "\" WHERE point = 1"),
            "0.002");
  EXPECT_EQ(one_value(raw.handle(), "SELECT COUNT(*) FROM study_run_parameters"), "12");
  EXPECT_EQ(one_value(raw.handle(), "SELECT completed FROM study_status"), "2");
}

TEST(Store, HostileTextIsStoredVerbatim) {
  TempDir dir;
  Store store(dir / "s.db");
  json spec = channel_grid_study("x'); DROP TABLE runs; --");
  spec["description"] = "\"quoted\" and 'single' ; DELETE FROM studies";
  const ExpandedStudy s = expand_study(spec, "");
  ASSERT_TRUE(s.ok());
  store.submit(s, 3);
  const auto found = store.find_study("x'); DROP TABLE runs; --");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->description, spec["description"]);
  EXPECT_EQ(store.study_runs(s.study_id).size(), 6u);
  EXPECT_EQ(store.integrity_check(), "ok");
}

TEST(Store, ProvenanceColumnsComeFromTheDocument) {
  TempDir dir;
  Store store(dir / "s.db");
  ExpandedStudy s = grid();
  s.points.resize(1);
  store.submit(s, 3);
  const auto claim = store.claim_next("test");
  const json provenance = {{"git_commit", "abc"},
                           {"git_dirty", true},
                           {"versions", {{"sqlite", "3.40.1"}, {"eigen", "3.4.0"}}},
                           {"threads", 2},
                           {"command", "twinmix run scene.json"},
                           {"wall_seconds", 1.5}};
  store.import_result(claim->run_id, claim->attempt, result_with_curve({0}, {0}), provenance);
  Database raw(store.path(), Database::Access::ReadOnly);
  EXPECT_EQ(one_value(raw.handle(),
                      "SELECT git_commit || git_dirty || sqlite_version || "
                      "eigen_version || threads FROM provenance"),
            "abc13.40.13.4.02");
  ASSERT_EQ(store.provenance(claim->run_id).size(), 1u);
  EXPECT_EQ(store.provenance(claim->run_id)[0]["command"], "twinmix run scene.json");
}

}  // namespace
}  // namespace twinmix::orchestrator
