// Load benchmark of the HTTP service (not a unit test): N concurrent clients poll a study's status
// while the study's two runs compute on two local workers, against the same two runs with no
// clients. Reports the latency of the polls (p50, p99, max) and how much slower the runs were.
// The clients run in a process of their own (this program, started with --client-process), so
// that the service's CPU time and the clients' are measured apart: a real deployment's clients
// are browsers and scripts elsewhere.
//
// usage: twinmix_http_load TWINMIX_BINARY [--clients 100] [--interval-ms 1000] [--dp 3.0]
//                          [--end-s 3.0] [--repeat 1] [--worker-nice 10] [--http-threads 128]
//                          [--read-connections 4] [--keep-alive-max 1]
// --worker-nice is the niceness the runs get (twinmix serve's default 10; 0: that of the
// benchmark); the other two are the service's HttpOptions.
// With --repeat R the quiet and the loaded measurement alternate R times (a shared machine
// drifts); the slowdown is that of the summed run times, the latencies are of every request.
// docs/api.md has the figures measured on the development machine and how to repeat them.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "orchestrator/http/http_service.h"
#include "orchestrator/run/local_backend.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"
#include "orchestrator/study/study.h"

namespace {

namespace orc = twinmix::orchestrator;
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Settings {
  std::string twinmix;
  int clients = 100;
  int interval_ms = 1000;  // once a second: 5 x the dashboard's fallback poll (it follows /api/events)
  double dp_mm = 3.0, end_s = 3.0;
  int repeat = 1;
  int worker_nice = 10;
  int http_threads = int(twinmix::orchestrator::HttpOptions::kDefaultThreads);
  int read_connections = 4;
  int keep_alive_max = int(twinmix::orchestrator::HttpOptions::kDefaultKeepAliveMaxRequests);
};

struct Outcome {
  std::vector<double> run_wall_s;  // wall_seconds of each run as the solver reported it
  std::vector<double> latencies_ms;
  std::size_t failed_requests = 0;
  double elapsed_s = 0;
  double self_cpu_s = 0;      // this process: the service (HTTP threads, scheduler)
  double clients_cpu_s = 0;   // the client process
  double children_cpu_s = 0;  // the `twinmix run` children (reaped by the local backend)
};

// User plus system time of a resource usage, s.
double cpu_seconds(const rusage& u) {
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The client process: `clients` threads, each with its own connection, poll `path` every
// `interval_ms` until standard input closes; then it prints each latency in ms, one per line,
// and "failed N".
int client_process(int port, const std::string& path, int clients, int interval_ms) {
  std::atomic<bool> done{false};
  std::mutex mutex;
  std::vector<double> latencies;
  std::size_t failed_total = 0;
  std::vector<std::thread> pollers;
  for (int c = 0; c < clients; ++c) {
    pollers.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      client.set_keep_alive(true);  // the server decides: it closes after keep_alive_max_requests
      std::vector<double> mine;
      std::size_t failed = 0;
      // Spread the clients over the interval so they do not poll in lockstep.
      std::this_thread::sleep_for(std::chrono::milliseconds(interval_ms * c / std::max(1, clients)));
      while (!done) {
        const auto t0 = Clock::now();
        const auto res = client.Get(path.c_str());
        const auto t1 = Clock::now();
        if (!res || res->status != 200) ++failed;
        else mine.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        std::this_thread::sleep_until(t0 + std::chrono::milliseconds(interval_ms));
      }
      std::lock_guard<std::mutex> lock(mutex);
      latencies.insert(latencies.end(), mine.begin(), mine.end());
      failed_total += failed;
    });
  }
  char byte;
  while (::read(0, &byte, 1) > 0) {
  }
  done = true;
  for (auto& t : pollers) t.join();
  std::ostringstream out;
  for (double l : latencies) out << l << "\n";
  out << "failed " << failed_total << "\n";
  std::fputs(out.str().c_str(), stdout);
  return 0;
}

// Starts the client process with a pipe on its standard input (closing it stops the clients)
// and one on its standard output (the latencies).
struct ClientProcess {
  pid_t pid = -1;
  int stop_fd = -1, result_fd = -1;
};

ClientProcess start_clients(int port, const std::string& path, int clients, int interval_ms) {
  int to_child[2], from_child[2];
  if (::pipe(to_child) != 0 || ::pipe(from_child) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], 0);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], 1);
  posix_spawn_file_actions_addclose(&actions, to_child[1]);
  posix_spawn_file_actions_addclose(&actions, from_child[0]);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self, "--client-process", std::to_string(port), path,
                                   std::to_string(clients), std::to_string(interval_ms)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ClientProcess p;
  const int rc = posix_spawn(&p.pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(to_child[0]);
  ::close(from_child[1]);
  if (rc != 0) throw std::runtime_error(std::string("cannot start the clients: ") + std::strerror(rc));
  p.stop_fd = to_child[1];
  p.result_fd = from_child[0];
  return p;
}

