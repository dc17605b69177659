#include "solver/run/checkpoints.h"

#include <filesystem>

#include "solver/io/checkpoint.h"
#include "solver/run/provenance.h"

namespace twinmix::run {
namespace {

using nlohmann::json;

// What decides the bits of a result besides the scene: the code and how it was compiled (the
// thread count does not, docs/performance.md).
json build_identity() {
  const json p = process_provenance();
  json out;
  for (const char* key : {"git_commit", "git_dirty", "build_type", "build_flags", "compiler",
                          "model_version", "versions"}) {
    out[key] = p.at(key);
  }
  return out;
}

}  // namespace

RunCheckpoints::RunCheckpoints(std::string path, double every_wall_s, const scene::Scene& scene)
    : path_(std::move(path)),
      every_wall_s_(every_wall_s),
      scene_(scene.resolved),
      build_(build_identity()),
      last_write_(std::chrono::steady_clock::now()) {}

std::optional<nlohmann::json> RunCheckpoints::find(std::vector<std::string>& warnings) {
  found_.reset();
  if (path_.empty() || !std::filesystem::exists(path_)) return std::nullopt;
  auto ignored = [&](const std::string& why) {
    warnings.push_back("checkpoint " + path_ + " " + why + ": ignored, started at t = 0");
    return std::nullopt;
  };
  try {
    io::Checkpoint c = io::read_checkpoint(path_);
    if (c.state.at("scene") != scene_) return ignored("is of another scene");
    if (c.state.at("build") != build_) {
      return ignored("was written by another build (" +
                     c.state.at("build").at("git_commit").get<std::string>() + ")");
    }
    json before = c.state.value("before_t0", json::object());
    found_ = std::move(c);
    return before;
  } catch (const std::exception& e) {
    return ignored(std::string("cannot be used (") + e.what() + ")");
  }
}

std::optional<std::size_t> RunCheckpoints::resume(sph::Simulation& sim, Analyses& analyses,
                                                  std::vector<std::string>& warnings) {
  if (!found_) return std::nullopt;
  io::Checkpoint c = std::move(*found_);
  found_.reset();
  auto ignored = [&](const std::string& why) {
    warnings.push_back("checkpoint " + path_ + " " + why + ": ignored, started at t = 0");
    return std::nullopt;
  };
  try {
    if (c.state.at("analyses").size() != analyses.size()) return ignored("has other analyses");
    // Checks every array's length before it changes anything.
    sim.restore(std::move(c.particles), c.state.at("time_s").get<double>(),
                c.state.at("steps").get<std::size_t>(), c.state.at("last_dt_s").get<double>());
  } catch (const std::exception& e) {
    return ignored(std::string("cannot be used (") + e.what() + ")");
  }
  try {
    for (std::size_t k = 0; k < analyses.size(); ++k) {
      analyses[k]->restore(c.state.at("analyses").at(k));
    }
  } catch (const std::exception& e) {
    // The run is half restored and cannot go on; without the checkpoint a retry starts afresh.
    std::filesystem::remove(path_);
    throw std::runtime_error(std::string("cannot resume the analyses from checkpoint ") + path_ +
                             " (" + e.what() + "); it was removed");
  }
  resumed_from_ = {
      {"t_s", sim.time()}, {"step", sim.steps()}, {"written_at", c.state.at("written_at")}};
  before_t0_ = c.state.value("before_t0", json::object());
  if (before_t0_.contains("settled_start")) resumed_from_["settled_start"] = "restored";
  return c.state.at("next_output").get<std::size_t>();
}

void RunCheckpoints::maybe_write(const sph::Simulation& sim, const Analyses& analyses,
                                 std::size_t next_output, std::vector<std::string>& warnings) {
  if (path_.empty() || every_wall_s_ <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_write_).count() < every_wall_s_) return;
  json state = {{"scene", scene_},          {"build", build_},
                {"time_s", sim.time()},     {"steps", sim.steps()},
                {"last_dt_s", sim.last_dt()}, {"next_output", next_output},
                {"written_at", utc_now()},  {"before_t0", before_t0_},
                {"analyses", json::array()}};
  for (const auto& a : analyses) state["analyses"].push_back(a->state());
  try {
    io::write_checkpoint(path_, sim.particles(), state);
    ++written_;
  } catch (const std::exception& e) {
    warnings.push_back("checkpoint at t = " + std::to_string(sim.time()) + " s not written: " +
                       e.what());
  }
  last_write_ = std::chrono::steady_clock::now();
}

json RunCheckpoints::to_json() const {
  return {{"every_wall_s", every_wall_s_}, {"written", written_}, {"resumed_from", resumed_from_}};
}

}  // namespace twinmix::run
