#include "orchestrator/http/http_cache.h"

namespace twinmix::orchestrator {

std::optional<std::string> AnswerCache::find(const std::string& key, std::int64_t version) const {
  std::lock_guard lock(mutex_);
  if (version != version_) return std::nullopt;
  const auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

void AnswerCache::keep(const std::string& key, std::int64_t version, const std::string& body) {
  std::lock_guard lock(mutex_);
  // A thread that read an older version may finish last: its answer then replaces the newer
  // ones, which costs misses, never a stale answer (a lookup must present the version it read).
  if (version != version_ || entries_.size() >= kMaxEntries) {
    entries_.clear();
    version_ = version;
  }
  entries_[key] = body;
}

}  // namespace twinmix::orchestrator
