#include "orchestrator/http/http_events.h"

#include "orchestrator/http/http_errors.h"

#include <memory>
#include <thread>

#include "orchestrator/http/http_json.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

constexpr std::size_t kEventsPerBatch = 200;

const char* kind_name(SchedulerEvent::Kind kind) {
  switch (kind) {
    case SchedulerEvent::Kind::Started:
      return "started";
    case SchedulerEvent::Kind::Progress:
      return "progress";
    case SchedulerEvent::Kind::Finished:
      return "finished";
    case SchedulerEvent::Kind::Error:
      return "error";
  }
  return "progress";
}

std::string sse_message(const std::string& type, const json& data, std::int64_t id = 0) {
  std::string out;
  if (id > 0) out += "id: " + std::to_string(id) + "\n";
  out += "event: " + type + "\n";
  out += "data: " + data.dump(-1, ' ', false, json::error_handler_t::replace) + "\n\n";
  return out;
}

std::int64_t parse_event_id(const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return std::stoll(text);
}

// What one stream has sent so far.
struct StreamState {
  std::int64_t last_event_id = 0;
  std::uint64_t seq = 0;
  bool started = false;
};

}  // namespace

void EventHub::publish(const SchedulerEvent& event) {
  json message = {{"kind", kind_name(event.kind)},
                  {"run_id", event.run_id},
                  {"attempt", event.attempt},
                  {"status", to_string(event.status)},
                  {"message", event.message}};
  if (event.kind == SchedulerEvent::Kind::Progress) {
    const auto& p = event.progress;
    message["sim_time_s"] = p.sim_time_s;
    message["end_time_s"] = p.end_time_s;
    message["elapsed_s"] = p.elapsed_s;
    message["eta_s"] = p.eta_s;
    message["step"] = p.step;
    message["progress"] = p.end_time_s > 0 ? std::min(1.0, p.sim_time_s / p.end_time_s) : 0.0;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    ++seq_;
    latest_[event.run_id.empty() ? "-" : event.run_id] = {seq_, std::move(message)};
    if (latest_.size() > kMaxRunsKept) {
      auto oldest = latest_.begin();
      for (auto it = latest_.begin(); it != latest_.end(); ++it)
        if (it->second.first < oldest->second.first) oldest = it;
      latest_.erase(oldest);
    }
  }
  changed_.notify_all();
}

void EventHub::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventHub::try_open(std::size_t limit) {
  std::size_t now = open_.load();
  while (now < limit) {
    if (open_.compare_exchange_weak(now, now + 1)) return true;
  }
  return false;
}

void EventHub::release() { open_.fetch_sub(1); }

bool EventHub::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

EventHub::Snapshot EventHub::wait(std::uint64_t since, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return closed_ || seq_ > since; });
  Snapshot out;
  out.seq = seq_;
  for (const auto& [run_id, entry] : latest_)
    if (entry.first > since) out.progress.push_back(entry.second);
  return out;
}

bool serve_events(const StoreReader& store, EventHub& hub, const httplib::Request& req,
                  httplib::Response& res, std::size_t max_streams) {
  if (!hub.try_open(max_streams)) {
    res.set_header("Retry-After", std::to_string(kRetryAfter_s));
    send_error(res, 503,
               "too many event streams open (" + std::to_string(max_streams) +
                   "); retry later or poll /api/studies");
    return false;
  }
  auto state = std::make_shared<StreamState>();
  state->last_event_id = parse_event_id(req.has_param("after") ? req.get_param_value("after")
                                                               : req.get_header_value("Last-Event-ID"));
  res.set_header("Cache-Control", "no-cache");
  res.set_header("X-Accel-Buffering", "no");
  res.set_chunked_content_provider(
      "text/event-stream", [&store, &hub, state](std::size_t, httplib::DataSink& sink) {
        if (hub.closed()) {
          sink.done();
          return false;
        }
        std::string text;
        if (!state->started) {
          state->started = true;
          text += "retry: 2000\n\n";
        }
        const auto snapshot = hub.wait(state->seq, EventHub::kHeartbeat);
        state->seq = snapshot.seq;
        try {
          for (const auto& e : store.events(state->last_event_id, kEventsPerBatch)) {
            text += sse_message("event", event_json(e), e.event_id);
            state->last_event_id = e.event_id;
          }
        } catch (const std::exception& e) {
          text += sse_message("error", {{"message", e.what()}});
        }
        for (const auto& p : snapshot.progress) text += sse_message("progress", p);
        if (text.empty()) text = ": heartbeat\n\n";
        if (!sink.write(text.data(), text.size())) return false;
        std::this_thread::sleep_for(EventHub::kMinBatchInterval);
        return true;
      },
      [&hub](bool) { hub.release(); });
  return true;
}

}  // namespace twinmix::orchestrator
