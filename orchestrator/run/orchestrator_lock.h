// One orchestrator per database: an exclusive flock() on <db>.lock, held while a Scheduler runs.
// The kernel drops it when the process dies however it dies (kill -9 included), so a restarted
// orchestrator that gets the lock knows that runs recorded as running were left by a dead one.
#pragma once

#include <string>

namespace twinmix::orchestrator {

class OrchestratorLock {
 public:
  // Throws std::runtime_error naming the holder's pid when another process holds it.
  explicit OrchestratorLock(const std::string& db_path);
  ~OrchestratorLock();
  OrchestratorLock(const OrchestratorLock&) = delete;
  OrchestratorLock& operator=(const OrchestratorLock&) = delete;

  static std::string path_for(const std::string& db_path) { return db_path + ".lock"; }

 private:
  int fd_ = -1;
};

}  // namespace twinmix::orchestrator
