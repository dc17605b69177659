// The SLURM backend's pieces that need no cluster: what squeue, sacct and the job-completion log
// say about array tasks, what their states mean, the batch script and sbatch command of a job
// array, the resources it asks for, and the task log that carries progress.
#include <gtest/gtest.h>

#include <algorithm>

#include "orchestrator/slurm/slurm_batch.h"
#include "orchestrator/slurm/slurm_queue.h"
#include "orchestrator/slurm/slurm_resources.h"
#include "orchestrator/slurm/slurm_task_log.h"
#include "orchestrator/slurm/slurm_task_state.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

bool contains(const std::vector<std::string>& args, const std::string& arg) {
  return std::find(args.begin(), args.end(), arg) != args.end();
}

LaunchRequest task(const std::string& root, const std::string& run_id, int attempt) {
  const std::filesystem::path dir = std::filesystem::path(root) / run_id;
  return {run_id,
          attempt,
          dir,
          dir / "scene.json",
          dir / ("attempt-" + std::to_string(attempt) + ".log"),
          2,
          "demo-0123"};
}

TEST(SlurmQueue, SqueueLinesGiveOneRecordPerTask) {
  const auto records = parse_squeue_tasks("12|0|RUNNING\n12|1|PENDING\n13|4|CANCELLED\nnoise\n");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].task, "12_0");
  EXPECT_EQ(records[0].state, "RUNNING");
  EXPECT_EQ(records[2].task, "13_4");
  EXPECT_EQ(records[2].state, "CANCELLED");
}

TEST(SlurmQueue, SacctLinesSkipPendingRangesAndKeepExitCodes) {
  const auto records =
      parse_sacct_tasks("12_3|CANCELLED by 0|0:15\n12_[4-9%2]|PENDING|0:0\n12_5|TIMEOUT|0:0\n");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].task, "12_3");
  EXPECT_EQ(slurm_state_name(records[0].state), "CANCELLED");
  EXPECT_EQ(records[0].exit_code, "0:15");
  EXPECT_EQ(records[1].state, "TIMEOUT");
}

TEST(SlurmQueue, JobCompletionLogLinesOfArrayTasks) {
  // As jobcomp/filetxt of slurm-wlm 22.05 writes them (abridged); the second is no array task.
  const std::string log =
      "JobId=5 UserId=root(0) GroupId=root(0) Name=twinmix-demo JobState=CANCELLED "
      "Partition=debug TimeLimit=5 NodeCnt=1 ArrayJobId=2 ArrayTaskId=0 DerivedExitCode=0:0 "
      "ExitCode=0:15 \n"
      "JobId=7 UserId=root(0) Name=other JobState=COMPLETED ExitCode=0:0 \n";
  const auto records = parse_job_completions(log);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].task, "2_0");
  EXPECT_EQ(records[0].state, "CANCELLED");
  EXPECT_EQ(records[0].exit_code, "0:15");
}

TEST(SlurmQueue, ConfigValue) {
  const std::string config =
      "JobCompHost             = localhost\nJobCompLoc              = /var/log/slurm/jobcomp\n"
      "JobCompType             = jobcomp/filetxt\n";
  EXPECT_EQ(slurm_config_value(config, "JobCompLoc"), "/var/log/slurm/jobcomp");
  EXPECT_EQ(slurm_config_value(config, "JobCompType"), "jobcomp/filetxt");
  EXPECT_EQ(slurm_config_value(config, "JobComp"), "");
}

TEST(SlurmTaskState, PhasesAndReasons) {
  EXPECT_EQ(slurm_phase("PENDING"), SlurmPhase::Waiting);
  EXPECT_EQ(slurm_phase("RUNNING"), SlurmPhase::Running);
  EXPECT_EQ(slurm_phase("COMPLETING"), SlurmPhase::Running);
  EXPECT_EQ(slurm_phase("SOMETHING_NEW"), SlurmPhase::Running);  // asked again, never doubled
  for (const char* ended : {"COMPLETED", "FAILED", "CANCELLED by 0", "TIMEOUT", "OUT_OF_MEMORY",
                            "NODE_FAIL", "PREEMPTED"}) {
    EXPECT_EQ(slurm_phase(ended), SlurmPhase::Ended) << ended;
  }
  EXPECT_EQ(slurm_end_reason("COMPLETED"), "");
  EXPECT_EQ(slurm_end_reason("CANCELLED by 1000"), "cancelled");
  EXPECT_NE(slurm_end_reason("OUT_OF_MEMORY").find("out of memory"), std::string::npos);
  EXPECT_NE(slurm_end_reason("TIMEOUT").find("timed out"), std::string::npos);
}

TEST(SlurmBatch, SbatchAsksForAThrottledArrayWithTheRunsResources) {
  SlurmArray array;
  array.job_name = slurm_job_name("twinmix-demo smoke/1-0123");
  array.tasks = {task("/shared/runs", "aa", 1), task("/shared/runs", "bb", 2),
                 task("/shared/runs", "cc", 1)};
  array.resources = {2, 1536, 45};
  array.throttle = 2;
  array.after_earlier_arrays = true;
  array.partition = "compute";
  array.account = "proj42";
  array.work_dir = "/shared/runs";
  array.output = "/shared/runs/_slurm/x-%A_%a.out";
  const auto args = sbatch_arguments(array, "/shared/runs/_slurm/x.sh");
  EXPECT_EQ(array.job_name, "twinmix-demo_smoke_1-0123");
  EXPECT_EQ(args.front(), "sbatch");
  EXPECT_EQ(args.back(), "/shared/runs/_slurm/x.sh");
  for (const char* expected :
       {"--parsable", "--array=0-2%2", "--job-name=twinmix-demo_smoke_1-0123", "--cpus-per-task=2",
        "--mem=1536M", "--time=45", "--partition=compute", "--account=proj42",
        "--dependency=singleton", "--no-requeue", "--chdir=/shared/runs"}) {
    EXPECT_TRUE(contains(args, expected)) << expected;
  }
  array.throttle = 0;
  array.after_earlier_arrays = false;
  array.partition.clear();
  array.account.clear();
  array.resources = {1, 0, 0};
  const auto plain = sbatch_arguments(array, "x.sh");
  EXPECT_TRUE(contains(plain, "--array=0-2"));
  for (const auto& arg : plain) {
    EXPECT_EQ(arg.rfind("--partition", 0), std::string::npos);
    EXPECT_EQ(arg.rfind("--mem", 0), std::string::npos);
    EXPECT_EQ(arg.rfind("--time", 0), std::string::npos);
    EXPECT_EQ(arg.rfind("--dependency", 0), std::string::npos);
  }
}

