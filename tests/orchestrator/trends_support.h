// What the trend checker's tests share: <M>(t) curves made by hand, completed runs built from
// them, and a study of studies/ submitted to a store and completed with such runs.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "orchestrator/store/store.h"
#include "orchestrator/study/study.h"
#include "orchestrator/trends/trends.h"
#include "orchestrator/trends/trends_data.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator::trends_testing {

using nlohmann::json;

inline const std::filesystem::path kStudies = std::filesystem::path(TWINMIX_SOURCE_DIR) / "studies";

inline ExpandedStudy expand_file(const std::string& name, const std::string& tier) {
  return expand_study_text(testing::read_text(kStudies / (name + ".json")), tier);
}

using Shape = std::function<double(double t_s)>;

// <M>(t) = m0 + (m1 - m0) t / t_end.
inline Shape ramp(double m0, double m1, double t_end) {
  return [=](double t) { return m0 + (m1 - m0) * t / t_end; };
}
// <M>(t) = 1 - (1 - m0) exp(-k t): the exponential approach whose fitted rate is k.
inline Shape approach(double m0, double k_1_s) {
  return [=](double t) { return 1 - (1 - m0) * std::exp(-k_1_s * t); };
}

inline std::vector<std::optional<double>> sampled(const Shape& shape, double t_end,
                                           std::vector<double>& t) {
  t.clear();
  std::vector<std::optional<double>> m;
  for (double s = 0; s <= t_end + 1e-9; s += 0.5) {
    t.push_back(s);
    m.push_back(shape(s));
  }
  return m;
}

// A completed run: both volumes' curves, diagnostics, the paper's L unless told, and its density.
inline RunResult result(const Shape& one, const Shape& two, double t_end,
                 json diagnostics = json::object(), double length_mm = 2.25,
                 double density_deviation = 0.005) {
  RunResult r;
  r.status = run::result::Status::Completed;
  r.curves.volume_one = sampled(one, t_end, r.curves.t_s);
  r.curves.volume_two = sampled(two, t_end, r.curves.t_s);
  r.diagnostics = std::move(diagnostics);
  r.diagnostics["mixing"]["length_m"] = length_mm * 1e-3;
  r.error_indicators = {{"max_density_deviation", density_deviation},
                        {"max_particles_inside_solid", 3}};
  r.wall_seconds = 1;
  return r;
}

inline RunResult result(double one_end, double two_end, double t_end, json diagnostics = json::object()) {
  return result(ramp(0.1, one_end, t_end), ramp(0.1, two_end, t_end), t_end, std::move(diagnostics));
}

struct Plane {
  double peak_mm_s, ftle_eq11_1_s, mean_vz_mm_s, std_vz_mm_s, p01_vz_mm_s;
};

inline json section(const Plane& p) {
  return {{"sections",
           {{{"z_mm", 37.5},
             {"peak_in_plane_speed_mm_s", p.peak_mm_s},
             {"ftle_max_1_s", 2 * p.ftle_eq11_1_s},
             {"ftle_eq11_max_1_s", p.ftle_eq11_1_s},
             {"ftle_window_s", {4.0, 6.0}},
             {"mean_axial_velocity_mm_s", p.mean_vz_mm_s},
             {"std_axial_velocity_mm_s", p.std_vz_mm_s},
             {"p01_axial_velocity_mm_s", p.p01_vz_mm_s}}}}};
}

// Submits `name` at `tier` and completes each run with make(scene).
inline void run_study(Store& store, const std::string& name, const std::string& tier,
               const std::function<RunResult(const json& scene)>& make) {
  const ExpandedStudy study = expand_file(name, tier);
  ASSERT_TRUE(study.ok()) << format_study_errors(study.errors);
  store.submit(study, 1);
  while (auto claim = store.claim_next("test")) {
    ASSERT_TRUE(store.import_result(claim->run_id, claim->attempt, make(claim->scene), json::object()));
  }
}

inline const json& row(const json& report, const std::string& id) {
  for (const auto& r : report["claims"]) {
    if (r["id"] == id) return r;
  }
  throw std::runtime_error("no claim " + id);
}

inline Verdict verdict(const json& report, const std::string& id) {
  return row(report, id)["verdict"].get<Verdict>();
}

inline void expect_verdicts(const json& report, const std::vector<std::string>& ids, Verdict expected) {
  for (const auto& id : ids) {
    EXPECT_EQ(verdict(report, id), expected) << id << ": " << row(report, id).dump();
  }
}

inline Curve curve_of(const Shape& shape, double t_end) {
  Curve c;
  c.m = sampled(shape, t_end, c.t_s);
  return c;
}

}  // namespace twinmix::orchestrator::trends_testing
