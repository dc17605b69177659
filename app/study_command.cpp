// twinmix study: expand a study, validate every point, then run it on local workers (or list it
// with --dry-run); `study explain` shows what went into a run id; `study cancel` cancels a study.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "orchestrator/report/study_report.h"
#include "orchestrator/run/scheduler.h"
#include "orchestrator/store/store.h"
#include "orchestrator/study/canonical_json.h"
#include "orchestrator/study/run_identity.h"
#include "orchestrator/study/study.h"

namespace twinmix::app {
namespace {

namespace orc = twinmix::orchestrator;
using nlohmann::json;

constexpr int kExitUsage = 2;
constexpr int kExitRefused = 2;
constexpr int kExitUnstable = 3;
constexpr int kExitInterrupted = 130;
constexpr int kDefaultMaxAttempts = 3;
constexpr std::size_t kMinRunIdPrefix = 8;
constexpr auto kDisplayInterval = std::chrono::milliseconds(500);
// Above this many runs the live display shows only the running ones and a count line.
constexpr std::size_t kMaxLiveLines = 20;

constexpr const char* kUsage =
    "usage: twinmix study SPEC.json --db FILE [--tier NAME] [--workers N] [--threads-per-run M]\n"
    "                     [--max-attempts K] [--runs-dir DIR] [--dry-run]\n"
    "                     [--backend local|slurm] [--partition P] [--account A]\n"
    "                     [--slurm-poll-s S] [--checkpoint-every-s WALL_S (default 600)]\n"
    "                     [--memory-limit-mb MB (local workers' address space; default from\n"
    "                      each run's estimate: 2 x its memory + 256 MiB + 192 MiB a thread)]\n"
    "                     [--max-run-memory-mb MB (refuse runs estimated beyond; default half\n"
    "                      the machine's memory)] [--max-run-core-hours H (default a week of\n"
    "                      all cores)] [--max-study-runs N (1000)] [--allow-large-study]\n"
    "       twinmix study explain RUN_ID --db FILE\n"
    "       twinmix study cancel STUDY --db FILE\n";

std::atomic<int> g_signal{0};

extern "C" void on_signal(int sig) { g_signal = sig; }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// What the database already knows about these runs, without creating or migrating it.
std::map<std::string, orc::RunStatus> stored_states(const std::string& db,
                                                    const orc::ExpandedStudy& study) {
  std::map<std::string, orc::RunStatus> out;
  if (db.empty() || !std::filesystem::exists(db)) return out;
  try {
    orc::StoreReader store(db);
    for (const auto& p : study.points) {
      if (auto run = store.run(p.run_id)) out[p.run_id] = run->status;
    }
  } catch (const orc::StoreError& e) {
    std::cerr << "(cannot read " << db << ": " << e.what() << ")\n";
  }
  return out;
}

int dry_run(const orc::ExpandedStudy& study, const std::string& db) {
  std::vector<orc::CostEstimate> costs;
  for (const auto& p : study.points) costs.push_back(orc::estimate_cost(p.scene));
  std::cout << orc::dry_run_table(study, costs, stored_states(db, study));
  return 0;
}

// Redraws one line per run on a terminal; elsewhere prints a line when a run changes state.
class Display {
 public:
  explicit Display(bool terminal) : terminal_(terminal) {}

  void update(const std::vector<orc::StudyRunRecord>& rows) {
    if (terminal_) return redraw(rows);
    for (const auto& row : rows) {
      const std::string key = row.run.run_id;
      const auto state = std::make_pair(row.run.status, row.run.attempt);
      auto it = last_.find(key);
      if (it != last_.end() && it->second == state) continue;
      last_[key] = state;
      std::cerr << orc::run_progress_line(row) << "\n";
    }
  }

