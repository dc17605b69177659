#include "orchestrator/report/study_report.h"

#include <cstdio>
#include <set>
#include <sstream>

#include "orchestrator/store/volume.h"

namespace twinmix::orchestrator {
namespace {

constexpr int kBarWidth = 24;
constexpr std::size_t kShortId = 16;

std::string fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string general(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string describe_parameters(const nlohmann::json& parameters) {
  std::string out;
  for (const auto& [name, value] : parameters.items()) {
    out += (out.empty() ? "" : " ") + name + "=" +
           (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return out;
}

std::string progress_bar(double fraction, int width) {
  fraction = std::min(1.0, std::max(0.0, fraction));
  const int filled = int(fraction * width + 0.5);
  return "[" + std::string(std::size_t(filled), '#') +
         std::string(std::size_t(width - filled), '.') + "]";
}

std::string run_progress_line(const StudyRunRecord& row) {
  const RunRecord& r = row.run;
  const double fraction =
      is_finished(r.status) && r.status != RunStatus::Cancelled && r.status != RunStatus::Failed
          ? 1.0
          : r.progress;
  std::string line = pad(std::to_string(row.point), 4) + r.run_id.substr(0, kShortId) + " " +
                     progress_bar(fraction, kBarWidth) + " " +
                     pad(fixed(100 * fraction, 0) + "%", 5) + pad(to_string(r.status), 10);
  if (r.status == RunStatus::Running && r.sim_time_s && r.end_time_s) {
    line += "t " + general(*r.sim_time_s) + "/" + general(*r.end_time_s) + " s";
    if (r.eta_s) line += ", eta " + fixed(*r.eta_s, 0) + " s";
    line += "  ";
  } else if (r.wall_seconds) {
    line += fixed(*r.wall_seconds, 1) + " s  ";
  }
  if (r.attempt > 1) line += "(attempt " + std::to_string(r.attempt) + ") ";
  return line + describe_parameters(row.parameters);
}

std::string dry_run_table(const ExpandedStudy& study, const std::vector<CostEstimate>& costs,
                          const std::map<std::string, RunStatus>& stored) {
  std::ostringstream out;
  out << "study " << study.name << " (" << study.study_id << ")"
      << (study.tier.empty() ? "" : ", tier " + study.tier) << ": " << study.points.size()
      << " points\n";
  out << pad("point", 6) << pad("run id", kShortId + 2) << pad("particles", 11) << pad("steps", 10)
      << pad("est. core-s", 13) << pad("stored", 11) << "parameters\n";
  double total = 0, to_run = 0;
  std::set<std::string> counted;
  for (std::size_t i = 0; i < study.points.size(); ++i) {
    const StudyPoint& p = study.points[i];
    const CostEstimate& c = costs[i];
    const auto it = stored.find(p.run_id);
    const std::string state = it == stored.end() ? "new" : to_string(it->second);
    out << pad(std::to_string(p.index), 6) << pad(p.run_id.substr(0, kShortId), kShortId + 2);
    if (c.error.empty()) {
      out << pad(std::to_string(c.particles_fluid + c.particles_wall), 11)
          << pad(fixed(c.steps, 0), 10) << pad(general(c.core_seconds), 13);
    } else {
      out << pad("?", 11) << pad("?", 10) << pad("?", 13);
    }
    out << pad(state, 11) << describe_parameters(p.parameters) << "\n";
    if (!c.error.empty()) out << "      (no estimate: " << c.error << ")\n";
    if (!counted.insert(p.run_id).second) continue;
    total += c.core_seconds;
    const bool has_result = it != stored.end() && (it->second == RunStatus::Completed ||
                                                   it->second == RunStatus::Unstable);
    if (!has_result) to_run += c.core_seconds;
  }
  out << "estimated cost: " << general(total) << " core-s in all, " << general(to_run)
      << " core-s still to run (measured model, docs/performance.md: steps x (fluid x "
      << kAdamiStepCost.per_fluid_particle_s << " + wall x " << kAdamiStepCost.per_wall_particle_s
      << ", single-layer walls: fluid x " << kSingleLayerStepCost.per_fluid_particle_s << " + wall x "
      << kSingleLayerStepCost.per_wall_particle_s << ") s x " << kRunOverBenchStepCost << " + setup)\n";
  return out.str();
}

std::string summary_table(const StoreReader& store, const StudyRecord& study) {
  std::ostringstream out;
  out << pad("point", 6) << pad("run id", kShortId + 2) << pad("status", 11) << pad("tries", 6)
      << pad("wall s", 9) << pad("<M> one", 9) << pad("<M> two", 9) << pad("t(0.8) one", 11)
      << "parameters\n";
  StatusCounts counts;
  for (const auto& row : store.study_runs(study.study_id)) {
    const RunRecord& r = row.run;
    const auto figures = store.mixing_figures(r.run_id);
    auto figure = [&](Volume volume, auto field) {
      const auto it = figures.find(word(volume));
      if (it == figures.end() || !(it->second.*field)) return std::string("-");
      return fixed(*(it->second.*field), 3);
    };
    out << pad(std::to_string(row.point), 6) << pad(r.run_id.substr(0, kShortId), kShortId + 2)
        << pad(to_string(r.status), 11) << pad(std::to_string(r.attempt), 6)
        << pad(r.wall_seconds ? fixed(*r.wall_seconds, 1) : "-", 9)
        << pad(figure(Volume::One, &MixingFigures::final_m), 9)
        << pad(figure(Volume::Two, &MixingFigures::final_m), 9)
        << pad(figure(Volume::One, &MixingFigures::t_m08_s), 11) << describe_parameters(row.parameters)
        << "\n";
    if (!r.error.empty() && r.status != RunStatus::Completed) out << "      " << r.error << "\n";
  }
  if (const auto status = store.study_status(study.study_id)) counts = status->counts;
  out << counts.total() << " runs: " << counts.completed << " completed, " << counts.unstable
      << " unstable, " << counts.failed << " failed, " << counts.cancelled << " cancelled";
  if (!counts.settled()) {
    out << ", " << counts.queued << " queued, " << counts.running << " running";
  }
  out << "\n";
  return out.str();
}

}  // namespace twinmix::orchestrator
