// What a run measures besides the SPH state: the mixing measure, FTLE, flow sections, fill
// profile, snapshots. The run loop (solver/run/run.cpp) calls every analysis the scene asks for
// at t = 0 and at every output time; a scene that asks for none pays nothing.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/analysis/error_indicators.h"
#include "solver/io/run_result.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"

namespace twinmix::analysis {

class Analysis {
 public:
  virtual ~Analysis() = default;
  // Called at t = 0 and at every output time (multiples of time.output_every_s, and the end).
  virtual void at_output(const sph::Simulation& sim) = 0;
  // Adds this analysis' results to the run's result (its curves, or its entry of diagnostics)
  // and writes its files into out_dir
  // (may be empty: then no files are written).
  virtual void finish(const sph::Simulation& sim, io::RunResult& result,
                      const std::string& out_dir) = 0;
  // Everything at_output() has accumulated, exactly (doubles round-trip through the checkpoint's
  // CBOR), and its inverse: restore() on an analysis constructed for the resumed simulation makes
  // it continue as if the run had never stopped.
  virtual nlohmann::json state() const = 0;
  virtual void restore(const nlohmann::json& state) = 0;
};

// The analyses the scene's analysis group asks for, constructed at t = 0 (colours are assigned
// then). The mixing curves go to RunResult::curves.
// out_dir: where analyses that write during the run (snapshots) put their files; when empty they
// keep their data in memory until finish(). The error indicators are always included.
// exact_depth: the geometry's exact depth behind the walls, which confirms the error indicators'
// count of particles inside a solid (error_indicators.h).
std::vector<std::unique_ptr<Analysis>> make_analyses(const scene::Scene& scene,
                                                      const sph::Simulation& sim,
                                                      const std::string& out_dir = {},
                                                      const ExactDepth& exact_depth = {});

}  // namespace twinmix::analysis
