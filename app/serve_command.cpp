// twinmix serve: the HTTP service and dashboard in one process with the scheduler and its local
// workers. Stops cleanly on SIGINT or SIGTERM: event streams end, the server stops accepting,
// running runs are stopped and queued again (the next serve resumes them).
#include <pthread.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "app/commands.h"
#include "orchestrator/http/http_service.h"
#include "orchestrator/http/http_static.h"
#include "orchestrator/http/http_trends.h"
#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"

namespace twinmix::app {
namespace {

namespace orc = twinmix::orchestrator;
namespace fs = std::filesystem;

constexpr int kExitUsage = 2;
constexpr int kDefaultPort = 8080;
constexpr int kMaxPort = 65535;
constexpr int kDefaultMaxAttempts = 3;

constexpr const char* kUsage =
    "usage: twinmix serve --db FILE [--host 127.0.0.1] [--port 8080] [--workers N]\n"
    "                     [--threads-per-run M] [--max-attempts K] [--token T] [--web DIR]\n"
    "                     [--cors-origin ORIGIN] [--max-body-bytes B] [--http-threads H]\n"
    "                     [--runs-dir DIR] [--backend local|slurm] [--partition P] [--account A]\n"
    "                     [--slurm-poll-s S] [--checkpoint-every-s WALL_S (default 600)]\n"
    "                     [--memory-limit-mb MB (local workers' address space; default from\n"
    "                      each run's estimate: 2 x its memory + 256 MiB + 192 MiB a thread)]\n"
    "                     [--keep-alive-requests R (requests per connection; default 1)]\n"
    "                     [--max-event-streams S (open /api/events at once; default H / 2)]\n"
    "                     [--max-connections-per-client C (default H / 4)]\n"
    "                     [--max-run-memory-mb MB (default half the machine's)] [--max-study-runs N]\n"
    "                     [--max-run-core-hours H (default a week of all cores)]\n"
    "  Binding to an address other than loopback requires --token; mutating requests then need\n"
    "  'Authorization: Bearer T'. --web defaults to the web/ folder of the source tree.\n";

// web/ beside the program's source tree (build/app/twinmix -> web/), else ./web.
fs::path default_web_root() {
  std::error_code ec;
  const fs::path exe = orc::current_executable();
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / "web" / "index.html", ec)) return dir / "web";
  }
  return fs::path("web");
}

}  // namespace

int serve_command(const Args& args) {
  if (has_flag(args, "--help")) {
    std::cerr << kUsage;
    return 0;
  }
  refuse_unknown_options(
      args, "twinmix serve",
      with_backend_options({{"--db", "--host", "--port", "--token", "--web", "--cors-origin",
                             "--max-body-bytes", "--http-threads", "--keep-alive-requests",
                             "--max-event-streams", "--max-connections-per-client",
                             "--max-attempts", "--runs-dir", "--checkpoint-every-s",
                             "--threads-per-run"},
                            {}}));
  const std::string db = flag_value(args, "--db", "");
  if (db.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const int threads = int_flag(args, "--threads-per-run", 1, 1, 1024);
  BackendChoice backend = make_backend(args, threads);

  orc::HttpOptions http;
  http.host = flag_value(args, "--host", "127.0.0.1");
  http.port = int_flag(args, "--port", kDefaultPort, 0, kMaxPort);
  http.token = flag_value(args, "--token", "");
  http.web_root = flag_value(args, "--web", default_web_root().string());
  http.cors_origin = flag_value(args, "--cors-origin", "");
  http.max_body_bytes = std::size_t(int_flag(args, "--max-body-bytes",
                                             int(orc::HttpOptions::kDefaultMaxBodyBytes), 1024,
                                             1 << 30));
  http.threads = std::size_t(
      int_flag(args, "--http-threads", int(orc::HttpOptions::kDefaultThreads), 1, 4096));
  http.keep_alive_max_requests = std::size_t(int_flag(
      args, "--keep-alive-requests", int(orc::HttpOptions::kDefaultKeepAliveMaxRequests), 1, 1000000));
  http.max_event_streams =
      std::size_t(int_flag(args, "--max-event-streams", int(http.threads / 2), 1, 4096));
  if (has_flag(args, "--max-connections-per-client"))  // else a quarter of the threads
    http.max_connections_per_client =
        std::size_t(int_flag(args, "--max-connections-per-client", 0, 1, 4096));
  http.trends = orc::trends_for_study;
  http.admission = admission_flags(args);

  // Signals are taken by sigwait() on this thread only; every thread started below inherits
  // the mask, so none of them is interrupted.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  orc::Store store(db);
  orc::SchedulerOptions options;
  options.threads_per_run = threads;
  options.max_attempts = int_flag(args, "--max-attempts", kDefaultMaxAttempts, 1, 100);
  options.runs_root = flag_value(args, "--runs-dir", "");
  options.checkpoint_every_s =
      number_flag(args, "--checkpoint-every-s", run::kDefaultCheckpointEveryS, 0, 1e9);
  orc::Scheduler scheduler(store, std::move(backend.backend), options);
  orc::HttpService service(store, scheduler, http);
  scheduler.set_listener([&service](const orc::SchedulerEvent& e) {
    if (e.kind == orc::SchedulerEvent::Kind::Error)
      std::cerr << "twinmix serve: " << e.message << "\n";
    service.events().publish(e);
  });
  if (!http.web_root.empty()) {
    for (const auto& file : orc::missing_vendor_files(http.web_root)) {
      std::cerr << "twinmix serve: warning: the dashboard's " << file
                << " is missing, so its charts stay empty; run scripts/setup.sh (npm ci in web/)\n";
    }
  }
  scheduler.start();
  service.start();
  const std::string host = http.host.find(':') != std::string::npos ? "[" + http.host + "]" : http.host;
  std::cout << "twinmix serve: dashboard at http://" << host << ":" << service.port() << "/ ("
            << backend.description << ", database " << db << ")" << std::endl;

  int sig = 0;
  sigwait(&stop_signals, &sig);
  std::cerr << "twinmix serve: " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
            << ", stopping (running runs are queued again)\n";
  service.stop();
  scheduler.stop();
  return 0;
}

}  // namespace twinmix::app
