#include "orchestrator/run/local_backend.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

#include "orchestrator/run/progress_line.h"

extern char** environ;

namespace twinmix::orchestrator {
namespace {

constexpr std::size_t kTailLines = 20;
constexpr std::size_t kReadChunk = 1 << 16;
constexpr auto kReapInterval = std::chrono::milliseconds(20);  // after a child's output ends
constexpr int kMaxNice = 19;

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789-_./=:+,") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the log is best effort; a full disk must not stop the run
    data += n;
    size -= std::size_t(n);
  }
}

}  // namespace

struct LocalBackend::Child {
  pid_t pid = -1;
  std::string run_id;
  int attempt = 0;
  int output_fd = -1;  // read end of the child's stderr
  int log_fd = -1;
  std::string partial;
  std::deque<std::string> tail;
  bool output_closed = false;
  std::optional<std::chrono::steady_clock::time_point> kill_at;
};

std::filesystem::path current_executable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw BackendError("cannot find this program (/proc/self/exe): " + ec.message());
  return path;
}

LocalBackend::LocalBackend(LocalBackendOptions options) : options_(std::move(options)) {
  if (options_.slots == 0) throw BackendError("the local backend needs at least one slot");
}

LocalBackend::~LocalBackend() {
  stop_all();
}

std::size_t LocalBackend::free_slots() const {
  return children_.size() >= options_.slots ? 0 : options_.slots - children_.size();
}

std::vector<std::string> LocalBackend::arguments(const LaunchRequest& r) const {
  std::vector<std::string> args = {options_.executable.string(),
          "run",
          r.scene_file.string(),
          "--out",
          r.run_dir.string(),
          "--threads",
          std::to_string(r.threads),
          "--progress",
          "jsonl",
          "--checkpoint-every-s",
          seconds_text(r.checkpoint_every_s)};
  if (!r.packing_cache.empty()) args.insert(args.end(), {"--packing-cache", r.packing_cache.string()});
  return args;
}

std::string LocalBackend::command_line(const LaunchRequest& request) const {
  std::string out = "OMP_NUM_THREADS=" + std::to_string(request.threads);
  for (const auto& a : arguments(request)) out += " " + shell_quote(a);
  return out;
}

std::string LocalBackend::launch(const LaunchRequest& request) {
  if (free_slots() == 0) throw BackendError("no free slot");
  // Everything the child needs is built before fork(): after it, only async-signal-safe calls.
  const std::vector<std::string> args = arguments(request);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string threads_env = "OMP_NUM_THREADS=" + std::to_string(request.threads);
  std::vector<char*> envp;
  for (char** e = environ; e && *e; ++e) {
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) envp.push_back(*e);
  }
  envp.push_back(const_cast<char*>(threads_env.c_str()));
  envp.push_back(nullptr);

  const int log_fd =
      ::open(request.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    throw BackendError("cannot open " + request.log_file.string() + ": " + std::strerror(errno));
  }
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  int out[2];
  if (null_fd < 0 || ::pipe2(out, O_CLOEXEC) != 0) {
    const std::string error = std::strerror(errno);
    ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);
    throw BackendError("cannot create the child's pipes: " + error);
  }
  // The backend's own limit (--memory-limit-mb) where one is set, else the run's from its estimate.
  rlimit memory_limit{RLIM_INFINITY, RLIM_INFINITY};
  const double limit_bytes =
      options_.memory_limit_bytes > 0 ? double(options_.memory_limit_bytes) : request.memory_limit_bytes;
  if (limit_bytes > 0) memory_limit.rlim_cur = memory_limit.rlim_max = rlim_t(limit_bytes);
  errno = 0;
  const int own_nice = ::getpriority(PRIO_PROCESS, 0);  // -1 is a valid niceness: errno tells
  const int child_nice = std::min(kMaxNice, (errno == 0 ? own_nice : 0) + options_.nice);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string error = std::strerror(errno);
    for (int fd : {log_fd, null_fd, out[0], out[1]}) ::close(fd);
    throw BackendError("fork: " + error);
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the orchestrator died before prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    if (memory_limit.rlim_cur != RLIM_INFINITY) ::setrlimit(RLIMIT_AS, &memory_limit);
    // The child is one thread here; the threads the run starts inherit its niceness.
    if (options_.nice != 0) ::setpriority(PRIO_PROCESS, 0, child_nice);
    ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(out[1], 2);
    ::execve(argv[0], argv.data(), envp.data());
    static const char kMessage[] = "twinmix orchestrator: exec failed\n";
    write_all(2, kMessage, sizeof kMessage - 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so that a cancel right away reaches the group
  ::close(null_fd);
  ::close(out[1]);
  ::fcntl(out[0], F_SETFL, ::fcntl(out[0], F_GETFL) | O_NONBLOCK);
  auto child = std::make_unique<Child>();
  child->pid = pid;
  child->run_id = request.run_id;
  child->attempt = request.attempt;
  child->output_fd = out[0];
  child->log_fd = log_fd;
  children_.push_back(std::move(child));
  return std::to_string(pid);
}

