#include "orchestrator/slurm/slurm_backend.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "orchestrator/slurm/slurm_batch.h"
#include "orchestrator/slurm/slurm_process.h"
#include "orchestrator/slurm/slurm_task_log.h"
#include "orchestrator/slurm/slurm_task_state.h"
#include "orchestrator/study/cost_model.h"

namespace twinmix::orchestrator {
namespace {

constexpr int kSignalExitBase = 128;  // a shell's $? for a child a signal ended
constexpr auto kStopPoll = std::chrono::milliseconds(500);
constexpr const char* kBatchFolder = "_slurm";  // in the runs root; never a run id (hex)

std::string join(const std::vector<std::string>& items, char separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : std::string(1, separator)) + item;
  return out;
}

std::optional<int> read_exit_status(const std::filesystem::path& file) {
  std::ifstream in(file);
  int code = 0;
  if (!(in >> code)) return std::nullopt;
  return code;
}

// sacct's and the completion log's "code:signal".
std::optional<int> signal_of(const std::string& exit_code) {
  const auto colon = exit_code.find(':');
  if (colon == std::string::npos) return std::nullopt;
  try {
    const int signal = std::stoi(exit_code.substr(colon + 1));
    return signal > 0 ? std::optional<int>(signal) : std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string unique_stamp() {
  return std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
}

}  // namespace

struct SlurmBackend::Task {
  LaunchRequest request;
  std::string array_job;  // the job id of its array
  std::string name;       // "<array>_<index>", its job id for scancel and the store
  TaskLog log;
  int missing = 0;  // state polls in a row that found it nowhere
  bool ended = false;
};

SlurmBackend::SlurmBackend(SlurmBackendOptions options) : options_(std::move(options)) {
  if (options_.max_submitted == 0) throw BackendError("the SLURM backend needs max_submitted > 0");
}

SlurmBackend::~SlurmBackend() {
  stop_all();
}

std::size_t SlurmBackend::free_slots() const {
  return tasks_.size() >= options_.max_submitted ? 0 : options_.max_submitted - tasks_.size();
}

std::string SlurmBackend::command_line(const LaunchRequest& request) const {
  return task_command_line(options_.executable, request) + "  # a task of a SLURM job array";
}

std::string SlurmBackend::launch(const LaunchRequest& request) {
  const auto outcome = launch_batch({request});
  if (!outcome[0].error.empty()) throw BackendError(outcome[0].error);
  return outcome[0].job;
}

// One array per study: its tasks share a job name, so `squeue --name` and `scancel --name` find
// a study's jobs, and the singleton dependency keeps its throttle across its arrays.
std::vector<LaunchOutcome> SlurmBackend::launch_batch(const std::vector<LaunchRequest>& requests) {
  std::map<std::string, std::vector<std::size_t>> by_study;
  for (std::size_t i = 0; i < requests.size(); ++i) by_study[requests[i].study].push_back(i);
  std::vector<LaunchOutcome> out(requests.size());
  for (const auto& [study, indices] : by_study) {
    std::vector<LaunchRequest> batch;
    for (std::size_t i : indices) batch.push_back(requests[i]);
    const auto outcomes = submit_array(study, batch);
    for (std::size_t k = 0; k < indices.size(); ++k) out[indices[k]] = outcomes[k];
  }
  return out;
}

SlurmResources SlurmBackend::resources_for(const std::vector<LaunchRequest>& requests) const {
  std::optional<SlurmResources> all;
  for (const auto& r : requests) {
    std::ifstream in(r.scene_file);
    const nlohmann::json scene = nlohmann::json::parse(in, nullptr, false);
    CostEstimate cost;
    if (scene.is_discarded()) {
      cost.error = "unreadable scene";
    } else {
      cost = estimate_cost(scene);
    }
    const SlurmResources one = resources_for_run(cost, r.threads);
    all = all ? covering(*all, one) : one;
  }
  return all.value_or(SlurmResources{});
}

std::vector<LaunchOutcome> SlurmBackend::submit_array(const std::string& study,
                                                      const std::vector<LaunchRequest>& requests) {
  std::vector<LaunchOutcome> out(requests.size());
  auto fail_all = [&](const std::string& why) {
    for (auto& o : out) o = {"", why};
    return out;
  };
  SlurmArray array;
  array.job_name = slurm_job_name("twinmix-" + (study.empty() ? std::string("runs") : study));
  array.tasks = requests;
  array.resources = resources_for(requests);
  array.throttle = options_.throttle;
  array.after_earlier_arrays = options_.throttle > 0;
  array.partition = options_.partition;
  array.account = options_.account;
  array.work_dir = requests.front().run_dir.parent_path();
  const std::filesystem::path folder = array.work_dir / kBatchFolder;
  array.output = folder / (array.job_name + "-%A_%a.out");
  const std::filesystem::path script = folder / (array.job_name + "-" + unique_stamp() + ".sh");
  try {
    std::filesystem::create_directories(folder);
    std::ofstream file(script, std::ios::trunc);
    file << array_batch_script(options_.executable, array);
    file.close();
    if (!file) return fail_all("cannot write " + script.string());
    // What a task leaves behind belongs to this attempt only.
    for (const auto& r : requests) {
      std::filesystem::remove(exit_status_file(r));
      std::filesystem::remove(r.log_file);
    }
  } catch (const std::exception& e) {
    return fail_all(std::string("preparing the job array: ") + e.what());
  }
  ProcessOutput sbatch;
  try {
    sbatch = run_process(sbatch_arguments(array, script), options_.command_timeout);
  } catch (const std::exception& e) {
    return fail_all(e.what());
  }
  const std::string array_job = sbatch.ok() ? parse_sbatch_job_id(sbatch.out) : "";
  if (array_job.empty()) return fail_all("sbatch: " + sbatch.describe());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    auto task =
        std::make_unique<Task>(Task{requests[i], array_job, slurm_task_name(array_job, int(i)),
                                    TaskLog(requests[i].log_file), 0, false});
    out[i] = {task->name, ""};
    tasks_.push_back(std::move(task));
  }
  return out;
}

std::vector<BackendEvent> SlurmBackend::poll(std::chrono::milliseconds timeout) {
  std::vector<BackendEvent> events;
  auto now = std::chrono::steady_clock::now();
  if (!tasks_.empty()) {
    const auto due = std::min(next_log_read_, next_state_poll_);
    timeout = std::min(timeout,
                       std::max(std::chrono::milliseconds(0),
                                std::chrono::duration_cast<std::chrono::milliseconds>(due - now)));
  }
  pollfd wake = {wake_.read_fd(), POLLIN, 0};
  if (::poll(&wake, 1, int(timeout.count())) > 0) wake_.drain();
  if (tasks_.empty()) return events;
  now = std::chrono::steady_clock::now();
  if (now >= next_log_read_) {
    next_log_read_ = now + options_.log_poll;
    read_logs(events);
  }
  if (now >= next_state_poll_) {
    next_state_poll_ = now + options_.state_poll;
    poll_states(events);
  }
  tasks_.erase(std::remove_if(tasks_.begin(), tasks_.end(), [](const auto& t) { return t->ended; }),
               tasks_.end());
  return events;
}

// Progress from the logs; a task whose status file says it exited 0 has ended, whatever SLURM
// still shows (it is completing). Any other status waits for SLURM's word on why.
void SlurmBackend::read_logs(std::vector<BackendEvent>& events) {
  for (auto& task : tasks_) {
    for (const auto& progress : task->log.read_new()) {
      BackendEvent e;
      e.kind = BackendEvent::Kind::Progress;
      e.run_id = task->request.run_id;
      e.attempt = task->request.attempt;
      e.progress = progress;
      events.push_back(std::move(e));
    }
    const auto status = read_exit_status(exit_status_file(task->request));
    if (status == 0) {
      end_task(*task, {task->name, "COMPLETED", "0:0"}, events);
    } else if (status) {
      next_state_poll_ = std::chrono::steady_clock::now();
    }
  }
}

void SlurmBackend::poll_states(std::vector<BackendEvent>& events) {
  std::vector<std::string> arrays = submitted_arrays();
  if (arrays.empty()) return;
  std::vector<std::string> args = {"squeue"};
  for (const auto& o : squeue_task_options()) args.push_back(o);
  args.push_back("--jobs=" + join(arrays, ','));
  ProcessOutput squeue;
  try {
    squeue = run_process(args, options_.command_timeout);
  } catch (const std::exception&) {
    return;  // no squeue now: nothing can be decided; asked again at the next poll
  }
  // squeue fails outright only when it knows none of the arrays (all purged); any other failure
  // (the controller is unreachable) decides nothing.
  const bool none_known = squeue.err.find("Invalid job id") != std::string::npos;
  if (!squeue.ok() && !none_known) return;
  std::map<std::string, std::string> states;
  for (const auto& r : parse_squeue_tasks(squeue.out)) states[r.task] = r.state;

  std::vector<std::string> missing;
  for (auto& task : tasks_) {
    if (task->ended) continue;
    const auto it = states.find(task->name);
    if (it == states.end()) {
      missing.push_back(task->name);
      continue;
    }
    task->missing = 0;
    if (slurm_phase(it->second) == SlurmPhase::Ended)
      end_task(*task, {task->name, it->second, ""}, events);
  }
  if (missing.empty()) return;
  const auto elsewhere = ended_elsewhere(missing);
  for (auto& task : tasks_) {
    if (task->ended || states.count(task->name)) continue;
    const auto it = elsewhere.find(task->name);
    if (it != elsewhere.end()) {
      end_task(*task, it->second, events);
    } else if (++task->missing >= options_.missing_polls) {
      end_task(*task, {task->name, "", ""}, events);
    }
  }
}

// Tasks the controller no longer holds: sacct where accounting is on, else the completion log.
std::map<std::string, SlurmTaskRecord> SlurmBackend::ended_elsewhere(
    const std::vector<std::string>& tasks) {
  std::map<std::string, SlurmTaskRecord> out;
  if (!accounting_off_) {
    std::vector<std::string> args = {"sacct"};
    for (const auto& o : sacct_task_options()) args.push_back(o);
    args.push_back("--jobs=" + join(tasks, ','));
    try {
      const ProcessOutput sacct = run_process(args, options_.command_timeout);
      if (sacct.err.find("accounting storage is disabled") != std::string::npos) {
        accounting_off_ = true;
      }
      if (sacct.ok()) {
        for (const auto& r : parse_sacct_tasks(sacct.out)) {
          if (slurm_phase(r.state) == SlurmPhase::Ended) out[r.task] = r;
        }
      }
    } catch (const std::exception&) {
      accounting_off_ = true;  // no sacct on this machine
    }
  }
  read_job_completion_log();
  for (const auto& name : tasks) {
    if (out.count(name)) continue;
    const auto it = completions_.find(name);
    if (it != completions_.end()) out[name] = it->second;
  }
  return out;
}

// jobcomp/filetxt's log (JobCompLoc), when it is readable here: read on from where we stopped,
// keeping the records of our arrays.
void SlurmBackend::read_job_completion_log() {
  if (!completion_log_) {
    completion_log_.emplace();
    try {
      const ProcessOutput config =
          run_process({"scontrol", "show", "config"}, options_.command_timeout);
      if (config.ok() &&
          slurm_config_value(config.out, "JobCompType").find("filetxt") != std::string::npos) {
        const std::string location = slurm_config_value(config.out, "JobCompLoc");
        if (!location.empty()) *completion_log_ = std::filesystem::path(location);
      }
    } catch (const std::exception&) {
      // no scontrol: no completion log
    }
  }
  if (!*completion_log_) return;
  std::ifstream in(**completion_log_, std::ios::binary);
  if (!in) return;
  in.seekg(std::streamoff(completion_log_offset_));
  std::stringstream text;
  text << in.rdbuf();
  std::string lines = text.str();
  const auto complete = lines.rfind('\n');
  if (complete == std::string::npos) return;
  lines.resize(complete + 1);
  completion_log_offset_ += lines.size();
  const std::vector<std::string> arrays = submitted_arrays();
  const std::set<std::string> ours(arrays.begin(), arrays.end());
  for (const auto& r : parse_job_completions(lines)) {
    if (ours.count(r.task.substr(0, r.task.find('_')))) completions_[r.task] = r;
  }
}

void SlurmBackend::end_task(Task& task, const SlurmTaskRecord& record,
                            std::vector<BackendEvent>& events) {
  BackendEvent e;
  for (const auto& progress : task.log.read_new()) {
    e.kind = BackendEvent::Kind::Progress;
    e.run_id = task.request.run_id;
    e.attempt = task.request.attempt;
    e.progress = progress;
    events.push_back(e);
  }
  e = BackendEvent{};
  e.kind = BackendEvent::Kind::Exited;
  e.run_id = task.request.run_id;
  e.attempt = task.request.attempt;
  const auto status = read_exit_status(exit_status_file(task.request));
  if (status && *status > kSignalExitBase) e.exit.signal = *status - kSignalExitBase;
  if (status && *status <= kSignalExitBase) e.exit.exit_code = *status;
  if (!status) e.exit.signal = signal_of(record.exit_code);
  const std::string state = slurm_state_name(record.state);
  if (state.empty() && !status) {
    e.exit.reason = "SLURM task " + task.name +
                    " left the queue with no record of how it ended (cancelled before it "
                    "started, or purged)";
  } else if (state == "COMPLETED" && !status) {
    e.exit.reason = "SLURM task " + task.name + " COMPLETED without writing its exit status";
  } else if (!state.empty() && state != "COMPLETED") {
    e.exit.reason = "SLURM task " + task.name + " " + state + ": " + slurm_end_reason(state);
  }
  e.exit.log_tail = task.log.tail();
  events.push_back(std::move(e));
  task.ended = true;
  completions_.erase(task.name);
}

void SlurmBackend::cancel(const std::string& run_id) {
  for (auto& task : tasks_) {
    if (task->request.run_id != run_id || task->ended) continue;
    try {
      run_process({"scancel", task->name}, options_.command_timeout);
    } catch (const std::exception&) {
      // no scancel: the task runs to its end and is recorded as cancelled then
    }
    next_state_poll_ = std::chrono::steady_clock::now();
  }
}

void SlurmBackend::stop_all() {
  const std::vector<std::string> arrays = submitted_arrays();
  if (arrays.empty()) return;
  std::vector<std::string> names;
  for (const auto& task : tasks_)
    if (!task->ended) names.push_back(task->name);
  std::vector<std::string> scancel = {"scancel"};
  scancel.insert(scancel.end(), names.begin(), names.end());
  try {
    run_process(scancel, options_.command_timeout);
  } catch (const std::exception&) {
    tasks_.clear();
    return;
  }
  std::vector<std::string> args = {"squeue"};
  for (const auto& o : squeue_task_options()) args.push_back(o);
  args.push_back("--jobs=" + join(arrays, ','));
  const std::set<std::string> ours(names.begin(), names.end());
  const auto deadline = std::chrono::steady_clock::now() + options_.stop_wait;
  while (std::chrono::steady_clock::now() < deadline) {
    ProcessOutput squeue;
    try {
      squeue = run_process(args, options_.command_timeout);
    } catch (const std::exception&) {
      break;
    }
    bool any_left = false;
    for (const auto& r : parse_squeue_tasks(squeue.out)) {
      any_left = any_left || (ours.count(r.task) && slurm_phase(r.state) != SlurmPhase::Ended);
    }
    if (!any_left) break;
    std::this_thread::sleep_for(kStopPoll);
  }
  tasks_.clear();
}

std::vector<std::string> SlurmBackend::submitted_arrays() const {
  std::set<std::string> arrays;
  for (const auto& task : tasks_)
    if (!task->ended) arrays.insert(task->array_job);
  return {arrays.begin(), arrays.end()};
}

void SlurmBackend::wake() { wake_.wake(); }

}  // namespace twinmix::orchestrator
