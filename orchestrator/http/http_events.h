// Live updates as server-sent events (GET /api/events). Two sources feed a stream: the events
// table of the store (submitted, started, finished, cancelled, ...; each sent with its event id,
// so that a client reconnecting with Last-Event-ID misses none) and the progress of running runs,
// which the Scheduler's listener publishes here and which is kept in memory only, the latest per
// run. A stream sends at most one batch per kMinBatchInterval and a comment line as heartbeat.
#pragma once

#include <atomic>

#include <httplib.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"

namespace twinmix::orchestrator {

class EventHub {
 public:
  static constexpr std::chrono::milliseconds kMinBatchInterval{250};
  static constexpr std::chrono::seconds kHeartbeat{15};

  // Called from the Scheduler's listener (any thread).
  void publish(const SchedulerEvent& event);
  // Ends every open stream (at shutdown); publish() does nothing afterwards.
  void close();
  bool closed() const;

  // Counts the open streams: try_open() admits one more while fewer than `limit` are open;
  // every admitted stream calls release() once when it ends.
  bool try_open(std::size_t limit);
  void release();
  std::size_t open_streams() const { return open_.load(); }

  struct Snapshot {
    std::uint64_t seq = 0;
    std::vector<nlohmann::json> progress;  // the latest progress of each run changed after `since`
  };
  // Waits until something newer than `since` is published, the timeout passes or the hub closes.
  Snapshot wait(std::uint64_t since, std::chrono::milliseconds timeout) const;

 private:
  static constexpr std::size_t kMaxRunsKept = 4096;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::uint64_t seq_ = 0;
  bool closed_ = false;
  std::atomic<std::size_t> open_{0};
  std::map<std::string, std::pair<std::uint64_t, nlohmann::json>> latest_;  // by run id
};

// GET /api/events[?after=EVENT_ID]: a text/event-stream that lasts until the client goes or the
// hub closes; 503 with Retry-After when `max_streams` are open already. True when it opened.
bool serve_events(const StoreReader& store, EventHub& hub, const httplib::Request& req,
                  httplib::Response& res, std::size_t max_streams);

}  // namespace twinmix::orchestrator
