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
#include "solver/io/checkpoint.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"

namespace twinmix::run {

using Analyses = std::vector<std::unique_ptr<analysis::Analysis>>;

class RunCheckpoints {
 public:
  // path: the checkpoint file ("" = none); every_wall_s: seconds between writes (0 = none).
  RunCheckpoints(std::string path, double every_wall_s, const scene::Scene& scene);

  // Looks for a checkpoint at path of this resolved scene written by this build, before anything
  // of the run is done, and keeps it for resume(). Returns what the run recorded before t = 0
  // (its settled start, set_before_t0), so that a resumed run does not compute it again. A
  // checkpoint that cannot be used (another scene or build, unreadable) is named in warnings and
  // the run starts from t = 0.
  std::optional<nlohmann::json> find(std::vector<std::string>& warnings);

  // Restores the simulation and the analyses from the checkpoint find() kept, and returns the
  // index of the next output time; nullopt (and a warning) when there is none or it does not fit.
  std::optional<std::size_t> resume(sph::Simulation& sim, Analyses& analyses,
                                    std::vector<std::string>& warnings);

  // What the run did before t = 0, written into every checkpoint.
  void set_before_t0(nlohmann::json before) { before_t0_ = std::move(before); }

  // Writes a checkpoint when every_wall_s has passed since the start or the last write. A write
  // that fails (disk full) is named in warnings; the run goes on.
  void maybe_write(const sph::Simulation& sim, const Analyses& analyses, std::size_t next_output,
                   std::vector<std::string>& warnings);

  // {"every_wall_s", "written", "resumed_from": {"t_s", "step", "written_at"} or null}; a run
  // that took its settled start from the checkpoint says so in resumed_from.settled_start.
  nlohmann::json to_json() const;

 private:
  std::string path_;
  double every_wall_s_;
  nlohmann::json scene_;  // the resolved scene: a checkpoint of another scene is not resumed
  nlohmann::json build_;  // code version and build: another build may round differently
  std::chrono::steady_clock::time_point last_write_;
  std::size_t written_ = 0;
  nlohmann::json resumed_from_;
  nlohmann::json before_t0_ = nlohmann::json::object();
  std::optional<io::Checkpoint> found_;
};

}  // namespace twinmix::run
