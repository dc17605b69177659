// Fuzzes the HTTP service: each input is one request answered in memory by HttpService::answer()
// (every route, the bearer-token check, the body and id checks, static files, the error
// handlers), over a real Store whose Scheduler is never started, so an accepted study is stored
// but nothing runs. Input: the request line and headers, one per line, then a blank line and the
// body; the harness sets Content-Length to the body's size, so that mutations reach the handlers
// rather than stalling the request reader. Every answer must be an HTTP response.
#include <unistd.h>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "orchestrator/http/http_service.h"
#include "orchestrator/http/http_trends.h"
#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"

namespace {

namespace orc = twinmix::orchestrator;

// A fresh database after this many inputs, so that the store (one view per accepted study) stays
// small and the speed of the campaign steady.
constexpr std::size_t kInputsPerDatabase = 2000;
constexpr const char* kToken = "fuzz-token";

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The head with CRLF line ends and no Content-Length of its own, then the body's.
std::string request_from(const std::string& input) {
  std::size_t split = input.find("\n\n");
  std::size_t body_at = split == std::string::npos ? input.size() : split + 2;
  if (const std::size_t crlf = input.find("\r\n\r\n"); crlf != std::string::npos && crlf < split) {
    split = crlf;
    body_at = crlf + 4;
  }
  const std::string head = input.substr(0, std::min(split, input.size()));
  const std::string body = input.substr(std::min(body_at, input.size()));
  std::string out;
  std::size_t start = 0;
  while (start <= head.size()) {
    std::size_t end = head.find('\n', start);
    if (end == std::string::npos) end = head.size();
    std::string line = head.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lower(line).rfind("content-length:", 0) != 0) out += line + "\r\n";
    start = end + 1;
  }
  if (!body.empty()) out += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  return out + "\r\n" + body;
}

class Service {
 public:
  Service() {
    std::string pattern = (std::filesystem::temp_directory_path() / "twinmix-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    dir_ = pattern;
    store_ = std::make_unique<orc::Store>((dir_ / "fuzz.db").string());
    orc::LocalBackendOptions local;
    local.executable = "/bin/false";  // never launched: the scheduler is not started
    scheduler_ = std::make_unique<orc::Scheduler>(*store_, std::make_unique<orc::LocalBackend>(local));
    orc::HttpOptions options;
    options.token = kToken;
    options.web_root = std::string(TWINMIX_SOURCE_DIR) + "/web";
    options.read_connections = 1;
    options.threads = 1;
    options.trends = orc::trends_for_study;
    service_ = std::make_unique<orc::HttpService>(*store_, *scheduler_, options);
    service_->events().close();  // an event stream then ends at once instead of waiting
  }
  ~Service() {
    service_.reset();
    scheduler_.reset();
    store_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string answer(const std::string& request) { return service_->answer(request); }

 private:
  std::filesystem::path dir_;
  std::unique_ptr<orc::Store> store_;
  std::unique_ptr<orc::Scheduler> scheduler_;
  std::unique_ptr<orc::HttpService> service_;
};

// Destroyed at exit, and the temporary database with it.
std::unique_ptr<Service>& service() {
  static std::unique_ptr<Service> s;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static std::size_t inputs = 0;
  if (!service() || ++inputs % kInputsPerDatabase == 0) {
    service().reset();
    service() = std::make_unique<Service>();
  }
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string response = service()->answer(request_from(input));
  // The harness always ends the head, so every request gets an answer.
  if (response.rfind("HTTP/1.1 ", 0) != 0) std::abort();
  return 0;
}
