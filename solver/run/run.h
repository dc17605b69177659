// One run of a scene: validate, build the particles, step to the end time with the analyses the
// scene asks for, and report. `twinmix run` is a thin wrapper around run_scene().
#pragma once

#include "solver/run/result.h"

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/geometry/extruder_particles.h"
#include "solver/scene/scene.h"
#include "solver/sph/setup.h"

namespace twinmix::run {

// Resolves the scene against the declarations and then checks what only the geometry knows
// (periodicity, radii). The single entry point for validating a scene.
scene::Resolution validate_scene(const nlohmann::json& user);

// Builds the particles of a resolved scene (extruder or validation geometry), an extruder's packed
// start as `start` says (geometry/extruder_particles.h).
sph::Setup build_setup(const scene::Scene& scene, const geometry::StartOptions& start = {});

struct Progress {
  double t_s = 0;
  double end_s = 0;
  std::size_t step = 0;
  double wall_s = 0;
  double eta_s = 0;
};

struct Options {
  std::string out_dir;  // where result.json and the files of the analyses go; "" = nowhere
  std::function<void(const Progress&)> on_progress;  // called at every output time
  std::string command;  // the command line, recorded in the provenance
  // Wall seconds between checkpoints (out_dir/checkpoint.h5); 0 = write none. A valid checkpoint
  // found in out_dir (same resolved scene, same build) is resumed whatever this is.
  double checkpoint_every_s = 0;
  // Where packed starts are cached (geometry/packing_cache.h); "" = TWINMIX_PACKING_CACHE, or
  // packed every time when that is unset too.
  std::string packing_cache_dir;
};



// Runs the scene to its end time and returns its result (solver/run/result.h), which it also
// writes to options.out_dir/result.json. A run that fails is a result with status failed and
// the reason, never an exception.
RunResult run_scene(const scene::Scene& scene, const Options& options);

}  // namespace twinmix::run
