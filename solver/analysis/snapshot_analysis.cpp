#include "solver/analysis/snapshot_analysis.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "solver/analysis/fluid_set.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

// A snapshot is due at an output within this fraction of output_every_s before its time.
constexpr double kDueTolerance = 1e-6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The core state of a snapshot, without the per-kind work arrays.
sph::Particles snapshot_state(const sph::Particles& ps) {
  sph::Particles s;
  s.x = ps.x, s.y = ps.y, s.z = ps.z, s.vx = ps.vx, s.vy = ps.vy, s.vz = ps.vz;
  s.rho = ps.rho, s.p = ps.p, s.id = ps.id;
  s.n_fluid = ps.n_fluid;
  return s;
}

// A per-identity fluid value spread over all particles (walls get `wall_value`).
io::Field by_particle(std::string name, const sph::Particles& ps,
                      const std::vector<std::uint32_t>& slot, const std::vector<double>& by_id,
                      double wall_value) {
  io::Field f{std::move(name), 1, std::vector<double>(ps.size(), wall_value)};
  for (std::size_t i = 0; i < ps.n_fluid; ++i) f.values[i] = by_id[slot[i]];
  return f;
}

}  // namespace

SnapshotAnalysis::SnapshotAnalysis(const scene::Scene& scene, const sph::Simulation& sim,
                                   std::string out_dir, const MixingAnalysis* mixing,
                                   const FtleAnalysis* ftle)
    : times_s_(scene.analysis.value("snapshot_times_s", std::vector<double>{})),
      tolerance_s_(kDueTolerance * scene.time.output_every_s),
      out_dir_(std::move(out_dir)),
      mixing_(mixing),
      ftle_(ftle),
      volumes_(mark_tracked_volumes(sim.particles())) {
  std::sort(times_s_.begin(), times_s_.end());
}

std::vector<io::Field> SnapshotAnalysis::extra_fields(const sph::Particles& ps) const {
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  std::vector<io::Field> fields;
  const std::vector<double> one(volumes_.one.begin(), volumes_.one.end());
  const std::vector<double> two(volumes_.two.begin(), volumes_.two.end());
  fields.push_back(by_particle("volume_one", ps, slot, one, 0));
  fields.push_back(by_particle("volume_two", ps, slot, two, 0));
  if (mixing_ && !mixing_->local_one().empty()) {
    fields.push_back(by_particle("mixing_volume_one", ps, slot, mixing_->local_one(), kNaN));
    fields.push_back(by_particle("mixing_volume_two", ps, slot, mixing_->local_two(), kNaN));
  }
  if (ftle_) {
    const std::vector<double> none(ps.n_fluid, kNaN);
    const bool has = ftle_->has_field();
    fields.push_back(by_particle("ftle", ps, slot, has ? ftle_->field().sigma : none, kNaN));
    fields.push_back(
        by_particle("ftle_eq11", ps, slot, has ? ftle_->field().sigma_eq11 : none, kNaN));
    fields[fields.size() - 2].unit = fields.back().unit = "1/s";
  }
  return fields;
}

void SnapshotAnalysis::write(double t_s, const sph::Particles& ps,
                             const std::vector<io::Field>& fields, const std::string& out_dir) {
  if (!series_) series_ = std::make_unique<io::SnapshotSeries>(out_dir + "/" + kDirectory, kSeries);
  const std::string path = series_->add(t_s, ps, fields);
  written_.push_back(
      {{"t_s", t_s},
       {"file", std::string(kDirectory) + "/" + std::filesystem::path(path).filename().string()}});
}

void SnapshotAnalysis::at_output(const sph::Simulation& sim) {
  bool due = false;
  while (next_ < times_s_.size() && times_s_[next_] <= sim.time() + tolerance_s_)
    ++next_, due = true;
  if (!due) return;
  const sph::Particles& ps = sim.particles();
  if (!out_dir_.empty()) {
    write(sim.time(), ps, extra_fields(ps), out_dir_);
  } else {
    pending_.push_back({sim.time(), snapshot_state(ps), extra_fields(ps)});
  }
}

void SnapshotAnalysis::finish(const sph::Simulation&, io::RunResult& result,
                              const std::string& out_dir) {
  if (out_dir_.empty() && !out_dir.empty()) {
    for (const Pending& p : pending_) write(p.t_s, p.particles, p.fields, out_dir);
  }
  pending_.clear();
  nlohmann::json info = {{"requested_t_s", times_s_}, {"written", written_}};
  if (series_) {
    info["xdmf"] = std::string(kDirectory) + "/" +
                   std::filesystem::path(series_->xdmf_path()).filename().string();
  }
  result.diagnostics["snapshots"] = info;
}

nlohmann::json SnapshotAnalysis::state() const {
  if (!pending_.empty()) {
    throw std::logic_error("snapshots kept in memory (no output directory) cannot be checkpointed");
  }
  return {{"next", next_},
          {"written", written_},
          {"series", series_ ? series_->index() : nlohmann::json()}};
}

void SnapshotAnalysis::restore(const nlohmann::json& s) {
  s.at("next").get_to(next_);
  written_ = s.at("written");
  series_.reset();
  if (!s.at("series").is_null()) {
    series_ = std::make_unique<io::SnapshotSeries>(out_dir_ + "/" + kDirectory, kSeries);
    series_->restore_index(s.at("series"));
  }
}

}  // namespace twinmix::analysis
