// The HTTP service: the JSON API over a Store and its Scheduler, live events, and the dashboard's
// static files. docs/api.md lists the endpoints. One HttpService per process, beside the one
// Scheduler; handlers run on the server's thread pool and only call the thread-safe Store and
// Scheduler methods. A bad request is answered with a JSON error, never an exception.
#pragma once

#include <httplib.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>
#include <atomic>

#include "orchestrator/http/http_cache.h"
#include "orchestrator/http/http_events.h"
#include "orchestrator/http/http_server.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"
#include "orchestrator/study/admission.h"

namespace twinmix::orchestrator {

// Evaluates the published trends on a study's results (the trend checker of issue 8).
using TrendEvaluator =
    std::function<nlohmann::json(const StoreReader& store, const StudyRecord& study)>;

struct HttpOptions {
  static constexpr std::size_t kDefaultMaxBodyBytes = 1 << 20;
  // Enough for a hundred polling clients plus open event streams, each holding a thread while
  // its connection is kept alive.
  static constexpr std::size_t kDefaultThreads = 128;
  // One request per connection: see keep_alive_max_requests.
  static constexpr std::size_t kDefaultKeepAliveMaxRequests = 1;

  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (see HttpService::port())
  std::string token;           // required when host is not loopback
  std::filesystem::path web_root;  // empty: no dashboard
  std::string cors_origin;     // empty: no CORS headers
  std::size_t max_body_bytes = kDefaultMaxBodyBytes;
  std::size_t threads = kDefaultThreads;
  // Event streams open at once (each holds a thread for as long as its client stays); beyond it
  // a new stream gets 503 with Retry-After, so that the other endpoints keep their threads.
  // 0: half the threads.
  std::size_t max_event_streams = 0;
  // Connections one client address may hold at once (http_server.h); beyond it 503 with
  // Retry-After before anything is read. 0: a quarter of the threads.
  std::size_t max_connections_per_client = 0;
  // Read-only connections the handlers read through (WAL: never blocked by the scheduler's
  // writes, nor by each other), each with the answers it gave while the database was unchanged;
  // 0 reads through the writing Store, and keeps no answers.
  std::size_t read_connections = 4;
  // Requests one connection may carry (1: every response closes its connection). An idle
  // kept-alive connection holds a server thread while it waits for its next request (measured
  // with cpp-httplib's own loop, which polled every 11 ms: docs/performance.md, "HTTP load").
  std::size_t keep_alive_max_requests = kDefaultKeepAliveMaxRequests;
  TrendEvaluator trends;  // empty: /trends answers 501
  // What a submitted study may ask of the machine (admission.h); allow_large is per request.
  AdmissionLimits admission = default_admission_limits();
};

class HttpService {
  using Request = httplib::Request;
  using Response = httplib::Response;

 public:
  // Throws std::invalid_argument when the options are unsafe (a non-loopback host without token).
  HttpService(Store& store, Scheduler& scheduler, HttpOptions options);
  ~HttpService();  // stop()
  HttpService(const HttpService&) = delete;
  HttpService& operator=(const HttpService&) = delete;

  // Binds the socket and starts serving on a thread of its own. Throws std::runtime_error when
  // the address cannot be bound.
  void start();
  // Ends open event streams, stops accepting and waits for the server thread.
  void stop();
  int port() const { return port_; }
  // Feed it from the Scheduler's listener.
  EventHub& events() { return events_; }
  const ClientConnections& connections() const { return server_.connections(); }
  // Answers one raw HTTP request in memory, through the same routes as the socket (no start()
  // needed): the fuzzer and the reliability tests use it.
  std::string answer(const std::string& raw_request) { return server_.answer(raw_request); }

 private:
  void routes();
  void submit_study(const httplib::Request& req, httplib::Response& res);
  void study(const StoreReader& db, const httplib::Request& req, httplib::Response& res) const;
  void study_runs(const StoreReader& db, const httplib::Request& req, httplib::Response& res) const;
  void cancel_study(const httplib::Request& req, httplib::Response& res);
  void trends(const httplib::Request& req, httplib::Response& res);
  void run(const httplib::Request& req, httplib::Response& res);
  void curves(const httplib::Request& req, httplib::Response& res);
  void section_picture(const httplib::Request& req, httplib::Response& res);
  std::optional<StudyRecord> find_study(const StoreReader& db, const std::string& id_or_name) const;
  // A read connection and the answers it gave.
  struct Reader {
    std::unique_ptr<StoreReader> store;  // null: the writing Store, and no cache
    std::unique_ptr<AnswerCache> cache;
  };
  // A read-only connection for this request, in turn.
  const StoreReader& reader() const;
  // Answers a GET whose body is a function of the database alone: from the cache of a read
  // connection while the database is unchanged, else by `compute` (whose 200 is kept).
  void answer_from(const Request& req, Response& res,
                   const std::function<void(const StoreReader&, Response&)>& compute) const;

  Store& store_;
  Scheduler& scheduler_;
  std::vector<Reader> readers_;
  mutable std::atomic<std::size_t> next_reader_{0};
  HttpOptions options_;
  EventHub events_;
  HttpServer server_;
  std::thread thread_;
  int port_ = 0;
  int listen_fd_ = -1;
};

}  // namespace twinmix::orchestrator
