// `twinmix study --backend slurm` end to end: the smoke tier of a small kneading-block study runs
// through a real single-node SLURM (slurm_cluster.h) with the real solver, and the database holds
// what the same study on local workers gives: the same run ids, the same curves bit for bit, the
// same figures from result.json. The name says StudyCommand: the sanitizer pass of
// scripts/test.sh leaves out the tests that drive whole SPH runs.
#include <gtest/gtest.h>

#include <cstring>

#include "orchestrator/store/store.h"
#include "tests/orchestrator/slurm_cluster.h"

namespace twinmix::orchestrator {
namespace {

using namespace std::chrono_literals;

class SlurmStudyCommand : public testing::SlurmClusterTest {};

// Two kneading blocks at 4 mm particles for 0.5 s: seconds per run, with <M>(t) of both volumes.
constexpr const char* kStudy = R"({
  "name": "slurm-smoke",
  "description": "two stagger angles of a kneading block, for the SLURM backend's test",
  "base": {"geometry": {"element": "kneading"}, "time": {"output_every_s": 0.1},
           "stability": {"max_density_deviation": 0.5}},
  "axes": {"geometry.stagger_deg": [30, 90]},
  "tiers": {"smoke": {"resolution.dp_mm": 4.0, "time.end_s": 0.5}}
})";

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_curves(const StoreReader& local, const StoreReader& slurm, const std::string& run_id) {
  const auto a = local.curves(run_id), b = slurm.curves(run_id);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (const auto& [volume, curve] : a) {
    const Curve& other = b.at(volume);
    ASSERT_EQ(curve.t_s.size(), other.t_s.size()) << volume;
    ASSERT_GT(curve.t_s.size(), 1u);
    for (std::size_t i = 0; i < curve.t_s.size(); ++i) {
      EXPECT_TRUE(same_bits(curve.t_s[i], other.t_s[i])) << volume << " t " << i;
      ASSERT_EQ(curve.m[i].has_value(), other.m[i].has_value()) << volume << " " << i;
      if (curve.m[i]) {
        EXPECT_TRUE(same_bits(*curve.m[i], *other.m[i])) << volume << " m " << i;
      }
    }
  }
}

// Every metric but the wall-clock ones, bit for bit.
void expect_same_metrics(const StoreReader& local, const StoreReader& slurm, const std::string& run_id) {
  auto a = local.metrics(run_id), b = slurm.metrics(run_id);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].first, b[i].first);
    if (a[i].first.find("wall") != std::string::npos) continue;
    ASSERT_EQ(a[i].second.has_value(), b[i].second.has_value()) << a[i].first;
    if (a[i].second) {
      EXPECT_TRUE(same_bits(*a[i].second, *b[i].second)) << a[i].first;
    }
  }
}

TEST_F(SlurmStudyCommand, SmokeStudyThroughSlurmMatchesLocalWorkersBitForBit) {
  testing::TempDir dir;
  testing::write_text(dir / "study.json", kStudy);
  const std::string binary = TWINMIX_BINARY;
  const auto local =
      testing::run_program(dir,
                           {binary, "study", dir / "study.json", "--db", dir / "local.db", "--tier",
                            "smoke", "--workers", "1", "--threads-per-run", "1"},
                           300s);
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const auto slurm =
      testing::run_program(dir,
                           {binary, "study", dir / "study.json", "--db", dir / "slurm.db", "--tier",
                            "smoke", "--backend", "slurm", "--workers", "2", "--threads-per-run",
                            "1", "--slurm-poll-s", "0.5", "--runs-dir", dir / "shared-runs"},
                           300s);
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_NE(slurm.err.find("SLURM job arrays"), std::string::npos) << slurm.err;

  const StoreReader a(dir / "local.db");
  const StoreReader b(dir / "slurm.db");
  const auto studies_a = a.studies(), studies_b = b.studies();
  ASSERT_EQ(studies_a.size(), 1u);
  ASSERT_EQ(studies_b.size(), 1u);
  EXPECT_EQ(studies_a[0].study.study_id, studies_b[0].study.study_id);
  const auto runs_a = a.study_runs(studies_a[0].study.study_id);
  const auto runs_b = b.study_runs(studies_b[0].study.study_id);
  ASSERT_EQ(runs_a.size(), 2u);
  ASSERT_EQ(runs_b.size(), runs_a.size());
  for (std::size_t i = 0; i < runs_a.size(); ++i) {
    const RunRecord &ra = runs_a[i].run, &rb = runs_b[i].run;
    SCOPED_TRACE(ra.run_id);
    EXPECT_EQ(ra.run_id, rb.run_id);
    EXPECT_EQ(ra.status, RunStatus::Completed);
    EXPECT_EQ(rb.status, RunStatus::Completed);
    EXPECT_EQ(ra.backend, "local");
    EXPECT_EQ(rb.backend, "slurm");
    EXPECT_NE(rb.job.find('_'), std::string::npos) << rb.job;  // an array task
    EXPECT_EQ(ra.particles_fluid, rb.particles_fluid);
    EXPECT_EQ(ra.particles_wall, rb.particles_wall);
    EXPECT_EQ(ra.steps, rb.steps);
    ASSERT_TRUE(ra.time_s && rb.time_s);
    EXPECT_TRUE(same_bits(*ra.time_s, *rb.time_s));
    expect_same_curves(a, b, ra.run_id);
    expect_same_metrics(a, b, ra.run_id);
    // The task's output went to the shared run directory, with its progress lines.
    const std::string log =
        testing::read_text(dir.path() / "shared-runs" / rb.run_id / "attempt-1.log");
    EXPECT_NE(log.find("\"event\":\"progress\""), std::string::npos);
  }
  EXPECT_EQ(a.integrity_check(), "ok");
  EXPECT_EQ(b.integrity_check(), "ok");
}

}  // namespace
}  // namespace twinmix::orchestrator
