#include "orchestrator/http/http_in_process.h"

#include <algorithm>
#include <cstring>

namespace twinmix::orchestrator {
namespace {

// A connection whose reads come from a string and whose writes go to one. A streamed response
// (the event stream) stops once it has written kMaxResponseBytes, as if the client had gone.
class StringStream : public httplib::Stream {
 public:
  static constexpr std::size_t kMaxResponseBytes = 16 << 20;

  StringStream(const std::string& in, std::string remote_ip)
      : in_(in), remote_ip_(std::move(remote_ip)) {}

  bool is_readable() const override { return position_ < in_.size(); }
  bool is_writable() const override { return out_.size() < kMaxResponseBytes; }
  ssize_t read(char* ptr, std::size_t size) override {
    const std::size_t n = std::min(size, in_.size() - position_);
    std::memcpy(ptr, in_.data() + position_, n);
    position_ += n;
    return ssize_t(n);
  }
  ssize_t write(const char* ptr, std::size_t size) override {
    if (!is_writable()) return -1;
    out_.append(ptr, size);
    return ssize_t(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = remote_ip_;
    port = kPort;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = kPort;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  std::string take() { return std::move(out_); }

 private:
  static constexpr int kPort = 0;
  const std::string& in_;
  std::string remote_ip_;
  std::size_t position_ = 0;
  std::string out_;
};

}  // namespace

std::string InProcessServer::answer(const std::string& raw_request, const std::string& remote_ip) {
  StringStream stream(raw_request, remote_ip);
  bool connection_closed = false;
  process_request(stream, /*close_connection=*/true, connection_closed, nullptr);
  return stream.take();
}

}  // namespace twinmix::orchestrator
