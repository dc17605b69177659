#include <omp.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "app/commands.h"
#include "solver/validation/cases.h"

namespace twinmix::app {
namespace {

constexpr const char* kBothWallModels = "both";

}  // namespace

int validate_command(const Args& args) {
  const std::optional<validation::Case> flow =
      args.empty() ? std::nullopt : scene::parse_word(args[0], validation::kCases);
  if (!flow) {
    if (!args.empty()) std::cerr << "twinmix validate: unknown case '" << args[0] << "'\n";
    std::cerr << "usage: twinmix validate poiseuille|couette|taylor-couette|annulus|spin-up [--dp MM] "
                 "[--wall adami|monaghan|both] [--json] [--threads N] [--with JSON]\n";
    return 2;
  }
  refuse_unknown_options(args, "twinmix validate", {{"--dp", "--wall", "--threads", "--with"}, {"--json"}});
  const bool json = has_flag(args, "--json");
  // --wall: a wall model's word (scene::WallModel), or both of them.
  const std::string wall = flag_value(args, "--wall", scene::word(scene::WallModel::Adami2012));
  const std::optional<scene::WallModel> one = scene::parse_word(wall, scene::kWallModels);
  if (!one && wall != kBothWallModels) {
    throw std::invalid_argument("--wall must be adami, monaghan or both");
  }
  // --with: a merge patch of the case's scene, e.g. '{"wall": {"background_pressure_over_b": 0.0679}}'.
  const nlohmann::json with = has_flag(args, "--with")
                                  ? nlohmann::json::parse(flag_value(args, "--with", "{}"))
                                  : nlohmann::json::object();
  if (!with.is_object()) throw std::invalid_argument("--with must be a JSON object (a merge patch of the scene)");
  const int threads = threads_flag(args);
  if (threads > 0) omp_set_num_threads(threads);
  std::vector<double> ladder = validation::default_ladder(*flow);
  if (has_flag(args, "--dp")) ladder = {number_flag(args, "--dp", 0, 1e-4, 100)};
  const std::vector<scene::WallModel> models =
      one ? std::vector<scene::WallModel>{*one}
          : std::vector<scene::WallModel>(std::begin(scene::kWallModels), std::end(scene::kWallModels));

  if (!json) {
    std::printf("%-15s %-9s %9s %9s %7s %9s %9s %10s %10s %7s\n", "case", "wall", "dp_mm", "particles",
                "steps", "wall_s", "cpu_s", "L2", "Linf", "inside");
  }
  for (const auto& model : models) {
    for (double dp : ladder) {
      const validation::CaseResult r = validation::run_case(*flow, dp, model, with);
      if (json) {
        std::cout << r.to_json().dump() << std::endl;
      } else {
        std::printf("%-15s %-9s %9.5f %9zu %7zu %9.2f %9.2f %9.3f%% %9.3f%% %7zu\n", scene::word(r.flow).c_str(),
                    scene::word(r.wall_model).c_str(), r.dp_mm, r.fluid_particles + r.wall_particles, r.steps,
                    r.wall_seconds, r.cpu_seconds, 100 * r.l2_error, 100 * r.linf_error, r.most_inside_walls);
        if (r.beyond_bound_at_s) {
          std::printf("  unstable by `twinmix run`'s bound from t = %.3f s: fluid up to %.2f dp inside a wall; the errors are of a run that would have stopped\n",
                      *r.beyond_bound_at_s, r.deepest_inside_dp);
        } else if (r.most_inside_walls > 0) {
          std::printf("  fluid inside a wall: up to %.2f dp deep, within `twinmix run`'s bound\n", r.deepest_inside_dp);
        }
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace twinmix::app
