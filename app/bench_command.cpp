// twinmix bench: the throughput of the whole SPH step on an extruder scene, at a list of
// resolutions. Each resolution runs in a child process of its own, so that its peak resident set
// is its own (the parent never starts OpenMP, so fork is safe). docs/performance.md quotes it.
#include <omp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"
#include "solver/run/run.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/simulation.h"

namespace twinmix::app {
namespace {

using nlohmann::json;

struct BenchOptions {
  json scene;  // the user's scene; resolution.dp_mm is set per size
  std::vector<double> dp_mm;
  int steps = 20, repeats = 3, warmup_steps = 3, threads = 0;
};

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  if (out.empty()) throw std::invalid_argument("--dp needs a comma-separated list of spacings in mm");
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Mean number of neighbours (fluid and wall) within the kernel support of a fluid particle, from
// the step's own neighbour list (a second grid would add its memory to the peak measured).
double neighbours_per_fluid_particle(const sph::Simulation& sim) {
  const sph::Particles& ps = sim.particles();
  const sph::NeighbourList& list = sim.neighbours();
  const sph::MinimumImage mi(sim.domain());
  const double R = sim.constants().kernel.support();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    for (const sph::IndexSpan nb : {list.fluid_of(i), list.walls_of(i)}) {
      for (std::uint32_t j : nb) {
        const double dx = mi(0, ps.x[i] - ps.x[j]), dy = mi(1, ps.y[i] - ps.y[j]),
                     dz = mi(2, ps.z[i] - ps.z[j]);
        pairs += dx * dx + dy * dy + dz * dz < R * R;
      }
    }
  }
  return ps.n_fluid ? double(pairs) / double(ps.n_fluid) : 0;
}

// One resolution, in the child: build, warm up, then `repeats` timed blocks of `steps` steps.
json measure(const BenchOptions& o, double dp_mm) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  json user = o.scene;
  user["resolution"]["dp_mm"] = dp_mm;
  const scene::Resolution r = run::validate_scene(user);
  if (!r.ok()) throw std::invalid_argument(scene::format_errors(r.errors));
  const auto t0 = std::chrono::steady_clock::now();
  sph::Simulation sim(r.scene, run::build_setup(r.scene));
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int s = 0; s < o.warmup_steps; ++s) sim.step(1e30);
  std::vector<double> seconds_per_step, cpu_seconds_per_step;
  for (int rep = 0; rep < o.repeats; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_seconds();
    for (int s = 0; s < o.steps; ++s) sim.step(1e30);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    seconds_per_step.push_back(wall / o.steps);
    cpu_seconds_per_step.push_back((process_cpu_seconds() - cpu_start) / o.steps);
  }
  const double step_s = median(seconds_per_step);
  const double n_fluid = double(sim.particles().n_fluid), n_wall = double(sim.particles().n_wall());
  const double neighbours = neighbours_per_fluid_particle(sim);
  return {{"dp_mm", dp_mm},
          {"fluid_particles", sim.particles().n_fluid},
          {"wall_particles", sim.particles().n_wall()},
          {"threads", omp_get_max_threads()},
          {"neighbours_per_particle", neighbours},
          {"setup_s", setup_s},
          {"seconds_per_step_median", step_s},
          // All threads' CPU time: on a shared machine the figure that others' load inflates least.
          {"cpu_seconds_per_step_median", median(cpu_seconds_per_step)},
          {"seconds_per_step_min", *std::min_element(seconds_per_step.begin(), seconds_per_step.end())},
          {"seconds_per_step_max", *std::max_element(seconds_per_step.begin(), seconds_per_step.end())},
          {"fluid_particle_steps_per_s", n_fluid / step_s},
          {"all_particle_steps_per_s", (n_fluid + n_wall) / step_s},
          // Pairs of the momentum pass (the continuity pass visits the same pairs once more).
          {"pair_interactions_per_s", n_fluid * neighbours / step_s},
          {"time_step_s", sim.last_dt()},
          // The step's neighbour list: pairs stored (fluid and wall lists) and the bytes it holds.
          {"neighbour_list_pairs", sim.neighbours().pairs()},
          {"neighbour_list_bytes", sim.neighbours().bytes()}};
}

