// The checkpoints of one run (docs/reliability.md, "Checkpoints"): a wall-clock interval between
// writes, and the resume from a checkpoint left by a run that was killed. A resumed run ends bit
// for bit as a run that was never interrupted.
#pragma once

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"

namespace twinmix::run {

using Analyses = std::vector<std::unique_ptr<analysis::Analysis>>;

class RunCheckpoints {
 public:
  // path: the checkpoint file ("" = none); every_wall_s: seconds between writes (0 = none).
  RunCheckpoints(std::string path, double every_wall_s, const scene::Scene& scene);

  // When path holds a checkpoint of this resolved scene written by this build, restores the
  // simulation and the analyses from it and returns the index of the next output time. A
  // checkpoint that cannot be used (another scene or build, unreadable) is named in warnings and
  // the run starts from t = 0.
  std::optional<std::size_t> resume(sph::Simulation& sim, Analyses& analyses,
                                    std::vector<std::string>& warnings);

  // Writes a checkpoint when every_wall_s has passed since the start or the last write. A write
  // that fails (disk full) is named in warnings; the run goes on.
  void maybe_write(const sph::Simulation& sim, const Analyses& analyses, std::size_t next_output,
                   std::vector<std::string>& warnings);

  // {"every_wall_s", "written", "resumed_from": {"t_s", "step", "written_at"} or null}
  nlohmann::json to_json() const;

 private:
  std::string path_;
  double every_wall_s_;
  nlohmann::json scene_;  // the resolved scene: a checkpoint of another scene is not resumed
  nlohmann::json build_;  // code version and build: another build may round differently
  std::chrono::steady_clock::time_point last_write_;
  std::size_t written_ = 0;
  nlohmann::json resumed_from_;
};

}  // namespace twinmix::run
