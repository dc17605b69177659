#include <omp.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"
#include "solver/io/checkpoint.h"
#include "solver/run/defaults.h"
#include "solver/run/run.h"

namespace twinmix::app {
namespace {

constexpr int kExitUnstable = 3;

void print_bar(const run::Progress& p) {
  constexpr int kWidth = 40;
  const double fraction = p.end_s > 0 ? p.t_s / p.end_s : 1;
  const int filled = static_cast<int>(fraction * kWidth);
  std::fprintf(stderr, "\r[%s%s] %5.1f%%  t = %.3g / %.3g s  step %zu  eta %.0f s",
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
               100 * fraction, p.t_s, p.end_s, p.step, p.eta_s);
  if (fraction >= 1) std::fprintf(stderr, "\n");
}

void print_jsonl(const run::Progress& p) {
  const nlohmann::json line = {{"event", "progress"}, {"t_s", p.t_s},    {"end_s", p.end_s},
                               {"step", p.step},      {"wall_s", p.wall_s}, {"eta_s", p.eta_s}};
  std::cerr << line.dump() << std::endl;
}

}  // namespace

int run_command(const Args& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0) {
    std::cerr << "usage: twinmix run SCENE.json --out DIR [--threads N] [--progress bar|jsonl]\n"
                 "                   [--checkpoint-every-s WALL_S (default 600; 0 = none)]\n"
                 "                   [--packing-cache DIR (packed starts shared between runs)]\n";
    return 2;
  }
  refuse_unknown_options(
      args, "twinmix run",
      {{"--out", "--threads", "--progress", "--checkpoint-every-s", "--packing-cache"}, {}});
  const std::string out_dir = flag_value(args, "--out", "");
  if (out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  const int threads = threads_flag(args);
  if (threads > 0) omp_set_num_threads(threads);
  const std::string progress = flag_value(args, "--progress", "bar");
  if (progress != "bar" && progress != "jsonl") throw std::invalid_argument("--progress must be bar or jsonl");

  std::ifstream in(args[0]);
  if (!in) throw std::runtime_error("cannot read " + args[0]);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json user;
  try {
    user = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    std::cerr << args[0] << ": malformed JSON: " << e.what() << "\n";
    return 1;
  }
  const scene::Resolution resolution = run::validate_scene(user);
  if (!resolution.ok()) {
    std::cerr << scene::format_errors(resolution.errors);
    return 1;
  }
  run::Options options;
  options.out_dir = out_dir;
  options.checkpoint_every_s =
      number_flag(args, "--checkpoint-every-s", run::kDefaultCheckpointEveryS, 0, 1e9);
  options.packing_cache_dir = flag_value(args, "--packing-cache", "");
  options.command = "twinmix run";
  for (const auto& a : args) options.command += " " + a;
  options.on_progress = progress == "jsonl" ? print_jsonl : print_bar;
  const run::RunResult result = run::run_scene(resolution.scene, options);
  const nlohmann::json resumed = result.checkpoints.is_object()
                                     ? result.checkpoints.value("resumed_from", nlohmann::json())
                                     : nlohmann::json();
  if (!resumed.is_null()) {
    std::cerr << "twinmix run: resumed from the checkpoint at t = " << resumed["t_s"] << " s, step "
              << resumed["step"] << "\n";
  }
  const std::string status = nlohmann::json(result.status).get<std::string>();
  if (result.status != run::result::Status::Completed)
    std::cerr << "twinmix run: " << status << ": " << result.error << "\n";
  std::cout << out_dir << "/result.json: " << status << ", " << result.steps.value_or(0) << " steps, "
            << result.wall_seconds.value_or(0) << " s\n";
  switch (result.status) {
    case run::result::Status::Completed: return 0;
    case run::result::Status::Unstable: return kExitUnstable;
    case run::result::Status::Failed: break;
  }
  return 1;
}

}  // namespace twinmix::app