// Runs measure() in a child and adds its peak resident set.
json measure_in_child(const BenchOptions& o, double dp_mm) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    close(fd[0]);
    std::string text;
    int code = 0;
    try {
      text = measure(o, dp_mm).dump();
    } catch (const std::exception& e) {
      text = json{{"error", e.what()}}.dump(), code = 1;
    }
    const ssize_t written = write(fd[1], text.data(), text.size());
    _exit(written == ssize_t(text.size()) ? code : 1);
  }
  close(fd[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) text.append(buf, std::size_t(n));
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (text.empty()) throw std::runtime_error("bench: the child for dp " + std::to_string(dp_mm) + " mm died");
  json out = json::parse(text);
  if (out.contains("error")) throw std::runtime_error(out["error"].get<std::string>());
  const double peak_bytes = double(usage.ru_maxrss) * 1024;  // ru_maxrss is in KiB on Linux
  const double particles = out["fluid_particles"].get<double>() + out["wall_particles"].get<double>();
  out["peak_rss_mib"] = peak_bytes / (1024 * 1024);
  out["peak_rss_bytes_per_particle"] = peak_bytes / particles;
  return out;
}

BenchOptions parse_options(const Args& args) {
  BenchOptions o;
  o.scene = {{"geometry", {{"element", "kneading"}}}};
  const std::string scene_file = flag_value(args, "--scene", "");
  if (!scene_file.empty()) {
    std::ifstream in(scene_file);
    if (!in) throw std::runtime_error("cannot read " + scene_file);
    o.scene = json::parse(in);
  }
  // The step alone: no analysis, no snapshots.
  o.scene["analysis"] = {{"mixing", false}};
  o.dp_mm = parse_list(flag_value(args, "--dp", "3,1.5,0.75"));
  o.steps = int_flag(args, "--steps", 20, 1, 1000000);
  o.repeats = int_flag(args, "--repeats", 3, 1, 1000);
  o.threads = threads_flag(args);
  if (o.steps < 1 || o.repeats < 1) throw std::invalid_argument("--steps and --repeats must be >= 1");
  return o;
}

}  // namespace

int bench_command(const Args& args) {
  if (has_flag(args, "--help")) {
    std::cerr << "usage: twinmix bench [--scene FILE] [--dp MM,MM,...] [--steps N] [--repeats R] "
                 "[--threads N] [--json]\n";
    return 0;
  }
  refuse_unknown_options(args, "twinmix bench",
                         {{"--scene", "--dp", "--steps", "--repeats", "--threads"}, {"--json"}});
  const BenchOptions o = parse_options(args);
  const bool as_json = has_flag(args, "--json");
  if (!as_json) {
    std::printf("%7s %9s %9s %7s %6s %9s %9s %12s %12s %12s %9s\n", "dp_mm", "fluid", "wall",
                "threads", "nbrs", "ms/step", "cpu ms", "fluid pst/s", "all pst/s", "pairs/s", "B/part");
  }
  for (double dp : o.dp_mm) {
    const json r = measure_in_child(o, dp);
    if (as_json) {
      std::cout << r.dump() << std::endl;
      continue;
    }
    std::printf("%7.3f %9zu %9zu %7d %6.1f %9.2f %9.2f %12.4g %12.4g %12.4g %9.0f\n", dp,
                r["fluid_particles"].get<std::size_t>(), r["wall_particles"].get<std::size_t>(),
                r["threads"].get<int>(), r["neighbours_per_particle"].get<double>(),
                1e3 * r["seconds_per_step_median"].get<double>(),
                1e3 * r["cpu_seconds_per_step_median"].get<double>(),
                r["fluid_particle_steps_per_s"].get<double>(), r["all_particle_steps_per_s"].get<double>(),
                r["pair_interactions_per_s"].get<double>(), r["peak_rss_bytes_per_particle"].get<double>());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace twinmix::app
