#include "orchestrator/slurm/slurm_batch.h"

#include <cctype>

namespace twinmix::orchestrator {
namespace {

constexpr std::size_t kMaxJobName = 64;

std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string threads_text(const LaunchRequest& task) { return std::to_string(task.threads); }

}  // namespace

std::filesystem::path exit_status_file(const LaunchRequest& request) {
  return std::filesystem::path(request.log_file).replace_extension(".exit");
}

std::string task_command_line(const std::filesystem::path& executable, const LaunchRequest& task) {
  return "OMP_NUM_THREADS=" + threads_text(task) + " " + sh_quote(executable.string()) + " run " +
         sh_quote(task.scene_file.string()) + " --out " + sh_quote(task.run_dir.string()) +
         " --threads " + threads_text(task) + " --progress jsonl --checkpoint-every-s " +
         seconds_text(task.checkpoint_every_s) +
         (task.packing_cache.empty() ? "" : " --packing-cache " + sh_quote(task.packing_cache.string()));
}

std::string array_batch_script(const std::filesystem::path& executable, const SlurmArray& array) {
  std::string s = "#!/bin/sh\n";
  s += "# twinmix: job array " + array.job_name + ", one run per task (docs/cluster.md)\n";
  s += "case \"${SLURM_ARRAY_TASK_ID:-}\" in\n";
  for (std::size_t i = 0; i < array.tasks.size(); ++i) {
    const LaunchRequest& t = array.tasks[i];
    s += "  " + std::to_string(i) + ") run=" + sh_quote(t.run_id) +
         " log=" + sh_quote(t.log_file.string()) +
         " status=" + sh_quote(exit_status_file(t).string()) + "\n";
    s += "     run_twinmix() { " + task_command_line(executable, t) + "; } ;;\n";
  }
  s += "  *) echo \"twinmix: no run for array task ${SLURM_ARRAY_TASK_ID:-?}\" >&2; exit 2 ;;\n";
  s += "esac\n";
  s += "echo \"twinmix: run $run, task ${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID} on "
       "$(hostname)\"\n";
  // The status is written last and renamed into place: whoever sees the file sees all of it,
  // and a task killed before the end (scancel, time limit) leaves none.
  s += "run_twinmix >\"$log\" 2>&1\n";
  s += "code=$?\n";
  s += "echo \"$code\" >\"$status.tmp\" && mv \"$status.tmp\" \"$status\"\n";
  s += "exit \"$code\"\n";
  return s;
}

std::vector<std::string> sbatch_arguments(const SlurmArray& array,
                                          const std::filesystem::path& script) {
  std::string range = "0-" + std::to_string(array.tasks.size() - 1);
  if (array.throttle > 0) range += "%" + std::to_string(array.throttle);
  std::vector<std::string> args = {
      "sbatch", "--parsable", "--array=" + range, "--job-name=" + array.job_name,
      "--cpus-per-task=" + std::to_string(array.resources.cpus_per_task),
      // The orchestrator's retry policy is the only retry: a task
      // SLURM requeued by itself would run an attempt twice.
      "--no-requeue", "--chdir=" + array.work_dir.string(), "--output=" + array.output.string()};
  if (array.resources.memory_mb > 0)
    args.push_back("--mem=" + std::to_string(array.resources.memory_mb) + "M");
  if (array.resources.time_limit_min > 0)
    args.push_back("--time=" + std::to_string(array.resources.time_limit_min));
  if (!array.partition.empty()) args.push_back("--partition=" + array.partition);
  if (!array.account.empty()) args.push_back("--account=" + array.account);
  if (array.after_earlier_arrays) args.push_back("--dependency=singleton");
  args.push_back(script.string());
  return args;
}

std::string parse_sbatch_job_id(const std::string& output) {
  const auto start = output.find_first_of("0123456789");
  if (start == std::string::npos) return "";
  const auto end = output.find_first_not_of("0123456789", start);
  const std::string id = output.substr(start, end - start);
  const char next = end == std::string::npos ? ';' : output[end];
  return next == ';' || next == '\n' || next == '\r' ? id : "";
}

std::string slurm_job_name(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (out.size() == kMaxJobName) break;
    out += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? char(c) : '_';
  }
  return out.empty() ? "twinmix" : out;
}

}  // namespace twinmix::orchestrator
