// Security of the HTTP service: the bearer token on mutating requests, loopback-only without a
// token, the body limit (413), static files only from web/ (no traversal, no package folders)
// and no CORS headers unless an origin is configured.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <thread>
#include <vector>

#include "orchestrator/http/http_security.h"
#include "orchestrator/http/http_static.h"
#include "tests/orchestrator/http_support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using testing::body_json;
using testing::ServiceFixture;

constexpr const char* kJson = "application/json";

std::string study_text() { return json{{"study", testing::channel_grid_study()}}.dump(); }

TEST(HttpSecurity, LoopbackHostsAreRecognised) {
  for (const char* h : {"127.0.0.1", "127.1.2.3", "::1", "localhost"})
    EXPECT_TRUE(is_loopback_host(h)) << h;
  for (const char* h : {"0.0.0.0", "::", "192.168.1.10", "10.0.0.1", "example.org", ""})
    EXPECT_FALSE(is_loopback_host(h)) << h;
}

TEST(HttpSecurity, BindingBeyondLoopbackRequiresAToken) {
  testing::TempDir dir;
  Store store(dir / "s.db");
  LocalBackendOptions local;
  local.executable = "/bin/false";
  Scheduler scheduler(store, std::make_unique<LocalBackend>(local));
  HttpOptions options;
  options.host = "0.0.0.0";
  options.port = 0;
  EXPECT_THROW(HttpService(store, scheduler, options), std::invalid_argument);
  options.token = "secret";
  EXPECT_NO_THROW(HttpService(store, scheduler, options));
}

TEST(HttpSecurity, MutatingRequestsNeedTheBearerTokenWhenOneIsSet) {
  HttpOptions options;
  options.token = "s3cret-token";
  ServiceFixture f(options);
  auto c = f.client();
  auto r = c.Post("/api/studies", study_text(), kJson);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(body_json(r)["error"]["status"], 401);
  EXPECT_EQ(r->get_header_value("WWW-Authenticate"), "Bearer");
  r = c.Post("/api/studies", {{"Authorization", "Bearer s3cret-tokeN"}}, study_text(), kJson);
  EXPECT_EQ(r->status, 401);
  r = c.Post("/api/studies", {{"Authorization", "Bearer s3cret-token-longer"}}, study_text(),
             kJson);
  EXPECT_EQ(r->status, 401);
  r = c.Post("/api/studies/x/cancel", "", kJson);
  EXPECT_EQ(r->status, 401);  // before the lookup: no information without the token
  EXPECT_TRUE(body_json(c.Get("/api/studies"))["studies"].empty());  // nothing was stored
  r = c.Post("/api/studies", {{"Authorization", "Bearer s3cret-token"}}, study_text(), kJson);
  EXPECT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(c.Get("/api/studies")->status, 200);  // reads need no token
}

TEST(HttpSecurity, BodiesOverTheLimitAre413) {
  HttpOptions options;
  options.max_body_bytes = 4096;
  ServiceFixture f(options);
  auto c = f.client();
  json big = testing::channel_grid_study();
  big["description"] = std::string(5000, 'x');
  const auto r = c.Post("/api/studies", json{{"study", big}}.dump(), kJson);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(body_json(r)["error"]["status"], 413);
  EXPECT_EQ(c.Get("/api/health")->status, 200);
}

// A raw loopback connection, for requests httplib's client would not send as they are; from
// `source` (another loopback address is another client).
struct RawConnection {
  int fd = -1;
  explicit RawConnection(int port, const char* source = nullptr) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (source) {
      sockaddr_in from{};
      from.sin_family = AF_INET;
      ::inet_pton(AF_INET, source, &from.sin_addr);
      if (::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0) {
        ::close(fd);
        fd = -1;
        return;
      }
    }
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval timeout{10, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) ::close(fd), fd = -1;
  }
  ~RawConnection() {
    if (fd >= 0) ::close(fd);
  }
  bool send_all(const std::string& text) const {
    std::size_t sent = 0;
    while (sent < text.size()) {
      const ssize_t n = ::send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += std::size_t(n);
    }
    return true;
  }
  std::string receive_some() const {
    char buffer[4096];
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    return n > 0 ? std::string(buffer, std::size_t(n)) : std::string();
  }
};

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * std::size_t(::sysconf(_SC_PAGESIZE));
}

