// The log a SLURM task writes on the shared filesystem (attempt-N.log: the output of `twinmix run`,
// progress lines included), read from where the last read stopped. It is the task's progress
// file: the dashboard's progress of a run on a cluster comes from here.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

class TaskLog {
 public:
  explicit TaskLog(std::filesystem::path path) : path_(std::move(path)) {}

  // The progress lines that appeared since the last call, oldest first; a line still being
  // written waits for its newline.
  std::vector<ProgressUpdate> read_new();
  // The last lines that were not progress (at most kTailLines), for the run's error.
  std::string tail() const;

  static constexpr std::size_t kTailLines = 20;

 private:
  std::filesystem::path path_;
  std::uintmax_t offset_ = 0;
  std::string partial_;
  std::deque<std::string> tail_;
};

}  // namespace twinmix::orchestrator
