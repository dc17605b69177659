#include <omp.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "solver/validation/cases.h"

namespace twinmix::app {

int validate_command(const Args& args) {
  if (args.empty() || !validation::is_case(args[0])) {
    if (!args.empty()) std::cerr << "twinmix validate: unknown case '" << args[0] << "'\n";
    std::cerr << "usage: twinmix validate poiseuille|couette|taylor-couette|annulus [--dp MM] "
                 "[--wall adami|monaghan|both] [--json] [--threads N]\n";
    return 2;
  }
  const std::string name = args[0];
  const bool json = has_flag(args, "--json");
  const std::string wall = flag_value(args, "--wall", "adami");
  if (wall != "adami" && wall != "monaghan" && wall != "both") {
    throw std::invalid_argument("--wall must be adami, monaghan or both");
  }
  const int threads = threads_flag(args);
  if (threads > 0) omp_set_num_threads(threads);
  std::vector<double> ladder = validation::default_ladder(name);
  if (has_flag(args, "--dp")) ladder = {number_flag(args, "--dp", 0, 1e-4, 100)};
  const std::vector<std::string> models =
      wall == "both" ? std::vector<std::string>{"adami", "monaghan"} : std::vector<std::string>{wall};

  if (!json) {
    std::printf("%-15s %-9s %9s %9s %7s %9s %9s %10s %10s\n", "case", "wall", "dp_mm", "particles",
                "steps", "wall_s", "cpu_s", "L2", "Linf");
  }
  for (const auto& model : models) {
    for (double dp : ladder) {
      const validation::CaseResult r = validation::run_case(name, dp, model);
      if (json) {
        std::cout << r.to_json().dump() << std::endl;
      } else {
        std::printf("%-15s %-9s %9.5f %9zu %7zu %9.2f %9.2f %9.3f%% %9.3f%%\n", r.name.c_str(),
                    r.wall_model.c_str(), r.dp_mm, r.fluid_particles + r.wall_particles, r.steps,
                    r.wall_seconds, r.cpu_seconds, 100 * r.l2_error, 100 * r.linf_error);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace twinmix::app
