#include "solver/run/run.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>

#include "solver/analysis/analysis.h"
#include "solver/geometry/extruder.h"
#include "solver/io/checkpoint.h"
#include "solver/run/checkpoints.h"
#include "solver/run/provenance.h"
#include "solver/run/stability.h"
#include "solver/sph/simulation.h"
#include "solver/validation/flow_geometry.h"

namespace twinmix::run {
namespace {

using nlohmann::json;

// Stability is checked at every output and, between outputs, every this many steps: the check
// is one pass over the fluid, about 1 % of a step.
constexpr std::size_t kStabilityCheckEverySteps = 50;

// The settled start's damping time (resolution.settle_s, docs/physics.md): about sqrt(H / g),
// the time gravity waves take over a pool of the paper's depths (H = 12.75-40 mm: 0.036-0.064 s),
// so that its sloshing is damped near critically and gone within a second.
constexpr double kSettleDamping_s = 0.05;

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp + " (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

scene::Resolution validate_scene(const json& user) {
  scene::Resolution r = scene::resolve(user);
  if (!r.ok() || !scene::is_extruder(r.scene.geometry.element)) return r;
  for (auto& e : geometry::check_extruder(r.scene)) r.errors.push_back(std::move(e));
  return r;
}

sph::Setup build_setup(const scene::Scene& scene, const geometry::StartOptions& start) {
  if (scene.geometry.element == scene::Element::Channel) return validation::build_channel(scene);
  if (scene.geometry.element == scene::Element::Annulus) return validation::build_annulus(scene);
  return geometry::build_extruder(scene, start);
}

RunResult run_scene(const scene::Scene& scene, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunResult result;
  result.scene = scene.resolved;
  result.started_at = utc_now();
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  const std::string checkpoint_path =
      options.out_dir.empty() ? "" : options.out_dir + "/" + io::kCheckpointFile;
  try {
    geometry::StartOptions start;
    if (!options.packing_cache_dir.empty()) start.packing_cache_dir = options.packing_cache_dir;
    sph::Setup setup = build_setup(scene, start);
    result.warnings = setup.warnings;
    sph::Simulation sim(scene, std::move(setup));
    result.particles = ParticleCounts{std::int64_t(sim.particles().n_fluid),
                                      std::int64_t(sim.particles().n_wall())};
    result.constants = SolverConstants{sim.constants().h_m, sim.constants().c_m_s,
                                       sim.constants().max_speed_m_s, sim.constants().viscosity.xi};
    // The exact geometry decides what the wall particles flag as inside a solid (extruders).
    std::optional<geometry::ExtruderGeometry> extruder;
    ExactDepth exact_depth;
    if (scene::is_extruder(scene.geometry.element)) {
      extruder.emplace(scene);
      exact_depth = [&extruder](const Eigen::Vector3d& p, double t_s) {
        return -extruder->signed_distance(p, t_s);
      };
    }
    // The settled start (docs/physics.md): before the analyses, so that they start from it; a
    // particle it took into a solid stops the run at t = 0. A run resumed from a checkpoint takes
    // its record from the checkpoint instead of settling again.
    std::optional<Instability> instability;
    RunCheckpoints checkpoints(checkpoint_path, options.checkpoint_every_s, scene);
    const std::optional<nlohmann::json> before_t0 = checkpoints.find(result.warnings);
    const bool settles = sim.setup().free_surface && scene.resolution.settle_s > 0;
    auto settle = [&] {
      try {
        const std::size_t steps = sim.settle(scene.resolution.settle_s, kSettleDamping_s);
        result.diagnostics["settled_start"] = {{"settle_s", scene.resolution.settle_s},
                                               {"damping_s", kSettleDamping_s},
                                               {"steps", steps}};
        instability = check_stability(sim, scene.stability, exact_depth);
      } catch (const sph::ParticlesCrowded& e) {
        instability = crowded(sim, e);
      } catch (const sph::ParticlesSpreadTooFar& e) {
        instability = spread_too_far(sim, e.what());
      }
      if (instability) instability->what += " (in the settled start, before t = 0)";
      if (result.diagnostics.contains("settled_start")) {
        checkpoints.set_before_t0({{"settled_start", result.diagnostics["settled_start"]}});
      }
    };
    const bool settled_before = settles && before_t0 && before_t0->contains("settled_start");
    if (settles && !settled_before) settle();
    if (settled_before) result.diagnostics["settled_start"] = before_t0->at("settled_start");
    auto analyses = analysis::make_analyses(scene, sim, options.out_dir, exact_depth);
    std::size_t next_output = 1;
    if (auto resumed = checkpoints.resume(sim, analyses, result.warnings)) {
      next_output = *resumed;
    } else {
      if (settled_before) {  // the checkpoint did not fit after all: settle, then start the analyses
        result.diagnostics.erase("settled_start");
        settle();
        analyses = analysis::make_analyses(scene, sim, options.out_dir, exact_depth);
      }
      for (auto& a : analyses) a->at_output(sim);
    }

    const double end_s = scene.time.end_s, every_s = scene.time.output_every_s;
    const double t_begin_s = sim.time();

    while (!instability && sim.time() < end_s) {
      const double t_output = std::min(next_output * every_s, end_s);
      try {
        sim.step(t_output);
      } catch (const sph::ParticlesCrowded& e) {
        instability = crowded(sim, e);
        break;
      } catch (const sph::ParticlesSpreadTooFar& e) {
        instability = spread_too_far(sim, e.what());
        break;
      }
      const bool at_output = sim.time() >= t_output;
      if (at_output || sim.steps() % kStabilityCheckEverySteps == 0) {
        instability = check_stability(sim, scene.stability, exact_depth);
        if (instability) break;
      }
      if (at_output) {
        for (auto& a : analyses) a->at_output(sim);
        ++next_output;
        if (options.on_progress) {
          const double wall = elapsed(), done = sim.time() - t_begin_s;
          const double eta = done > 0 ? wall * (end_s - sim.time()) / done : 0;
          options.on_progress({sim.time(), end_s, sim.steps(), wall, eta});
        }
      }
      checkpoints.maybe_write(sim, analyses, next_output, result.warnings);
    }
    for (auto& a : analyses) a->finish(sim, result, options.out_dir);
    result.status = instability ? result::Status::Unstable : result::Status::Completed;
    if (instability) {
      result.instability = instability->to_json();
      result.error = "unstable at t = " + std::to_string(instability->t_s) + " s, step " +
                     std::to_string(instability->step) + ", particle " +
                     std::to_string(instability->particle) + ": " + instability->what;
    }
    result.steps = std::int64_t(sim.steps());
    result.time_s = sim.time();
    result.checkpoints = checkpoints.to_json();
  } catch (const std::exception& e) {
    result.status = result::Status::Failed;
    result.error = e.what();
  }
  result.wall_seconds = elapsed();
  result.finished_at = utc_now();
  result.provenance = process_provenance();
  result.provenance["started_at"] = result.started_at;
  result.provenance["finished_at"] = result.finished_at;
  result.provenance["wall_seconds"] = *result.wall_seconds;
  result.provenance["command"] = options.command;
  if (!options.out_dir.empty()) {
    write_atomically(options.out_dir + "/result.json", nlohmann::json(result).dump(1));
    // A finished run needs no checkpoint; a failed one keeps it, so that a retry resumes.
    if (result.status != result::Status::Failed) std::filesystem::remove(checkpoint_path);
  }
  return result;
}

}  // namespace twinmix::run
