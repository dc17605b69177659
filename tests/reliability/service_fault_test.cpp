// Faults of the service process and its clients: the process that writes the database killed by
// SIGKILL in the middle of its writes, and HTTP clients that go away in the middle of a request
// or a response. The database passes PRAGMA integrity_check, every result whose write returned is
// there, and the service goes on answering.
#include <netinet/in.h>
#include <sys/socket.h>

#include <set>

#include "orchestrator/store/result_file.h"
#include "tests/orchestrator/http_support.h"
#include "tests/reliability/fault_support.h"

namespace twinmix::reliability {
namespace {

using nlohmann::json;

// Writes studies and results into the store as fast as it can, and tells the pipe the id of
// each run once import_result() has returned (its transaction committed). Never returns.
[[noreturn]] void write_forever(const std::string& db, int first_round, int committed_fd) {
  orc::Store store(db);
  const orc::ResultRead result = orc::parse_result(orc::testing::awkward_result());
  for (int round = first_round;; ++round) {
    // New runs each round: the grid's own wall-speed axis, shifted (a change to the base alone
    // would be overridden by the axis and give the same run ids, which are only stored once).
    json spec = orc::testing::channel_grid_study("write-" + std::to_string(round));
    spec["axes"]["drive.wall_speed_m_s"] = {2.5e-5 + 1e-10 * round, 5e-5 + 1e-10 * round};
    const orc::ExpandedStudy study = orc::expand_study(spec, "");
    store.submit(study, 3);
    while (const auto claim = store.claim_next("local")) {
      if (!store.import_result(claim->run_id, claim->attempt, *result.result, json::object()))
        ::_exit(3);
      const std::string line = claim->run_id + "\n";
      if (::write(committed_fd, line.data(), line.size()) != ssize_t(line.size())) ::_exit(4);
    }
  }
}

std::set<std::string> read_lines(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
  std::set<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.insert(text.substr(start, nl - start));
  return lines;  // a line cut by the kill has no newline and is left out
}

// Five kills at different moments of the writes, each of a new writer process on the same
// database: after each, the database is intact and every committed result is there.
TEST(ServiceFault, KilledMidWriteLosesNoCommittedResult) {
  TempDir dir;
  const std::string db = dir / "s.db";
  { orc::Store create(db); }
  for (int kill_after_ms : {400, 650, 300, 900, 500}) {
    int committed[2];
    ASSERT_EQ(::pipe(committed), 0);
    const pid_t writer = ::fork();  // no SQLite connection is open in this process now
    ASSERT_GE(writer, 0);
    if (writer == 0) {
      ::close(committed[0]);
      write_forever(db, kill_after_ms * 1000, committed[1]);  // new studies for each writer
    }
    ::close(committed[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
    ASSERT_EQ(::kill(writer, SIGKILL), 0);
    EXPECT_EQ(orc::testing::wait_exit(writer, 10s), 128 + SIGKILL);
    const std::set<std::string> done = read_lines(committed[0]);
    ::close(committed[0]);
    EXPECT_FALSE(done.empty()) << "the writer committed nothing in " << kill_after_ms << " ms";

    orc::Store store(db);  // the next process to open it recovers the write-ahead log
    EXPECT_EQ(store.integrity_check(), "ok");
    for (const auto& id : done) {
      const auto run = store.run(id);
      ASSERT_TRUE(run) << id;
      EXPECT_EQ(run->status, orc::RunStatus::Completed) << id;
      EXPECT_EQ(store.curves(id).at("two").t_s.size(), 5u) << id;
    }
    // A run the killed writer had claimed is still recorded as running: the scheduler's
    // recovery queues it again on the next start (SchedulerTest.RestartImports...).
    for (const auto& run : store.running_runs())
      store.requeue_interrupted(run.run_id, run.attempt, "writer killed");
    EXPECT_TRUE(store.running_runs().empty());
  }
}

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(std::uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send_text(int fd, const std::string& text) {
  ASSERT_EQ(::send(fd, text.data(), text.size(), MSG_NOSIGNAL), ssize_t(text.size()));
}

TEST(ServiceFault, ClientsThatDisconnectMidRequestLeaveTheServiceServing) {
  orc::testing::ServiceFixture f;
  const std::string study = json{{"study", orc::testing::channel_grid_study()}}.dump();
  auto c = f.client();
  const auto first = c.Post("/api/studies", study, "application/json");
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 201) << first->body;
  const std::string study_id = orc::testing::body_json(first)["study_id"];
  ASSERT_TRUE(f.scheduler->wait_until_settled(study_id, 30s));

  for (int i = 0; i < 20; ++i) {
    // A body cut short: half of what Content-Length promises, then gone.
    int fd = connect_to(f.service->port());
    ASSERT_GE(fd, 0);
    send_text(fd, "POST /api/studies HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                  "Content-Length: " + std::to_string(study.size()) + "\r\n\r\n" +
                  study.substr(0, study.size() / 2));
    ::close(fd);
    // Headers cut short.
    fd = connect_to(f.service->port());
    send_text(fd, "GET /api/studies HTTP/1.1\r\nHo");
    ::close(fd);
    // A response nobody reads: the curves of every run asked for and the socket reset at once.
    fd = connect_to(f.service->port());
    linger reset{1, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
    send_text(fd, "GET /api/studies/grid/runs HTTP/1.1\r\nHost: x\r\n\r\n"
                  "GET /api/events HTTP/1.1\r\nHost: x\r\n\r\n");
    ::close(fd);
  }
  // An event stream whose client leaves: its handler ends at the next write.
  {
    httplib::Client events("127.0.0.1", f.service->port());
    events.set_read_timeout(1, 0);
    int chunks = 0;
    events.Get("/api/events", [&](const char*, std::size_t) { return ++chunks < 2; });
  }

  const auto health = c.Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  const auto list = c.Get("/api/studies/" + study_id + "/runs");
  ASSERT_TRUE(list);
  const json runs = orc::testing::body_json(list)["runs"];
  EXPECT_EQ(runs.size(), 6u);  // the completed study is all there
  for (const auto& r : runs) EXPECT_EQ(r["status"], "completed") << r.dump();
  // The half-sent studies were never stored; a complete one still is.
  EXPECT_EQ(orc::testing::body_json(c.Get("/api/studies"))["studies"].size(), 1u);
  json other = orc::testing::channel_grid_study("after");
  other["base"]["drive"]["wall_speed_m_s"] = 7e-5;
  const auto second = c.Post("/api/studies", json{{"study", other}}.dump(), "application/json");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 201) << second->body;
  EXPECT_EQ(f.store->integrity_check(), "ok");
}

}  // namespace
}  // namespace twinmix::reliability
