#include "orchestrator/slurm/slurm_queue.h"

#include <map>
#include <sstream>

namespace twinmix::orchestrator {
namespace {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t at; (at = line.find(separator, start)) != std::string::npos; start = at + 1)
    fields.push_back(line.substr(start, at - start));
  fields.push_back(line.substr(start));
  return fields;
}

std::string trim(const std::string& s) {
  const auto start = s.find_first_not_of(" \t\r");
  if (start == std::string::npos) return "";
  return s.substr(start, s.find_last_not_of(" \t\r") + 1 - start);
}

bool is_digits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

std::string slurm_task_name(const std::string& array_job, int index) {
  return array_job + "_" + std::to_string(index);
}

std::vector<std::string> squeue_task_options() {
  return {"--noheader", "--array", "--states=all", "--format=%F|%K|%T"};
}

std::vector<SlurmTaskRecord> parse_squeue_tasks(const std::string& text) {
  std::vector<SlurmTaskRecord> out;
  for (const auto& line : lines_of(text)) {
    const auto f = split(trim(line), '|');
    if (f.size() != 3 || !is_digits(f[0]) || !is_digits(f[1])) continue;
    out.push_back({f[0] + "_" + f[1], f[2], ""});
  }
  return out;
}

std::vector<std::string> sacct_task_options() {
  return {"--noheader", "--parsable2", "--allocations", "--format=JobID,State,ExitCode"};
}

std::vector<SlurmTaskRecord> parse_sacct_tasks(const std::string& text) {
  std::vector<SlurmTaskRecord> out;
  for (const auto& line : lines_of(text)) {
    const auto f = split(trim(line), '|');
    if (f.size() != 3) continue;
    const auto underscore = f[0].find('_');
    if (underscore == std::string::npos || !is_digits(f[0].substr(0, underscore)) ||
        !is_digits(f[0].substr(underscore + 1)))
      continue;
    out.push_back({f[0], f[1], f[2]});
  }
  return out;
}

std::vector<SlurmTaskRecord> parse_job_completions(const std::string& text) {
  std::vector<SlurmTaskRecord> out;
  for (const auto& line : lines_of(text)) {
    std::map<std::string, std::string> fields;
    for (const auto& token : split(line, ' ')) {
      const auto eq = token.find('=');
      if (eq != std::string::npos) fields[token.substr(0, eq)] = token.substr(eq + 1);
    }
    const std::string array_job = fields["ArrayJobId"], index = fields["ArrayTaskId"];
    if (!is_digits(array_job) || !is_digits(index) || fields["JobState"].empty()) continue;
    out.push_back({array_job + "_" + index, fields["JobState"], fields["ExitCode"]});
  }
  return out;
}

std::string slurm_config_value(const std::string& text, const std::string& key) {
  for (const auto& line : lines_of(text)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || trim(line.substr(0, eq)) != key) continue;
    return trim(line.substr(eq + 1));
  }
  return "";
}

}  // namespace twinmix::orchestrator
