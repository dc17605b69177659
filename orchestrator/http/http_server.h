// The service's HTTP server: cpp-httplib's request processing on its thread pool, with a cap on
// the connections one client address may hold at once (issue 22). cpp-httplib 0.11 has no such
// cap, and every open connection holds a pool thread while it waits for its request, so 200
// connections that never send a byte would take every thread for the read timeout and leave
// /api/health unanswered.
//
// A client at its cap that opens one more connection evicts its own oldest idle one (no request
// in progress: waiting for its first or next request), which is answered 503 with Retry-After
// and closed; when none of its connections is idle the new one is refused so. A request in
// progress is never cut. Event streams do not count: they have their own cap (HttpOptions::
// max_event_streams). On loopback every local client has the address 127.0.0.1 (a browser, the
// CLI, a script), and a new request still gets in because it evicts an idle connection rather
// than waiting behind it. The connections within the cap are processed as cpp-httplib does (its
// keep-alive loop, read and write timeouts) through its own process_request.
#pragma once

#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "orchestrator/http/http_in_process.h"

namespace twinmix::orchestrator {

// The connections open per client address, in the order they came.
class ClientConnections {
 public:
  struct Connection {
    socket_t sock;
    bool idle = true;      // no request in progress
    bool counted = true;   // false once it became an event stream
    bool evicted = false;  // closed by a newer connection of its client
  };
  using Handle = std::shared_ptr<Connection>;

  explicit ClientConnections(std::size_t max_per_client) : max_per_client_(max_per_client) {}
  // A slot for a new connection of `client`; at the cap, the client's oldest idle connection
  // is evicted (answered 503, shut down) to make room; null when none is idle.
  Handle take(const std::string& client, socket_t sock);
  void give_back(const std::string& client, const Handle& connection);
  // A request starts or ends on the connection (in progress: never evicted).
  void set_idle(const Handle& connection, bool idle);
  void stop_counting(const Handle& connection);
  std::size_t counted(const std::string& client) const;
  std::size_t max_per_client() const { return max_per_client_; }

 private:
  std::size_t max_per_client_;
  mutable std::mutex mutex_;
  std::map<std::string, std::list<Handle>> open_;
};

class HttpServer : public InProcessServer {
 public:
  explicit HttpServer(std::size_t max_connections_per_client)
      : connections_(max_connections_per_client) {}
  const ClientConnections& connections() const { return connections_; }
  // From a handler: its connection has a request in progress (the pre-routing handler), or has
  // become a long-lived event stream, which the per-client cap leaves out. No-ops where the
  // request came through answer() rather than a socket.
  void request_started();
  void became_event_stream();

 private:
  // Called by cpp-httplib's accept loop on a pool thread for each accepted socket.
  bool process_and_close_socket(socket_t sock) override;

  ClientConnections connections_;
};

}  // namespace twinmix::orchestrator
