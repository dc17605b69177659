// Bad input through the real program: every case of bad_inputs.h goes through `twinmix scene
// --check`, `twinmix study --dry-run` or a running `twinmix serve`, and must be refused with an
// error that names the JSON path and the reason. The answers, exactly as the program gives them,
// are the table of docs/reliability.md; the test fails when the table is out of date
// (regenerate it with TWINMIX_UPDATE_DOCS=1, see docs/reliability.md).
#include <gtest/gtest.h>

#include <httplib.h>

#include <csignal>
#include <regex>

#include "tests/orchestrator/support.h"
#include "tests/reliability/bad_inputs.h"
#include "tests/reliability/doc_table.h"

namespace twinmix::reliability {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using orchestrator::testing::read_text;
using orchestrator::testing::run_program;
using orchestrator::testing::TempDir;
using orchestrator::testing::write_text;

const std::string kTwinmix = TWINMIX_BINARY;
constexpr const char* kToken = "table-token";
constexpr int kMaxBodyBytes = 4096;

struct Answer {
  std::string outcome;  // exit status or HTTP status
  std::string message;  // what the user sees, exactly
};

// The temporary folder is not part of a message worth documenting.
std::string without(std::string text, const std::string& dir) {
  for (std::size_t at; (at = text.find(dir + "/")) != std::string::npos;)
    text.erase(at, dir.size() + 1);
  return text;
}

Answer run_cli(const TempDir& dir, const BadInput& c) {
  write_text(dir / c.file, c.input);
  std::vector<std::string> args = {kTwinmix};
  if (c.kind == Kind::Scene) {
    args.insert(args.end(), {"scene", "--check", dir / c.file});
  } else {
    args.insert(args.end(), {"study", dir / c.file, "--dry-run"});
    if (!c.tier.empty()) args.insert(args.end(), {"--tier", c.tier});
  }
  const auto out = run_program(dir, args);
  return {"exit " + std::to_string(out.exit_code), without(out.err, dir.path().string())};
}

// A `twinmix serve` of its own on a free loopback port, with a token and a small body limit.
class Server {
 public:
  explicit Server(const TempDir& dir) {
    pid_ = orchestrator::testing::spawn(
        {kTwinmix, "serve", "--db", dir / "serve.db", "--port", "0", "--token", kToken,
         "--max-body-bytes", std::to_string(kMaxBodyBytes), "--max-run-memory-mb", "8192", "--web",
         std::string(TWINMIX_SOURCE_DIR) + "/web"},
        dir / "serve.out", dir / "serve.err");
    const std::regex listening(R"(http://127\.0\.0\.1:(\d+)/)");
    orchestrator::testing::wait_for(
        [&] {
          std::smatch m;
          const std::string out = read_text(dir / "serve.out");
          if (std::regex_search(out, m, listening)) port_ = std::stoi(m[1]);
          return port_ > 0;
        },
        20s);
  }
  ~Server() {
    ::kill(pid_, SIGTERM);
    if (orchestrator::testing::wait_exit(pid_, 10s) < 0) ::kill(pid_, SIGKILL);
  }
  int port() const { return port_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

Answer run_http(const Server& server, const BadInput& c) {
  httplib::Client client("127.0.0.1", server.port());
  client.set_read_timeout(10, 0);
  httplib::Headers headers;
  if (c.authorised) headers.emplace("Authorization", std::string("Bearer ") + kToken);
  const auto r = c.method == "GET" ? client.Get(c.target, headers)
                                   : client.Post(c.target, headers, c.input, c.content_type);
  if (!r) return {"no answer", httplib::to_string(r.error())};
  const json body = json::parse(r->body, nullptr, false);
  std::string message = body.is_discarded() ? r->body : body["error"]["message"].get<std::string>();
  if (!body.is_discarded() && body["error"].contains("details")) {
    for (const auto& d : body["error"]["details"]) {
      const std::string path = d.contains("study_path") ? d["study_path"] : d["path"];
      message += "\n" + (path.empty() ? std::string("(body)") : path) + ": " +
                 d["reason"].get<std::string>();
    }
  }
  return {"HTTP " + std::to_string(r->status), message};
}

// The error must say where (the path, "(scene)"/"(study)" for the file itself) and why.
void expect_path_and_reason(const BadInput& c, const Answer& a) {
  EXPECT_EQ(a.outcome, c.outcome) << c.what << ": " << a.message;
  const std::string where = c.path + ": ";
  if (!c.path.empty()) {
    EXPECT_NE(a.message.find(where), std::string::npos)
        << c.what << ": the error does not name " << c.path << ":\n" << a.message;
  }
  EXPECT_NE(a.message.find(c.reason), std::string::npos)
      << c.what << ": the error does not give the reason \"" << c.reason << "\":\n" << a.message;
}

TEST(BadInput, EveryCaseIsRefusedWithItsPathAndReasonAndTheTableIsCurrent) {
  TempDir dir;
  const Server server(dir);
  ASSERT_GT(server.port(), 0) << read_text(dir / "serve.err");
  std::vector<TableRow> rows;
  for (const BadInput& c : bad_inputs()) {
    const Answer a = c.kind == Kind::Http ? run_http(server, c) : run_cli(dir, c);
    expect_path_and_reason(c, a);
    rows.push_back({to_string(c.kind), c.what, c.shown.empty() ? c.input : c.shown, a.outcome,
                    a.message});
  }
  // The service is still answering after all of it.
  httplib::Client client("127.0.0.1", server.port());
  const auto health = client.Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  expect_doc_table(std::string(TWINMIX_SOURCE_DIR) + "/docs/reliability.md", "bad-input",
                   markdown_table(rows));
}

}  // namespace
}  // namespace twinmix::reliability
