// A real single-node SLURM for the tests of the SLURM backend (scripts/slurm_test_cluster.sh):
// started once per test process, before its first SLURM test, and stopped after its last; a
// watchdog stops it should the process die first. Tests skip, with the reason, where the SLURM
// and munge programs are not installed; where they are (CI), a cluster that fails to start is a
// failure, not a skip.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "orchestrator/slurm/slurm_process.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator::testing {

class SlurmClusterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    missing_ = missing_programs();
    if (!missing_.empty()) return;
    dir_ = std::make_unique<TempDir>();
    const std::string script = std::string(TWINMIX_SOURCE_DIR) + "/scripts/slurm_test_cluster.sh";
    const ProcessOutput started = run_process(
        {"bash", script, "start", (dir_->path() / "cluster").string(), std::to_string(::getpid())},
        std::chrono::seconds(60));
    if (!started.ok()) {
      start_error_ = "the test cluster did not start: " + started.describe() + "\n" + started.err +
                     read_text(dir_->path() / "cluster/log/slurmctld.log") +
                     read_text(dir_->path() / "cluster/log/slurmd.log");
      return;
    }
    ::setenv("SLURM_CONF", (dir_->path() / "cluster/etc/slurm.conf").c_str(), 1);
  }

  static void TearDownTestSuite() {
    if (!dir_) return;
    const std::string script = std::string(TWINMIX_SOURCE_DIR) + "/scripts/slurm_test_cluster.sh";
    run_process({"bash", script, "stop", (dir_->path() / "cluster").string()},
                std::chrono::seconds(60));
    ::unsetenv("SLURM_CONF");
    dir_.reset();
  }

  void SetUp() override {
    if (!missing_.empty()) GTEST_SKIP() << "SLURM is not installed (no " << missing_ << ")";
    ASSERT_TRUE(start_error_.empty()) << start_error_;
  }

  static std::filesystem::path cluster_dir() { return dir_->path() / "cluster"; }

 private:
  static std::string missing_programs() {
    std::string missing;
    for (const char* program :
         {"sbatch", "squeue", "scancel", "scontrol", "sinfo", "slurmctld", "slurmd", "munged"}) {
      const std::string check = std::string("command -v ") + program + " >/dev/null 2>&1";
      if (std::system(check.c_str()) != 0)
        missing += (missing.empty() ? "" : ", ") + std::string(program);
    }
    return missing;
  }

  static inline std::unique_ptr<TempDir> dir_;
  static inline std::string missing_, start_error_;
};

}  // namespace twinmix::orchestrator::testing
