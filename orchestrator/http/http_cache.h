// Answers of the read endpoints kept while the database is unchanged. A read connection's
// PRAGMA data_version (Store::data_version) moves with every commit of any other connection, of
// this process or another, so an answer tagged with the version read before it was computed is
// current for as long as that connection reads the same version. One cache per read connection:
// the versions of two connections are not comparable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace twinmix::orchestrator {

class AnswerCache {
 public:
  // Beyond this many answers of one version the cache starts again (the keys are request paths
  // that found a study, so this is only a bound, never reached in use).
  static constexpr std::size_t kMaxEntries = 1024;

  // The answer kept for `key` at `version`, if any. Thread-safe.
  std::optional<std::string> find(const std::string& key, std::int64_t version) const;
  // Keeps an answer computed after `version` was read; a new version drops the old answers.
  void keep(const std::string& key, std::int64_t version, const std::string& body);

 private:
  mutable std::mutex mutex_;
  std::int64_t version_ = -1;
  std::map<std::string, std::string> entries_;
};

}  // namespace twinmix::orchestrator
