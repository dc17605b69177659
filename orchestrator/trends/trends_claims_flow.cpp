// The claims on the flow sections of Figure 6 (fig09's mid-length planes of the screw and the
// kneading block): in-plane speeds, axial velocity and the FTLE of eq. (11).
#include <algorithm>
#include <cmath>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_evaluators.h"
#include "solver/scene/scene.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

const std::vector<json> kElements = {scene::Element::Screw, scene::Element::Kneading};

// The first flow section of a run (fig09 has one, at mid-length), or null.
const json* mid_section(const RunData& run) {
  const auto sections = run.diagnostics.find("sections");
  if (sections == run.diagnostics.end() || !sections->is_array() || sections->empty() ||
      !(*sections)[0].is_object()) {
    return nullptr;
  }
  return &(*sections)[0];
}

std::optional<double> section_number(const RunData& run, const std::string& key) {
  const json* section = mid_section(run);
  if (!section || !section->contains(key) || !(*section)[key].is_number()) return std::nullopt;
  return (*section)[key].get<double>();
}

// The values of `keys` on the screw's and the kneading block's planes of fig09.
struct SectionValues {
  std::vector<double> screw, kneading;
  std::optional<Outcome> failure;
};

SectionValues section_values(const Studies& s, const std::vector<std::string>& keys) {
  SectionValues out;
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) {
    out.failure = with_verdict(Verdict::NotRun, l.missing);
    return out;
  }
  for (const auto& key : keys) {
    const auto vs = section_number(*l.runs[0], key), vk = section_number(*l.runs[1], key);
    if (!vs || !vk) {
      out.failure = with_verdict(Verdict::NotRun, "fig09's flow sections hold no " + key);
      return out;
    }
    out.screw.push_back(*vs), out.kneading.push_back(*vk);
  }
  return out;
}

}  // namespace

Outcome kneading_speed_3x_screw(const Studies& s) {
  const SectionValues v = section_values(s, {"peak_in_plane_speed_mm_s"});
  if (v.failure) return *v.failure;
  const double vs = v.screw[0], vk = v.kneading[0];
  if (vs <= 0) return with_verdict(Verdict::Fails, "the screw's plane does not move");
  Outcome out;
  out.measured = {{"peak_screw_mm_s", vs}, {"peak_kneading_mm_s", vk}, {"ratio", vk / vs}};
  out.summary = "peak in-plane speed kneading " + fmt(vk) + " mm/s vs screw " + fmt(vs) +
                " mm/s: ratio " + fmt(vk / vs);
  out.verdict = vk / vs >= 2.0 && vk / vs <= 4.5 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome kneading_peak_36_mm_s(const Studies& s) {
  const SectionValues v = section_values(s, {"peak_in_plane_speed_mm_s"});
  if (v.failure) return *v.failure;
  const double vk = v.kneading[0];
  Outcome out;
  out.measured = {{"peak_kneading_mm_s", vk}};
  out.summary = "peak in-plane speed on the kneading plane " + fmt(vk) + " mm/s";
  out.verdict = vk >= 24 && vk <= 48 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome ftle_screw_vs_kneading(const Studies& s) {
  const SectionValues v = section_values(s, {"ftle_eq11_max_1_s"});
  if (v.failure) return *v.failure;
  const SectionValues standard = section_values(s, {"ftle_max_1_s"});
  const double fs = v.screw[0], fk = v.kneading[0];
  Outcome out;
  out.measured = {{"ftle_eq11_max_screw_1_s", fs}, {"ftle_eq11_max_kneading_1_s", fk}};
  out.summary = "max eq. (11) FTLE on the plane: screw " + fmt(fs) + " 1/s, kneading " + fmt(fk) +
                " 1/s";
  if (!standard.failure) {
    out.measured["ftle_max_screw_1_s"] = standard.screw[0];
    out.measured["ftle_max_kneading_1_s"] = standard.kneading[0];
    out.summary += " (singular-value FTLE: " + fmt(standard.screw[0]) + ", " +
                   fmt(standard.kneading[0]) + ")";
  }
  out.verdict = fs <= 0.3 && fk >= 0.35 && fk <= 1.05 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screws_convey_plus_z(const Studies& s) {
  const SectionValues v = section_values(s, {"mean_axial_velocity_mm_s"});
  if (v.failure) return *v.failure;
  Outcome out;
  out.measured = {{"mean_axial_velocity_mm_s", v.screw[0]}};
  out.summary = "mean axial velocity on the screw plane " + fmt(v.screw[0]) + " mm/s";
  out.verdict = v.screw[0] > 0.5 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screw_axial_homogeneous(const Studies& s) {
  const SectionValues v =
      section_values(s, {"mean_axial_velocity_mm_s", "std_axial_velocity_mm_s"});
  if (v.failure) return *v.failure;
  const double mean = v.screw[0], spread = v.screw[1], spread_k = v.kneading[1];
  Outcome out;
  out.measured = {{"screw_mean_axial_mm_s", mean}, {"screw_std_axial_mm_s", spread},
                  {"kneading_std_axial_mm_s", spread_k}};
  out.summary = "std of v_z: screw " + fmt(spread) + " mm/s (mean " + fmt(mean) +
                "), kneading " + fmt(spread_k) + " mm/s";
  out.verdict = spread <= std::abs(mean) && spread_k >= 2 * spread ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome kneading_backflow_fast(const Studies& s) {
  const SectionValues v =
      section_values(s, {"mean_axial_velocity_mm_s", "p01_axial_velocity_mm_s"});
  if (v.failure) return *v.failure;
  const double mean = v.kneading[0], back = v.kneading[1];
  Outcome out;
  out.measured = {{"kneading_mean_axial_mm_s", mean}, {"kneading_p01_axial_mm_s", back}};
  out.summary = "kneading plane: 1st percentile of v_z " + fmt(back) + " mm/s, mean " +
                fmt(mean) + " mm/s";
  out.verdict = back < 0 && -back >= 3 * std::abs(mean) ? Verdict::Holds : Verdict::Fails;
  return out;
}

}  // namespace twinmix::orchestrator::trends
