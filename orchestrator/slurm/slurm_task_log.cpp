#include "orchestrator/slurm/slurm_task_log.h"

#include <fstream>

#include "orchestrator/run/progress_line.h"

namespace twinmix::orchestrator {
namespace {

constexpr std::size_t kReadChunk = 1 << 16;

}  // namespace

std::vector<ProgressUpdate> TaskLog::read_new() {
  std::vector<ProgressUpdate> out;
  std::ifstream in(path_, std::ios::binary);
  if (!in) return out;  // the task has not started yet
  in.seekg(std::streamoff(offset_));
  char buffer[kReadChunk];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    offset_ += std::uintmax_t(in.gcount());
    partial_.append(buffer, std::size_t(in.gcount()));
  }
  std::size_t start = 0;
  for (std::size_t nl; (nl = partial_.find('\n', start)) != std::string::npos; start = nl + 1) {
    const std::string line = partial_.substr(start, nl - start);
    if (auto progress = parse_progress_line(line)) {
      out.push_back(*progress);
    } else if (!line.empty()) {
      tail_.push_back(line);
      if (tail_.size() > kTailLines) tail_.pop_front();
    }
  }
  partial_.erase(0, start);
  return out;
}

std::string TaskLog::tail() const {
  std::string out;
  for (const auto& line : tail_) out += line + "\n";
  if (!partial_.empty()) out += partial_ + "\n";
  return out;
}

}  // namespace twinmix::orchestrator
