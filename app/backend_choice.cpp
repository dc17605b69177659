// --backend local|slurm and the options of each, shared by `twinmix study` and `twinmix serve`.
// With SLURM, --workers is the throttle of each study's job arrays (sbatch --array=...%N): the
// cluster, not this machine, decides how many run; without it the cluster alone decides.
#include <cmath>
#include <stdexcept>
#include <thread>

#include "app/commands.h"
#include "orchestrator/run/local_backend.h"
#include "orchestrator/slurm/slurm_backend.h"

namespace twinmix::app {
namespace {

namespace orc = twinmix::orchestrator;

constexpr int kMaxWorkers = 100000;
constexpr double kMinPollS = 0.05;
constexpr double kMaxPollS = 3600;
constexpr double kDefaultSlurmPollS = 5;
// Local runs yield to the service's HTTP threads (and to the user's shell) when they saturate
// the cores (docs/performance.md, HTTP load).
constexpr int kLocalWorkerNice = 10;
constexpr int kMaxMemoryLimitMb = 1 << 24;  // 16 TiB

BackendChoice local_backend(const Args& args, int threads) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = int_flag(args, "--workers", std::max(1, cores / threads), 1, kMaxWorkers);
  orc::LocalBackendOptions local;
  local.executable = orc::current_executable();
  local.slots = std::size_t(workers);
  local.nice = kLocalWorkerNice;
  // MiB of address space per run (RLIMIT_AS; 0 = no limit): a run that needs more fails alone,
  // with its reason, instead of taking the machine and the service into swap.
  local.memory_limit_bytes =
      std::size_t(int_flag(args, "--memory-limit-mb", 0, 0, kMaxMemoryLimitMb)) << 20;
  return {std::make_unique<orc::LocalBackend>(local),
          std::to_string(workers) + " workers x " + std::to_string(threads) + " threads"};
}

BackendChoice slurm_backend(const Args& args, int threads) {
  orc::SlurmBackendOptions slurm;
  slurm.executable = orc::current_executable();
  slurm.partition = flag_value(args, "--partition", "");
  slurm.account = flag_value(args, "--account", "");
  slurm.throttle = has_flag(args, "--workers") ? int_flag(args, "--workers", 1, 1, kMaxWorkers) : 0;
  const double poll_s =
      number_flag(args, "--slurm-poll-s", kDefaultSlurmPollS, kMinPollS, kMaxPollS);
  slurm.state_poll = std::chrono::milliseconds(std::lround(poll_s * 1000));
  slurm.log_poll = std::min(slurm.log_poll, slurm.state_poll);
  std::string description = "SLURM job arrays, " + std::to_string(threads) + " CPUs per task";
  if (slurm.throttle > 0) description += ", at most " + std::to_string(slurm.throttle) + " at once";
  if (!slurm.partition.empty()) description += ", partition " + slurm.partition;
  if (!slurm.account.empty()) description += ", account " + slurm.account;
  return {std::make_unique<orc::SlurmBackend>(slurm), description};
}

}  // namespace

BackendChoice make_backend(const Args& args, int threads) {
  const std::string backend = flag_value(args, "--backend", "local");
  if (backend == "local") {
    for (const char* flag : {"--partition", "--account", "--slurm-poll-s"})
      if (has_flag(args, flag))
        throw std::invalid_argument(std::string(flag) + " needs --backend slurm");
    return local_backend(args, threads);
  }
  if (backend == "slurm") return slurm_backend(args, threads);
  throw std::invalid_argument("--backend is local or slurm, not " + backend);
}

orc::AdmissionLimits admission_flags(const Args& args) {
  constexpr int kMaxMemoryMb = 1 << 30;
  constexpr int kMaxRuns = 100000000;
  orc::AdmissionLimits limits = orc::default_admission_limits();
  if (has_flag(args, "--max-run-memory-mb")) {
    limits.max_memory_bytes =
        double(int_flag(args, "--max-run-memory-mb", 0, 1, kMaxMemoryMb)) * double(1 << 20);
  }
  if (has_flag(args, "--max-run-core-hours")) {
    constexpr double kSecondsPerHour = 3600;
    limits.max_core_seconds = number_flag(args, "--max-run-core-hours", 0, 1e-3, 1e12) * kSecondsPerHour;
  }
  limits.max_runs = std::size_t(int_flag(args, "--max-study-runs", int(limits.max_runs), 1, kMaxRuns));
  limits.allow_large = has_flag(args, "--allow-large-study");
  return limits;
}

}  // namespace twinmix::app