 private:
  void redraw(const std::vector<orc::StudyRunRecord>& rows) {
    std::string text;
    std::size_t lines = 0;
    const bool all = rows.size() <= kMaxLiveLines;
    orc::StatusCounts counts;
    for (const auto& row : rows) {
      switch (row.run.status) {
        case orc::RunStatus::Queued:
          ++counts.queued;
          break;
        case orc::RunStatus::Running:
          ++counts.running;
          break;
        case orc::RunStatus::Completed:
          ++counts.completed;
          break;
        case orc::RunStatus::Failed:
          ++counts.failed;
          break;
        case orc::RunStatus::Unstable:
          ++counts.unstable;
          break;
        case orc::RunStatus::Cancelled:
          ++counts.cancelled;
          break;
      }
      if (!all && row.run.status != orc::RunStatus::Running) continue;
      text += "\x1b[2K" + orc::run_progress_line(row) + "\n";
      ++lines;
    }
    if (!all) {
      text += "\x1b[2K" + std::to_string(counts.completed) + " completed, " +
              std::to_string(counts.queued) + " queued, " +
              std::to_string(counts.failed + counts.unstable + counts.cancelled) +
              " failed/unstable/cancelled of " + std::to_string(rows.size()) + "\n";
      ++lines;
    }
    std::string up;
    if (drawn_ > 0) up = "\x1b[" + std::to_string(drawn_) + "F";
    std::string clear;
    for (std::size_t i = lines; i < drawn_; ++i) clear += "\x1b[2K\n";
    std::cerr << up << text << clear << std::flush;
    drawn_ = std::max(lines, drawn_);
  }

