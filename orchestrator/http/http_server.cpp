#include "orchestrator/http/http_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>

#include "orchestrator/http/http_errors.h"

namespace twinmix::orchestrator {
namespace {

// How often a connection waiting for its next request looks whether the server is stopping.
constexpr int kWaitSliceMs = 100;

int milliseconds(time_t seconds, time_t microseconds) {
  return int(seconds * 1000 + microseconds / 1000);
}

// Waits up to timeout_ms for `events` on `sock`; true when they came (and no error).
bool wait_for(socket_t sock, short events, int timeout_ms) {
  pollfd p{sock, events, 0};
  int n;
  do {
    n = ::poll(&p, 1, timeout_ms);
  } while (n < 0 && errno == EINTR);
  return n > 0 && (p.revents & events) && !(p.revents & (POLLERR | POLLNVAL));
}

// The address and port of one end of a connection (the peer's or our own).
void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage a{};
  socklen_t length = sizeof a;
  const int rc = peer ? ::getpeername(sock, reinterpret_cast<sockaddr*>(&a), &length)
                      : ::getsockname(sock, reinterpret_cast<sockaddr*>(&a), &length);
  ip.clear();
  port = 0;
  if (rc != 0) return;
  char text[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) {
    const auto* v4 = reinterpret_cast<const sockaddr_in*>(&a);
    ::inet_ntop(AF_INET, &v4->sin_addr, text, sizeof text);
    port = ntohs(v4->sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto* v6 = reinterpret_cast<const sockaddr_in6*>(&a);
    ::inet_ntop(AF_INET6, &v6->sin6_addr, text, sizeof text);
    port = ntohs(v6->sin6_port);
  }
  ip = text;
}

// A connected socket as cpp-httplib's Stream, with its read and write timeouts, reading through
// a buffer (the request line and headers are read a byte at a time).
class SocketStream : public httplib::Stream {
 public:
  SocketStream(socket_t sock, int read_timeout_ms, int write_timeout_ms)
      : sock_(sock), read_timeout_ms_(read_timeout_ms), write_timeout_ms_(write_timeout_ms) {}

  bool is_readable() const override {
    return begin_ < end_ || wait_for(sock_, POLLIN, read_timeout_ms_);
  }
  bool is_writable() const override {
    return wait_for(sock_, POLLOUT, write_timeout_ms_);
  }
  ssize_t read(char* ptr, std::size_t size) override {
    if (begin_ == end_) {
      if (!wait_for(sock_, POLLIN, read_timeout_ms_)) return -1;
      ssize_t n;
      do {
        n = ::recv(sock_, buffer_, sizeof buffer_, 0);
      } while (n < 0 && errno == EINTR);
      if (n <= 0) return n;
      begin_ = 0;
      end_ = std::size_t(n);
    }
    const std::size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, n);
    begin_ += n;
    return ssize_t(n);
  }
  ssize_t write(const char* ptr, std::size_t size) override {
    if (!is_writable()) return -1;
    ssize_t n;
    do {
      n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    return n;
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    address_of(sock_, true, ip, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    address_of(sock_, false, ip, port);
  }
  socket_t socket() const override { return sock_; }
  // Bytes of a next request read already (a pipelined one).
  bool buffered() const { return begin_ < end_; }

 private:
  socket_t sock_;
  int read_timeout_ms_, write_timeout_ms_;
  char buffer_[4096];
  std::size_t begin_ = 0, end_ = 0;
};

// A connection evicted or refused for its client's cap: 503 with Retry-After, whatever it sent.
void answer_busy(socket_t sock, std::size_t cap) {
  const std::string body = error_body(
      503, "this client has " + std::to_string(cap) +
               " connections open, the most one client may hold; retry later");
  const std::string answer = "HTTP/1.1 503 Service Unavailable\r\nRetry-After: " +
                             std::to_string(kRetryAfter_s) +
                             "\r\nContent-Type: application/json\r\nConnection: close\r\n"
                             "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  // An idle socket's send buffer takes it whole; if not, the client loses only this answer.
  ::send(sock, answer.data(), answer.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
}

// The connection this pool thread is processing (none for answer()).
struct Current {
  ClientConnections* connections = nullptr;
  ClientConnections::Handle connection;
};
thread_local Current current;

}  // namespace

ClientConnections::Handle ClientConnections::take(const std::string& client, socket_t sock) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::list<Handle>& mine = open_[client];
  std::size_t counted = 0;
  for (const Handle& c : mine) counted += c->counted && !c->evicted;
  if (max_per_client_ > 0 && counted >= max_per_client_) {
    auto oldest_idle = std::find_if(mine.begin(), mine.end(), [](const Handle& c) {
      return c->counted && !c->evicted && c->idle;
    });
    if (oldest_idle == mine.end()) {
      if (mine.empty()) open_.erase(client);
      return nullptr;
    }
    (*oldest_idle)->evicted = true;
    answer_busy((*oldest_idle)->sock, max_per_client_);
    ::shutdown((*oldest_idle)->sock, SHUT_RDWR);  // its thread wakes, gives it back and closes it
  }
  mine.push_back(std::make_shared<Connection>(Connection{sock}));
  return mine.back();
}

void ClientConnections::give_back(const std::string& client, const Handle& connection) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = open_.find(client);
  if (it == open_.end()) return;
  it->second.remove(connection);
  if (it->second.empty()) open_.erase(it);
}

void ClientConnections::set_idle(const Handle& connection, bool idle) {
  std::lock_guard<std::mutex> lock(mutex_);
  connection->idle = idle;
}

void ClientConnections::stop_counting(const Handle& connection) {
  std::lock_guard<std::mutex> lock(mutex_);
  connection->counted = false;
}

std::size_t ClientConnections::counted(const std::string& client) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = open_.find(client);
  std::size_t n = 0;
  if (it != open_.end())
    for (const Handle& c : it->second) n += c->counted && !c->evicted;
  return n;
}

void HttpServer::request_started() {
  if (current.connections) current.connections->set_idle(current.connection, false);
}

void HttpServer::became_event_stream() {
  if (current.connections) current.connections->stop_counting(current.connection);
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  std::string client;
  int port = 0;
  address_of(sock, true, client, port);
  bool ok = false;
  const ClientConnections::Handle connection = connections_.take(client, sock);
  if (!connection) {
    answer_busy(sock, connections_.max_per_client());
  } else {
    current = {&connections_, connection};
    SocketStream stream(sock, milliseconds(read_timeout_sec_, read_timeout_usec_),
                        milliseconds(write_timeout_sec_, write_timeout_usec_));
    // cpp-httplib's keep-alive loop: up to keep_alive_max_count_ requests, each awaited for up
    // to keep_alive_timeout_sec_, while the server runs.
    const auto keep_alive_ms = std::chrono::milliseconds(keep_alive_timeout_sec_ * 1000);
    for (std::size_t left = keep_alive_max_count_; left > 0 && svr_sock_ != INVALID_SOCKET; --left) {
      const auto waiting_since = std::chrono::steady_clock::now();
      bool request = stream.buffered();
      while (!request && svr_sock_ != INVALID_SOCKET) {
        request = wait_for(sock, POLLIN, kWaitSliceMs);
        if (std::chrono::steady_clock::now() - waiting_since >= keep_alive_ms) break;
      }
      if (!request) break;
      bool connection_closed = false;
      ok = process_request(stream, /*close_connection=*/left == 1, connection_closed, nullptr);
      connections_.set_idle(connection, true);
      if (!ok || connection_closed) break;
    }
    current = {};
    connections_.give_back(client, connection);
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace twinmix::orchestrator