TEST(SlurmBatch, ScriptRunsTheTaskOfItsIndexAndWritesTheExitStatusLast) {
  testing::TempDir dir;
  const std::string fake = dir / "fake-twinmix";
  testing::write_text(fake,
                      "#!/bin/sh\necho \"args: $*\"\necho '{\"event\":\"progress\"}' >&2\n"
                      "exit 7\n");
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  SlurmArray array;
  array.job_name = "twinmix-test";
  array.tasks = {task(dir.path().string(), "aa", 1), task(dir.path().string(), "b'b", 3)};
  for (const auto& t : array.tasks) std::filesystem::create_directories(t.run_dir);
  testing::write_text(dir / "batch.sh", array_batch_script(fake, array));
  // Task 1 as SLURM would run it: its run only, output into the attempt log, status beside it.
  const std::string command =
      "SLURM_ARRAY_TASK_ID=1 sh " + (dir / "batch.sh") + " > " + (dir / "script.out") + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 7);
  const LaunchRequest& second = array.tasks[1];
  const std::string log = testing::read_text(second.log_file);
  EXPECT_NE(log.find("args: run " + second.scene_file.string() + " --out " +
                     second.run_dir.string() + " --threads 2 --progress jsonl"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("\"progress\""), std::string::npos);
  EXPECT_EQ(testing::read_text(exit_status_file(second)), "7\n");
  EXPECT_EQ(exit_status_file(second).filename(), "attempt-3.exit");
  EXPECT_FALSE(std::filesystem::exists(array.tasks[0].log_file));
  EXPECT_NE(task_command_line(fake, second).find("OMP_NUM_THREADS=2 "), std::string::npos);
}

TEST(SlurmBatch, SbatchJobIdWithAndWithoutCluster) {
  EXPECT_EQ(parse_sbatch_job_id("1234\n"), "1234");
  EXPECT_EQ(parse_sbatch_job_id("1234;cluster-a\n"), "1234");
  EXPECT_EQ(parse_sbatch_job_id("sbatch: error: Batch job submission failed\n"), "");
  EXPECT_EQ(parse_sbatch_job_id(""), "");
}

TEST(SlurmResources, MemoryAndTimeFromTheCostEstimateTheLargestCoversTheArray) {
  CostEstimate small;
  small.particles_fluid = 100000;
  small.particles_wall = 28000;
  small.core_seconds = 1440;
  const SlurmResources one = resources_for_run(small, 4);
  EXPECT_EQ(one.cpus_per_task, 4);
  EXPECT_EQ(one.memory_mb, kBaseMemoryMb + 245);  // 128 000 particles x 2 x 1000 B = 244.1 MiB
  EXPECT_EQ(one.time_limit_min, 60);               // 1440 core-s / 4 cores x 10 / 60
  CostEstimate tiny;
  tiny.particles_fluid = 10;
  tiny.core_seconds = 1;
  EXPECT_EQ(resources_for_run(tiny, 1).time_limit_min, kMinTimeLimitMin);
  CostEstimate unknown;
  unknown.error = "no setup";
  const SlurmResources none = resources_for_run(unknown, 1);
  EXPECT_EQ(none.memory_mb, 0);
  const SlurmResources both = covering(one, resources_for_run(tiny, 1));
  EXPECT_EQ(both.cpus_per_task, 4);
  EXPECT_EQ(both.memory_mb, one.memory_mb);
  EXPECT_EQ(both.time_limit_min, 60);
  EXPECT_EQ(covering(one, none).memory_mb, 0);  // one run without an estimate: the default
}

TEST(SlurmTaskLog, ReadsOnFromWhereItStoppedAndKeepsTheTail) {
  testing::TempDir dir;
  const std::string path = dir / "attempt-1.log";
  TaskLog log(path);
  EXPECT_TRUE(log.read_new().empty());  // not started yet
  testing::write_text(path,
                      "solver: starting\n"
                      "{\"event\":\"progress\",\"t_s\":0.5,\"end_s\":1,\"step\":5,\"wall_s\":1,"
                      "\"eta_s\":1}\n{\"event\":\"progr");
  auto progress = log.read_new();
  ASSERT_EQ(progress.size(), 1u);
  EXPECT_DOUBLE_EQ(progress[0].sim_time_s, 0.5);
  std::ofstream(path, std::ios::app)
      << "ess\",\"t_s\":1,\"end_s\":1,\"step\":10,\"wall_s\":2,\"eta_s\":0}\nsolver: done\n";
  progress = log.read_new();
  ASSERT_EQ(progress.size(), 1u);
  EXPECT_EQ(progress[0].step, 10);
  EXPECT_EQ(log.tail(), "solver: starting\nsolver: done\n");
}

}  // namespace
}  // namespace twinmix::orchestrator