  bool terminal_;
  std::size_t drawn_ = 0;
  std::map<std::string, std::pair<orc::RunStatus, int>> last_;
};

int run_study(const orc::ExpandedStudy& study, const std::string& db, const Args& args) {
  const int threads = int_flag(args, "--threads-per-run", 1, 1, 1024);
  const int max_attempts = int_flag(args, "--max-attempts", kDefaultMaxAttempts, 1, 100);
  BackendChoice backend = make_backend(args, threads);

  orc::Store store(db);
  orc::SchedulerOptions options;
  options.threads_per_run = threads;
  options.max_attempts = max_attempts;
  options.runs_root = flag_value(args, "--runs-dir", "");
  options.checkpoint_every_s =
      number_flag(args, "--checkpoint-every-s", run::kDefaultCheckpointEveryS, 0, 1e9);
  options.only_study_id = study.study_id;
  orc::Scheduler scheduler(store, std::move(backend.backend), options);
  scheduler.set_listener([](const orc::SchedulerEvent& e) {
    if (e.kind == orc::SchedulerEvent::Kind::Error)
      std::cerr << "twinmix study: " << e.message << "\n";
  });
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  scheduler.start();
  const orc::SubmitOutcome submitted = scheduler.submit(study);
  std::cerr << "study " << study.name << " (" << study.study_id << "): " << submitted.runs
            << " runs, " << submitted.queued << " new, " << submitted.requeued << " requeued, "
            << submitted.reused << " reused; " << backend.description << "; runs in "
            << scheduler.runs_root().string() << "\n";

  Display display(::isatty(2) == 1);
  while (g_signal == 0) {
    const bool settled = scheduler.wait_until_settled(study.study_id, kDisplayInterval);
    display.update(store.study_runs(study.study_id));
    if (settled) break;
  }
  if (g_signal != 0) {
    scheduler.stop();
    std::cerr << "\ninterrupted: running runs were stopped and queued again; run the same command "
                 "to resume\n";
    return kExitInterrupted;
  }
  scheduler.stop();
  const auto record = store.find_study(study.study_id);
  std::cout << orc::summary_table(store, *record);
  const auto status = store.study_status(study.study_id);
  if (status->counts.failed > 0 || status->counts.cancelled > 0) return 1;
  return status->counts.unstable > 0 ? kExitUnstable : 0;
}

int explain(const Args& args) {
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  refuse_unknown_options(args, "twinmix study explain", {{"--db"}, {}});
  const std::string db = flag_value(args, "--db", "");
  if (db.empty()) throw std::invalid_argument("--db FILE is required");
  std::string prefix = args[1];
  std::transform(prefix.begin(), prefix.end(), prefix.begin(), ::tolower);
  if (prefix.size() < kMinRunIdPrefix ||
      prefix.find_first_not_of("0123456789abcdef") != std::string::npos) {
    std::cerr << "twinmix study explain: a run id is hex digits (at least " << kMinRunIdPrefix
              << ")\n";
    return kExitUsage;
  }
  orc::StoreReader store(db);
  const auto ids = store.run_ids_with_prefix(prefix, 2);
  if (ids.size() != 1) {
    std::cerr << "twinmix study explain: " << (ids.empty() ? "no run " : "more than one run ")
              << "starts with " << prefix << "\n";
    return 1;
  }
  const auto run = store.run(ids[0]);
  const json document = orc::identity_document(run->scene, run->model_version);
  const std::string recomputed = orc::run_id(run->scene, run->model_version);
  std::cout << "run " << run->run_id << "\n\n"
            << "run id = SHA-256 of the canonical JSON of {model_version, scene}: keys sorted,\n"
            << "no whitespace, integral numbers as integers, others in shortest round-trip form.\n"
            << "model version: " << run->model_version << "\n"
            << "recomputed:    " << recomputed
            << (recomputed == run->run_id ? " (matches)" : " (DIFFERS: the store is inconsistent)")
            << "\n\nhashed text:\n"
            << orc::canonical_json(document) << "\n\nscene (every default filled in):\n"
            << run->scene.dump(2) << "\n\n";
  std::cout << "status: " << orc::to_string(run->status) << ", attempt " << run->attempt << " of "
            << run->max_attempts << (run->error.empty() ? "" : ", " + run->error) << "\n";
  for (const auto& [study_id, point] : store.points_of_run(run->run_id)) {
    const auto study = store.find_study(study_id);
    std::cout << "in study " << (study ? study->name : "?") << " (" << study_id << ") point "
              << point << "\n";
  }
  const auto provenance = store.provenance(run->run_id);
  if (!provenance.empty()) {
    json last = provenance.back();
    last.erase("child");
    last.erase("orchestrator");
    std::cout << "\nprovenance of attempt " << last.value("attempt", 0)
              << " (not part of the hash):\n"
              << last.dump(2) << "\n";
  }
  return 0;
}

// Cancelling from another process: the running orchestrator sees the runs leave the running state
// at its next progress write and stops them; queued runs are simply never started.
int cancel(const Args& args) {
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  refuse_unknown_options(args, "twinmix study cancel", {{"--db"}, {}});
  const std::string db = flag_value(args, "--db", "");
  if (db.empty()) throw std::invalid_argument("--db FILE is required");
  if (!std::filesystem::exists(db)) throw std::runtime_error("no database " + db);
  orc::Store store(db);
  const auto study = store.find_study(args[1]);
  if (!study) {
    std::cerr << "twinmix study cancel: no study " << args[1] << "\n";
    return 1;
  }
  const orc::CancelOutcome out = store.cancel_study(study->study_id);
  std::cout << "cancelled study " << study->name << " (" << study->study_id
            << "): " << out.cancelled_queued << " queued and " << out.cancelled_running.size()
            << " running runs\n";
  return 0;
}

}  // namespace

int study_command(const Args& args) {
  if (args.empty() || args[0] == "--help") {
    std::cerr << kUsage;
    return args.empty() ? kExitUsage : 0;
  }
  if (args[0] == "explain") return explain(args);
  if (args[0] == "cancel") return cancel(args);
  if (args[0].rfind("--", 0) == 0) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  refuse_unknown_options(args, "twinmix study",
                         with_backend_options({{"--db", "--tier", "--threads-per-run",
                                                "--max-attempts", "--runs-dir",
                                                "--checkpoint-every-s"},
                                               {"--dry-run"}}));
  const std::string db = flag_value(args, "--db", "");
  const bool dry = has_flag(args, "--dry-run");
  if (db.empty() && !dry) throw std::invalid_argument("--db FILE is required");
  const std::string tier = flag_value(args, "--tier", "");

  orc::ExpandedStudy study = orc::expand_study_text(read_file(args[0]), tier);
  if (study.ok()) study.errors = orc::admit(study, admission_flags(args));
  if (!study.ok()) {
    std::cerr << args[0] << ": the study is refused (" << study.errors.size()
              << (study.errors.size() == 1 ? " error" : " errors")
              << "); nothing was stored or run:\n"
              << orc::format_study_errors(study.errors);
    return kExitRefused;
  }
  for (const auto& w : study.warnings)
    std::cerr << "warning: " << orc::format_study_error(w) << "\n";
  if (dry) return dry_run(study, db);
  return run_study(study, db, args);
}

}  // namespace twinmix::app
