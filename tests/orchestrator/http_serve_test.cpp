// `twinmix serve` as a real process with real `twinmix run` children, and the live event stream:
// a study submitted over HTTP runs to completion, its events arrive as server-sent events, and
// SIGTERM stops the service cleanly.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>

#include "tests/orchestrator/http_support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::body_json;
using testing::read_text;
using testing::ServiceFixture;

const std::string kTwinmix = TWINMIX_BINARY;
constexpr const char* kJson = "application/json";

// Reads the event stream until `stop` says so (or the timeout passes); returns what came.
std::string read_events(int port, const std::function<bool(const std::string&)>& stop,
                        std::chrono::seconds timeout) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(timeout.count(), 0);
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  c.Get("/api/events", [&](const char* data, std::size_t n) {
    text.append(data, n);
    return !stop(text) && std::chrono::steady_clock::now() < deadline;
  });
  return text;
}

TEST(HttpEvents, StoredEventsAndProgressArriveAsServerSentEvents) {
  // Runs of a second, so that progress is flushed (and published) while they run.
  const testing::ScopedEnv slow("FAKE_SLEEP_S", "1");  // outlives the fixture's scheduler
  ServiceFixture f;
  auto c = f.client();
  std::string stream;
  std::thread reader([&] {
    stream = read_events(
        f.service->port(),
        [](const std::string& t) { return t.find("\"kind\":\"finished\"") != std::string::npos; },
        30s);
  });
  std::this_thread::sleep_for(300ms);
  const auto r = c.Post("/api/studies", json{{"study", testing::channel_grid_study()}}.dump(), kJson);
  ASSERT_EQ(r->status, 201);
  reader.join();
  EXPECT_EQ(stream.rfind("retry: 2000", 0), 0u) << stream;
  EXPECT_NE(stream.find("event: event\ndata: {"), std::string::npos) << stream;
  EXPECT_NE(stream.find("\"kind\":\"submitted\""), std::string::npos) << stream;
  EXPECT_NE(stream.find("event: progress\ndata: {"), std::string::npos) << stream;
  EXPECT_TRUE(std::regex_search(stream, std::regex("id: [0-9]+\nevent: event"))) << stream;

  // A client that reconnects after the last event id gets only what is newer.
  httplib::Client again("127.0.0.1", f.service->port());
  std::string resumed;
  again.Get("/api/events?after=999999", [&](const char* d, std::size_t n) {
    resumed.append(d, n);
    return resumed.find("\n\n") == std::string::npos;
  });
  EXPECT_EQ(resumed.find("\"kind\":\"submitted\""), std::string::npos) << resumed;
}

TEST(HttpEvents, AStopWhileAStreamIsOpenEndsIt) {
  auto f = std::make_unique<ServiceFixture>();
  const int port = f->service->port();
  std::atomic<bool> ended{false};
  std::thread reader([&] {
    read_events(port, [](const std::string&) { return false; }, 30s);
    ended = true;
  });
  std::this_thread::sleep_for(300ms);
  const auto start = std::chrono::steady_clock::now();
  f.reset();
  reader.join();
  EXPECT_TRUE(ended);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
}

// Starts `twinmix serve` and returns its port, read from the line it prints.
int started_port(const std::string& out_file, pid_t pid) {
  int port = -1;
  testing::wait_for(
      [&] {
        std::smatch m;
        const std::string out = read_text(out_file);
        if (std::regex_search(out, m, std::regex("http://127.0.0.1:([0-9]+)/")))
          port = std::stoi(m[1]);
        return port > 0 || testing::process_gone(pid);
      },
      20s);
  return port;
}

TEST(ServeCommand, RunsAStudyWithRealChildrenAndStopsOnSigterm) {
  testing::TempDir dir;
  const pid_t pid = testing::spawn({kTwinmix, "serve", "--db", dir / "s.db", "--port", "0",
                                    "--workers", "2", "--web",
                                    std::string(TWINMIX_SOURCE_DIR) + "/web"},
                                   dir / "out", dir / "err");
  const testing::KillAtScopeExit kill_at_exit(pid);
  const int port = started_port(dir / "out", pid);
  ASSERT_GT(port, 0) << read_text(dir / "err");
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(10, 0);
  json spec = testing::channel_grid_study("served");
  spec["axes"]["drive.wall_speed_m_s"] = {2.5e-5};
  const auto r = c.Post("/api/studies", json{{"study", spec}}.dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const std::string id = body_json(r)["study_id"];
  ASSERT_TRUE(testing::wait_for(
      [&] {
        const json s = body_json(c.Get(("/api/studies/" + id).c_str()));
        return s.is_object() && s["counts"]["completed"] == 3;
      },
      60s))
      << read_text(dir / "err");
  const json run = body_json(c.Get(("/api/studies/" + id + "/runs").c_str()))["runs"][0];
  EXPECT_GT(run["wall_seconds"].get<double>(), 0.0);
  EXPECT_GT(run["particles_fluid"].get<int>(), 0);
  EXPECT_EQ(c.Get("/")->status, 200);

  ::kill(pid, SIGTERM);
  EXPECT_EQ(testing::wait_exit(pid, 10s), 0) << read_text(dir / "err");
  EXPECT_NE(read_text(dir / "err").find("SIGTERM"), std::string::npos);
  EXPECT_EQ(StoreReader(dir / "s.db").integrity_check(), "ok");
}

TEST(ServeCommand, RefusesANonLoopbackAddressWithoutAToken) {
  testing::TempDir dir;
  const auto out = testing::run_program(
      dir, {kTwinmix, "serve", "--db", dir / "s.db", "--host", "0.0.0.0", "--port", "0"}, 20s);
  EXPECT_NE(out.exit_code, 0);
  EXPECT_NE(out.err.find("requires --token"), std::string::npos) << out.err;
  const auto bad = testing::run_program(dir, {kTwinmix, "serve", "--db", dir / "s.db", "--port",
                                              "99999"}, 20s);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--port"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace twinmix::orchestrator
