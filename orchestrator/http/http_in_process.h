// cpp-httplib's request processing without a socket: one raw HTTP/1.1 request in, the raw
// response out. The HTTP fuzzer and the reliability tests drive every route, the pre-routing
// checks and the error handlers of HttpService through it, with no port, thread or timeout
// between the bytes and the handlers.
#pragma once

#include <httplib.h>

#include <string>

namespace twinmix::orchestrator {

class InProcessServer : public httplib::Server {
 public:
  // The whole response (status line, headers, body) that the server writes for `raw_request`
  // as if it came from `remote_ip`; "" when it writes none (a request line that never ended).
  std::string answer(const std::string& raw_request, const std::string& remote_ip = "127.0.0.1");
};

}  // namespace twinmix::orchestrator
