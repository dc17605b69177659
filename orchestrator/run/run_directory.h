// The directory of one run: <runs root>/<run id>/ holding scene.json (the fully resolved scene:
// the whole input of the run), result.json and the other outputs of `twinmix run`, and one log per
// attempt (attempt-N.log: the child's stdout and stderr). Any backend that can run
// `twinmix run scene.json --out DIR` can execute the run from this directory alone.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::orchestrator {

class RunDirectory {
 public:
  RunDirectory(const std::filesystem::path& root, const std::string& run_id)
      : dir_(root / run_id) {}

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path scene_file() const { return dir_ / "scene.json"; }
  std::filesystem::path result_file() const { return dir_ / "result.json"; }
  std::filesystem::path log_file(int attempt) const {
    return dir_ / ("attempt-" + std::to_string(attempt) + ".log");
  }

  // Creates the directory, writes scene.json (atomically) and removes the result of an earlier
  // attempt, so that whatever result.json appears belongs to this attempt. Throws
  // std::filesystem::filesystem_error / std::runtime_error (disk full, permissions).
  void prepare(const nlohmann::json& scene) const;

 private:
  std::filesystem::path dir_;
};

// The default root for a store: <db path>.runs
std::filesystem::path default_runs_root(const std::string& db_path);

}  // namespace twinmix::orchestrator
