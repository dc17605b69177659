#include "orchestrator/http/http_security.h"

#include <arpa/inet.h>

namespace twinmix::orchestrator {

bool is_loopback_host(const std::string& host) {
  if (host == "localhost") return true;
  in_addr v4{};
  if (::inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  if (::inet_pton(AF_INET6, host.c_str(), &v6) == 1) return IN6_IS_ADDR_LOOPBACK(&v6);
  return false;
}

bool is_mutating(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

bool has_bearer_token(const httplib::Request& req, const std::string& token) {
  if (token.empty()) return true;
  const std::string header = req.get_header_value("Authorization");
  const std::string prefix = "Bearer ";
  if (header.compare(0, prefix.size(), prefix) != 0) return false;
  const std::string given = header.substr(prefix.size());
  // Constant time over the expected token, so the comparison does not reveal a matching prefix.
  unsigned char diff = given.size() == token.size() ? 0 : 1;
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(token[i] ^ (i < given.size() ? given[i] : 0));
  return diff == 0;
}

void apply_cors(const httplib::Request& req, httplib::Response& res,
                const std::string& allowed_origin) {
  if (allowed_origin.empty()) return;
  const std::string origin = req.get_header_value("Origin");
  if (allowed_origin == "*" || (!origin.empty() && origin == allowed_origin)) {
    res.set_header("Access-Control-Allow-Origin", allowed_origin == "*" ? "*" : origin);
    res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type");
    res.set_header("Access-Control-Allow-Methods", "GET, POST, OPTIONS");
    res.set_header("Vary", "Origin");
  }
}

}  // namespace twinmix::orchestrator
