// Security of the HTTP service: the bearer token on mutating requests, loopback-only without a
// token, the body limit (413), static files only from web/ (no traversal, no package folders)
// and no CORS headers unless an origin is configured.
#include <gtest/gtest.h>

#include "orchestrator/http_security.h"
#include "orchestrator/http_static.h"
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