// The quickest of five answers to `ask` (which must succeed each time), in ms.
double quickest_ms(const std::function<bool()>& ask) {
  double best_ms = 1e9;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(ask());
    best_ms = std::min(best_ms, std::chrono::duration<double, std::milli>(
                                    std::chrono::steady_clock::now() - start).count());
  }
  return best_ms;
}

// Under AddressSanitizer the resident memory holds the sanitizer's shadow and its quarantine of
// freed blocks as well: it grew by 17.05 MB against the limit of 16.78 MB in the sanitizer pass
// of a CI run (2026-12-22), sending nothing more than the Release build, where it stays below.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentMemoryIsTheProgramsOwn = false;
#else
constexpr bool kResidentMemoryIsTheProgramsOwn = true;
#endif

// The resident memory grows by less than the body limit while four times the limit is sent (in
// a build whose resident memory is the program's own: not under AddressSanitizer).
TEST(HttpSecurity, AChunkedBodyIsRefusedBeforeItIsRead) {
  HttpOptions options;
  options.max_body_bytes = std::size_t(16) << 20;
  ServiceFixture f(options);
  const std::size_t before = resident_bytes();
  RawConnection raw(f.service->port());
  ASSERT_GE(raw.fd, 0);
  ASSERT_TRUE(raw.send_all("POST /api/studies HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                           "Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"));
  // The answer comes after the headers alone, before any byte of the body.
  const std::string answer = raw.receive_some();
  EXPECT_EQ(answer.rfind("HTTP/1.1 411", 0), 0u) << answer;
  EXPECT_NE(answer.find("Content-Length"), std::string::npos);
  // Then 64 MB of chunks: the connection is closed, nothing of it is kept.
  const std::string chunk = "100000\r\n" + std::string(0x100000, 'x') + "\r\n";
  for (int i = 0; i < 64 && raw.send_all(chunk); ++i) {
  }
  const std::size_t growth = resident_bytes() > before ? resident_bytes() - before : 0;
  if (kResidentMemoryIsTheProgramsOwn) {
    EXPECT_LT(growth, options.max_body_bytes) << "the server kept part of the body";
  }
  EXPECT_EQ(f.client().Get("/api/health")->status, 200);
}

TEST(HttpSecurity, IdleEventStreamsBeyondTheCapGet503AndHealthStaysQuick) {
  HttpOptions options;
  options.threads = 32;
  options.max_event_streams = 8;
  ServiceFixture f(options);
  std::vector<std::unique_ptr<RawConnection>> idle;
  int refused = 0;
  for (int i = 0; i < 200; ++i) {
    idle.push_back(std::make_unique<RawConnection>(f.service->port()));
    ASSERT_GE(idle.back()->fd, 0);
    ASSERT_TRUE(idle.back()->send_all("GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
    if (i == 7) {  // the first eight are streaming before the ninth asks
      for (int wait = 0; wait < 500 && f.service->events().open_streams() < 8; ++wait) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    if (i >= 8) {  // past the cap: 503 with Retry-After at once (the first 8 stream and are left idle)
      const std::string answer = idle.back()->receive_some();
      refused += answer.rfind("HTTP/1.1 503", 0) == 0 && answer.find("Retry-After: 5") != std::string::npos;
    }
  }
  EXPECT_EQ(refused, 192);
  EXPECT_EQ(f.service->events().open_streams(), 8u);
  auto c = f.client();
  EXPECT_LT(quickest_ms([&] {
              const auto r = c.Get("/api/health");
              return r && r->status == 200;
            }), 100) << "with 200 idle event-stream connections open";
}

bool readable_within(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

// 200 connections from one client that never send a byte, against its cap of 16: each one past
// the cap evicts the client's oldest idle connection, which gets 503 with Retry-After; 16 stay
// open. Meanwhile another client (127.0.0.1) gets /api/health within 100 ms, and so does a new
// request of the same client (it evicts an idle one rather than wait behind it).
TEST(HttpSecurity, IdleConnectionsBeyondAClientsCapAreEvictedWith503AndRequestsStayQuick) {
  HttpOptions options;
  options.threads = 32;
  options.max_connections_per_client = 16;
  ServiceFixture f(options);
  std::vector<std::unique_ptr<RawConnection>> idle;
  for (int i = 0; i < 200; ++i) {
    idle.push_back(std::make_unique<RawConnection>(f.service->port(), "127.0.0.2"));
    ASSERT_GE(idle.back()->fd, 0) << "cannot connect from 127.0.0.2";
  }
  int answered = 0, busy = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  std::vector<bool> seen(idle.size(), false);
  while (answered < 184 && std::chrono::steady_clock::now() < deadline) {
    for (std::size_t i = 0; i < idle.size(); ++i) {
      if (seen[i] || !readable_within(idle[i]->fd, 0)) continue;
      seen[i] = true;
      ++answered;
      const std::string answer = idle[i]->receive_some();
      busy += answer.rfind("HTTP/1.1 503", 0) == 0 && answer.find("Retry-After: 5") != std::string::npos &&
              answer.find("connections open") != std::string::npos;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(answered, 184);
  EXPECT_EQ(busy, 184);
  EXPECT_EQ(f.service->connections().counted("127.0.0.2"), 16u);
  auto c = f.client();
  EXPECT_LT(quickest_ms([&] {
              const auto r = c.Get("/api/health");
              return r && r->status == 200;
            }), 100) << "another client, with 16 idle connections held by 127.0.0.2";
  EXPECT_LT(quickest_ms([&] {
              RawConnection same(f.service->port(), "127.0.0.2");
              return same.send_all("GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n") &&
                     same.receive_some().rfind("HTTP/1.1 200", 0) == 0;
            }), 100) << "the same client, at its cap";
  EXPECT_LE(f.service->connections().counted("127.0.0.2"), 16u);
}

// `twinmix serve` warns at start when the web folder lacks the scripts its charts need.
TEST(HttpSecurity, AWebFolderWithoutItsVendoredScriptsIsNamed) {
  testing::TempDir dir;
  EXPECT_EQ(missing_vendor_files(dir.path()).size(), 2u);
  std::filesystem::create_directories(dir / "node_modules/uplot/dist");
  testing::write_text(dir / "node_modules/uplot/dist/uPlot.iife.min.js", "//");
  const auto missing = missing_vendor_files(dir.path());
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("uPlot.min.css"), std::string::npos);
  testing::write_text(dir / "node_modules/uplot/dist/uPlot.min.css", "");
  EXPECT_TRUE(missing_vendor_files(dir.path()).empty());
}

TEST(HttpSecurity, StaticFilesComeOnlyFromTheWebFolder) {
  ServiceFixture f;
  auto c = f.client();
  const auto index = c.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("twinmix"), std::string::npos);
  EXPECT_EQ(c.Get("/app.js")->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  for (const char* path :
       {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/..%2fCMakeLists.txt",
        "/web/../../CMakeLists.txt", "/package.json", "/package-lock.json",
        "/node_modules/uplot/package.json", "/.gitignore", "/missing.html", "//etc/passwd"}) {
    const auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_TRUE(r->status == 404 || r->status == 400) << path << " " << r->status;
    EXPECT_EQ(r->body.find("cmake_minimum_required"), std::string::npos) << path;
  }
  const std::filesystem::path root = std::string(TWINMIX_SOURCE_DIR) + "/web";
  EXPECT_FALSE(resolve_static_path(root, "/../CMakeLists.txt"));
  EXPECT_FALSE(resolve_static_path(root, "relative.html"));
  EXPECT_FALSE(resolve_static_path(root, std::string("/index.html\0x", 12)));
  EXPECT_TRUE(resolve_static_path(root, "/index.html"));
}

TEST(HttpSecurity, NoCorsHeadersUnlessAnOriginIsConfigured) {
  {
    ServiceFixture f;
    auto c = f.client();
    const auto r = c.Get("/api/studies", {{"Origin", "http://evil.example"}});
    EXPECT_FALSE(r->has_header("Access-Control-Allow-Origin"));
    EXPECT_EQ(c.Options("/api/studies")->status, 404);
  }
  HttpOptions options;
  options.cors_origin = "http://lab.example";
  ServiceFixture f(options);
  auto c = f.client();
  auto r = c.Get("/api/studies", {{"Origin", "http://lab.example"}});
  EXPECT_EQ(r->get_header_value("Access-Control-Allow-Origin"), "http://lab.example");
  r = c.Get("/api/studies", {{"Origin", "http://evil.example"}});
  EXPECT_FALSE(r->has_header("Access-Control-Allow-Origin"));
}

}  // namespace
}  // namespace twinmix::orchestrator
