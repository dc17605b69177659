#include "orchestrator/trends/trends_data.h"

#include <cmath>
#include <set>

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

constexpr double kValueTolerance = 1e-9;

// The samples of a curve that hold a value, as (t, m).
std::vector<std::pair<double, double>> samples(const Curve& curve) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < curve.t_s.size() && i < curve.m.size(); ++i) {
    if (curve.m[i] && std::isfinite(*curve.m[i])) out.emplace_back(curve.t_s[i], *curve.m[i]);
  }
  return out;
}

bool same_value(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    return std::abs(a.get<double>() - b.get<double>()) <= kValueTolerance;
  }
  return a == b;
}

}  // namespace

double StudyData::wall_seconds() const {
  double sum = 0;
  for (const auto& run : runs) sum += run.wall_seconds.value_or(0);
  return sum;
}

StudyData load_study(const StoreReader& store, const std::string& name, const std::string& tier) {
  std::optional<std::string> latest;
  for (const auto& status : store.studies()) {  // ordered by submission: keep the last
    if (status.study.name == name && status.study.tier == tier) latest = status.study.study_id;
  }
  if (!latest) {
    StudyData none;
    none.name = name;
    return none;
  }
  return load_study_by_id(store, *latest, name);
}

StudyData load_study_by_id(const StoreReader& store, const std::string& study_id,
                           const std::string& name) {
  StudyData out;
  out.name = name;
  out.found = true;
  out.study_id = study_id;
  std::set<std::string> seen;
  for (const auto& record : store.study_runs(out.study_id)) {
    if (!seen.insert(record.run.run_id).second) continue;
    RunData run;
    run.run_id = record.run.run_id;
    run.status = record.run.status;
    run.scene = record.run.scene;
    run.diagnostics = record.run.diagnostics;
    run.error = record.run.error;
    run.wall_seconds = record.run.wall_seconds;
    if (record.run.particles_fluid || record.run.particles_wall) {
      run.particles = record.run.particles_fluid.value_or(0) + record.run.particles_wall.value_or(0);
    }
    for (const auto& [name, value] : store.metrics(run.run_id)) {
      if (name == "error_indicators.max_density_deviation") run.max_density_deviation = value;
      if (name == "error_indicators.max_particles_inside_solid") run.max_inside_solid = value;
    }
    const json length_m = run.diagnostics.value("mixing", json::object()).value("length_m", json());
    if (length_m.is_number()) run.mixing_length_mm = length_m.get<double>() * 1e3;
    run.curves = store.curves(run.run_id);
    run.figures = store.mixing_figures(run.run_id);
    out.runs.push_back(std::move(run));
  }
  return out;
}

json scene_value(const json& scene, const std::string& path) {
  const auto dot = path.find('.');
  if (dot == std::string::npos || !scene.is_object()) return nullptr;
  const auto group = scene.find(path.substr(0, dot));
  if (group == scene.end() || !group->is_object()) return nullptr;
  const auto value = group->find(path.substr(dot + 1));
  return value == group->end() ? json(nullptr) : *value;
}

const RunData* find_run(const StudyData& study, const std::string& path, const json& value) {
  for (const auto& run : study.runs) {
    if (same_value(scene_value(run.scene, path), value)) return &run;
  }
  return nullptr;
}

std::optional<double> initial_m(const Curve& curve) {
  const auto s = samples(curve);
  if (s.empty()) return std::nullopt;
  return s.front().second;
}

std::optional<double> final_m(const Curve& curve) {
  const auto s = samples(curve);
  if (s.empty()) return std::nullopt;
  return s.back().second;
}

std::optional<double> final_t_s(const Curve& curve) {
  const auto s = samples(curve);
  if (s.empty()) return std::nullopt;
  return s.back().first;
}

std::optional<double> mean_gain(const Curve& curve) {
  const auto s = samples(curve);
  if (s.size() < 2) return std::nullopt;
  double sum = 0;
  for (std::size_t i = 1; i < s.size(); ++i) sum += s[i].second - s.front().second;
  return sum / double(s.size() - 1);
}

std::optional<double> m_at(const Curve& curve, double t_s) {
  const auto s = samples(curve);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const auto [t0, m0] = s[i];
    const auto [t1, m1] = s[i + 1];
    if (t_s >= t0 && t_s <= t1) {
      return t1 > t0 ? m0 + (m1 - m0) * (t_s - t0) / (t1 - t0) : m0;
    }
  }
  if (!s.empty() && std::abs(s.back().first - t_s) <= kValueTolerance) return s.back().second;
  return std::nullopt;
}

std::optional<double> extrapolate_m(const Curve& curve, double t_s) {
  const auto s = samples(curve);
  if (s.size() < 4) return std::nullopt;
  const double half = s.back().first / 2;
  double n = 0, st = 0, sm = 0, stt = 0, stm = 0;
  for (const auto& [t, m] : s) {
    if (t < half) continue;
    n += 1;
    st += t;
    sm += m;
    stt += t * t;
    stm += t * m;
  }
  const double det = n * stt - st * st;
  if (n < 2 || det <= 0) return std::nullopt;
  const double slope = (n * stm - st * sm) / det;
  const double intercept = (sm - slope * st) / n;
  return intercept + slope * t_s;
}

std::optional<double> fitted_rate(const Curve& curve) {
  const auto s = samples(curve);
  if (s.size() < 3 || s.front().second >= 1) return std::nullopt;
  const double m0 = s.front().second, t0 = s.front().first;
  double sty = 0, stt = 0;
  int n = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const auto [t, m] = s[i];
    if (m > kRateCeiling) break;
    const double dt = t - t0;
    const double y = -std::log((1 - m) / (1 - m0));
    sty += dt * y, stt += dt * dt, ++n;
  }
  if (n < 2 || stt <= 0) return std::nullopt;
  return sty / stt;
}

std::optional<double> slope_between(const Curve& curve, double from_s, double to_s) {
  double n = 0, st = 0, sm = 0, stt = 0, stm = 0;
  for (const auto& [t, m] : samples(curve)) {
    if (t < from_s - kValueTolerance || t > to_s + kValueTolerance) continue;
    n += 1, st += t, sm += m, stt += t * t, stm += t * m;
  }
  const double det = n * stt - st * st;
  if (n < 2 || det <= 0) return std::nullopt;
  return (n * stm - st * sm) / det;
}

const Curve* curve_of(const RunData& run, Volume volume) {
  const auto it = run.curves.find(word(volume));
  return it == run.curves.end() ? nullptr : &it->second;
}

}  // namespace twinmix::orchestrator::trends