// Stops the clients and collects their latencies, failures and CPU time.
void stop_clients(ClientProcess& p, Outcome& out) {
  ::close(p.stop_fd);
  std::string text;
  char buffer[65536];
  for (ssize_t n; (n = ::read(p.result_fd, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
  ::close(p.result_fd);
  int status = 0;
  rusage u{};
  ::wait4(p.pid, &status, 0, &u);
  out.clients_cpu_s = cpu_seconds(u);
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("failed ", 0) == 0) out.failed_requests = std::stoul(line.substr(7));
    else if (!line.empty()) out.latencies_ms.push_back(std::stod(line));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "the client process failed\n";
    std::exit(1);
  }
}

double cpu_seconds(int who) {
  rusage u{};
  ::getrusage(who, &u);
  return cpu_seconds(u);
}

json study(const Settings& s) {
  return {{"name", "http-load"},
          {"base",
           {{"geometry", {{"element", "kneading"}}},
            {"resolution", {{"dp_mm", s.dp_mm}}},
            {"time", {{"end_s", s.end_s}, {"output_every_s", s.end_s / 10}}},
            // dp 3 mm leaves the 1.5 mm clearances unresolved: the bounds of the study tiers
            // at that resolution (studies/*.json), so that the runs compute to the end.
            {"stability", {{"max_density_deviation", 1.0}, {"max_wall_penetration_dp", 100}}}}},
          {"axes", {{"geometry.stagger_deg", {30, 60}}}}};
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
  return v[i];
}

// One measurement: a fresh database, the study submitted over HTTP, `clients` pollers (0: none).
Outcome measure(const Settings& s, int clients) {
  const fs::path dir = fs::temp_directory_path() / ("twinmix-http-load-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(clients));
  fs::remove_all(dir);
  fs::create_directories(dir);
  Outcome out;
  {
    orc::Store store((dir / "load.db").string());
    orc::LocalBackendOptions local;
    local.executable = s.twinmix;
    local.slots = 2;
    local.nice = s.worker_nice;
    orc::Scheduler scheduler(store, std::make_unique<orc::LocalBackend>(local));
    orc::HttpOptions options;
    options.port = 0;
    options.threads = std::size_t(s.http_threads);
    options.read_connections = std::size_t(s.read_connections);
    options.keep_alive_max_requests = std::size_t(s.keep_alive_max);
    orc::HttpService service(store, scheduler, options);
    scheduler.set_listener([&service](const orc::SchedulerEvent& e) { service.events().publish(e); });
    scheduler.start();
    service.start();

    httplib::Client submitter("127.0.0.1", service.port());
    const auto r = submitter.Post("/api/studies", json{{"study", study(s)}}.dump(), "application/json");
    if (!r || r->status != 201) {
      std::cerr << "submit failed: " << (r ? r->body : "no response") << "\n";
      std::exit(1);
    }
    const std::string id = json::parse(r->body)["study_id"];
    const std::string path = "/api/studies/" + id;
    const auto started = Clock::now();
    const double self0 = cpu_seconds(RUSAGE_SELF), children0 = cpu_seconds(RUSAGE_CHILDREN);

    ClientProcess client_process;
    if (clients > 0) client_process = start_clients(service.port(), path, clients, s.interval_ms);
    scheduler.wait_until_settled(id, std::chrono::minutes(30));
    out.elapsed_s = std::chrono::duration<double>(Clock::now() - started).count();
    if (clients > 0) stop_clients(client_process, out);
    out.self_cpu_s = cpu_seconds(RUSAGE_SELF) - self0;
    // RUSAGE_CHILDREN counts the client process too, once waited for.
    out.children_cpu_s = cpu_seconds(RUSAGE_CHILDREN) - children0 - out.clients_cpu_s;
    for (const auto& row : store.study_runs(id)) {
      if (row.run.status != orc::RunStatus::Completed) {
        std::cerr << "run " << row.run.run_id << " ended " << orc::to_string(row.run.status) << ": "
                  << row.run.error << "\n";
        std::exit(1);
      }
      out.run_wall_s.push_back(row.run.wall_seconds.value_or(0));
    }
    service.stop();
    scheduler.stop();
  }
  fs::remove_all(dir);
  return out;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / double(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--client-process")
    return client_process(std::stoi(argv[2]), argv[3], std::stoi(argv[4]), std::stoi(argv[5]));
  Settings s;
  if (argc < 2) {
    std::cerr << "usage: twinmix_http_load TWINMIX_BINARY [--clients N] [--interval-ms MS] "
                 "[--dp MM] [--end-s S] [--repeat R] [--worker-nice N] [--http-threads N] "
                 "[--read-connections N]\n";
    return 2;
  }
  s.twinmix = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--clients") s.clients = std::stoi(value);
    else if (flag == "--interval-ms") s.interval_ms = std::stoi(value);
    else if (flag == "--dp") s.dp_mm = std::stod(value);
    else if (flag == "--end-s") s.end_s = std::stod(value);
    else if (flag == "--repeat") s.repeat = std::stoi(value);
    else if (flag == "--worker-nice") s.worker_nice = std::stoi(value);
    else if (flag == "--http-threads") s.http_threads = std::stoi(value);
    else if (flag == "--read-connections") s.read_connections = std::stoi(value);
    else if (flag == "--keep-alive-max") s.keep_alive_max = std::stoi(value);
    else {
      std::cerr << "unknown flag " << flag << "\n";
      return 2;
    }
  }
  std::printf("two kneading runs (dp %.2g mm, %.3g s simulated) on two workers at nice %+d; %d "
              "clients polling GET /api/studies/{id} every %d ms; %d HTTP threads, %d read "
              "connections\n",
              s.dp_mm, s.end_s, s.worker_nice, s.clients, s.interval_ms, s.http_threads,
              s.read_connections);
  std::vector<double> quiet_runs, loaded_runs, latencies;
  std::size_t failed = 0;
  double loaded_elapsed = 0, quiet_elapsed = 0, quiet_child_cpu = 0, loaded_child_cpu = 0,
         loaded_self_cpu = 0, quiet_self_cpu = 0, loaded_clients_cpu = 0;
  for (int r = 0; r < s.repeat; ++r) {
    const Outcome quiet = measure(s, 0);
    std::printf("[%d] without clients: runs %.2f s and %.2f s\n", r + 1, quiet.run_wall_s[0],
                quiet.run_wall_s[1]);
    const Outcome loaded = measure(s, s.clients);
    std::printf("[%d] with %d clients: runs %.2f s and %.2f s; p50 %.2f ms, p99 %.2f ms\n", r + 1,
                s.clients, loaded.run_wall_s[0], loaded.run_wall_s[1],
                percentile(loaded.latencies_ms, 0.5), percentile(loaded.latencies_ms, 0.99));
    quiet_runs.insert(quiet_runs.end(), quiet.run_wall_s.begin(), quiet.run_wall_s.end());
    loaded_runs.insert(loaded_runs.end(), loaded.run_wall_s.begin(), loaded.run_wall_s.end());
    latencies.insert(latencies.end(), loaded.latencies_ms.begin(), loaded.latencies_ms.end());
    failed += loaded.failed_requests;
    loaded_elapsed += loaded.elapsed_s;
    quiet_child_cpu += quiet.children_cpu_s;
    quiet_elapsed += quiet.elapsed_s;
    quiet_self_cpu += quiet.self_cpu_s;
    loaded_child_cpu += loaded.children_cpu_s;
    loaded_self_cpu += loaded.self_cpu_s;
    loaded_clients_cpu += loaded.clients_cpu_s;
  }
  std::printf("requests: %zu answered (%.0f per second), %zu failed\n", latencies.size(),
              double(latencies.size()) / loaded_elapsed, failed);
  std::printf("latency: p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", percentile(latencies, 0.5),
              percentile(latencies, 0.99), percentile(latencies, 1.0));
  std::printf("run wall time: %.2f s without clients, %.2f s with (mean); slowdown %+.1f %%\n",
              mean(quiet_runs), mean(loaded_runs), 100 * (mean(loaded_runs) / mean(quiet_runs) - 1));
  // CPU time is steadier than wall time on a shared machine: what the runs needed, and what the
  // service and its clients took beside them.
  std::printf("run CPU time: %.2f core-s without clients, %.2f with; %+.1f %%\n", quiet_child_cpu,
              loaded_child_cpu, 100 * (loaded_child_cpu / quiet_child_cpu - 1));
  const double requests = double(std::max<std::size_t>(1, latencies.size()));
  std::printf("service CPU: %.2f core-s over %.1f s (%.3f cores, %.0f us per request)\n",
              loaded_self_cpu, loaded_elapsed, loaded_self_cpu / loaded_elapsed,
              1e6 * loaded_self_cpu / requests);
  std::printf("clients CPU (their own process): %.2f core-s (%.3f cores, %.0f us per request)\n",
              loaded_clients_cpu, loaded_clients_cpu / loaded_elapsed,
              1e6 * loaded_clients_cpu / requests);
  std::printf("service CPU without clients: %.2f core-s over %.1f s (%.3f cores)\n", quiet_self_cpu,
              quiet_elapsed, quiet_self_cpu / quiet_elapsed);
  return 0;
}