void LocalBackend::handle_line(Child& child, const std::string& line,
                               std::vector<BackendEvent>& events) {
  write_all(child.log_fd, line.data(), line.size());
  write_all(child.log_fd, "\n", 1);
  if (auto progress = parse_progress_line(line)) {
    BackendEvent e;
    e.kind = BackendEvent::Kind::Progress;
    e.run_id = child.run_id;
    e.attempt = child.attempt;
    e.progress = *progress;
    events.push_back(std::move(e));
    return;
  }
  if (line.empty()) return;
  child.tail.push_back(line);
  if (child.tail.size() > kTailLines) child.tail.pop_front();
}

void LocalBackend::read_output(Child& child, std::vector<BackendEvent>& events) {
  char buffer[kReadChunk];
  while (!child.output_closed) {
    const ssize_t n = ::read(child.output_fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return;  // EAGAIN: nothing more for now
    if (n == 0) {
      child.output_closed = true;
      break;
    }
    child.partial.append(buffer, std::size_t(n));
    std::size_t start = 0;
    for (std::size_t nl; (nl = child.partial.find('\n', start)) != std::string::npos;
         start = nl + 1) {
      handle_line(child, child.partial.substr(start, nl - start), events);
    }
    child.partial.erase(0, start);
  }
  if (!child.partial.empty()) {
    handle_line(child, child.partial, events);
    child.partial.clear();
  }
}

std::vector<BackendEvent> LocalBackend::poll(std::chrono::milliseconds timeout) {
  std::vector<BackendEvent> events;
  std::vector<pollfd> fds = {{wake_.read_fd(), POLLIN, 0}};
  std::vector<Child*> owners = {nullptr};
  bool waiting_to_reap = false;
  for (auto& c : children_) {
    if (c->output_closed) {
      waiting_to_reap = true;
    } else {
      fds.push_back({c->output_fd, POLLIN, 0});
      owners.push_back(c.get());
    }
    if (c->kill_at) waiting_to_reap = true;
  }
  if (waiting_to_reap) timeout = std::min(timeout, std::chrono::milliseconds(kReapInterval));
  int ready = ::poll(fds.data(), fds.size(), int(timeout.count()));
  if (ready < 0 && errno != EINTR) ready = 0;
  if (fds[0].revents & POLLIN) wake_.drain();
  for (std::size_t i = 1; i < fds.size(); ++i) {
    if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) read_output(*owners[i], events);
  }
  const auto now = std::chrono::steady_clock::now();
  for (auto it = children_.begin(); it != children_.end();) {
    Child& c = **it;
    if (c.kill_at && now >= *c.kill_at) {
      ::kill(-c.pid, SIGKILL);
      c.kill_at.reset();
    }
    int status = 0;
    const pid_t done = ::waitpid(c.pid, &status, WNOHANG);
    const bool lost = done < 0 && errno == ECHILD;  // reaped by someone else: status unknown
    if (done != c.pid && !lost) {
      ++it;
      continue;
    }
    read_output(c, events);  // what is left in the pipe (a grandchild may hold it open: no wait)
    BackendEvent e;
    e.kind = BackendEvent::Kind::Exited;
    e.run_id = c.run_id;
    e.attempt = c.attempt;
    if (lost) e.exit.reason = "the child's exit status was lost";
    if (!lost && WIFEXITED(status)) e.exit.exit_code = WEXITSTATUS(status);
    if (!lost && WIFSIGNALED(status)) e.exit.signal = WTERMSIG(status);
    for (const auto& line : c.tail) e.exit.log_tail += line + "\n";
    events.push_back(std::move(e));
    ::close(c.output_fd);
    ::close(c.log_fd);
    it = children_.erase(it);
  }
  return events;
}

void LocalBackend::cancel(const std::string& run_id) {
  for (auto& c : children_) {
    if (c->run_id != run_id || c->kill_at) continue;
    ::kill(-c->pid, SIGTERM);
    c->kill_at = std::chrono::steady_clock::now() + options_.stop_grace;
  }
}

void LocalBackend::stop_all() {
  if (children_.empty()) return;
  for (auto& c : children_) ::kill(-c->pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + options_.stop_grace;
  for (auto& c : children_) {
    int status = 0;
    while (::waitpid(c->pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(-c->pid, SIGKILL);
        ::waitpid(c->pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(kReapInterval);
    }
    ::close(c->output_fd);
    ::close(c->log_fd);
  }
  children_.clear();
}

void LocalBackend::wake() { wake_.wake(); }

}  // namespace twinmix::orchestrator
