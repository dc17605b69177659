// The claims on the flow sections of Figure 6: in-plane speeds, axial velocity and the FTLE of
// eq. (11), on the combined impeller's planes where the tier's fig05 run has them (the paper's
// geometry), else on fig09's isolated elements (docs/trends.md, "The combined impeller at dp
// 1.0 mm").
#include <algorithm>
#include <cmath>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_evaluators.h"
#include "solver/scene/scene.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

const std::vector<json> kElements = {scene::Element::Screw, scene::Element::Kneading};

// The element word of the combined impeller's section that holds z (mm, wrapped into the
// period), or "" if none.
std::string element_at(const std::vector<SectionSpan>& spans, double z_mm) {
  if (spans.empty() || spans.back().z1_mm <= 0) return "";
  const double period = spans.back().z1_mm;
  const double z = z_mm - period * std::floor(z_mm / period);
  for (const auto& span : spans) {
    if (z >= span.z0_mm && z < span.z1_mm) return span.element;
  }
  return "";
}

// Figure 6's two planes: the runs that hold them, their indices in the runs' "sections"
// diagnostics, and the study they come from.
struct Planes {
  const RunData* screw_run = nullptr;
  const RunData* kneading_run = nullptr;
  std::size_t screw_index = 0, kneading_index = 0;
  std::string study;
  std::optional<Outcome> failure;
};

// The paper cuts Figure 6 through the combined impeller (section 5, Figure 6d). Where the
// tier's fig05 run asks for a plane inside a screw section and one inside a kneading section
// (the first of each in analysis.sections_z_mm), those are the planes; nullopt otherwise.
std::optional<Planes> combined_planes(const Studies& s) {
  const auto it = s.find("fig05");
  if (it == s.end() || !it->second.found) return std::nullopt;
  const RunData* run = find_run(it->second, "geometry.element", scene::Element::Combined);
  if (!run) return std::nullopt;
  const json zs = scene_value(run->scene, "analysis.sections_z_mm");
  const std::vector<SectionSpan> spans = section_spans(*run);
  if (!zs.is_array()) return std::nullopt;
  std::optional<std::size_t> screw, kneading;
  for (std::size_t i = 0; i < zs.size(); ++i) {
    if (!zs[i].is_number()) continue;
    const std::string element = element_at(spans, zs[i].get<double>());
    if (element == scene::word(scene::Element::Screw) && !screw) screw = i;
    if (element == scene::word(scene::Element::Kneading) && !kneading) kneading = i;
  }
  if (!screw || !kneading) return std::nullopt;
  Planes p{run, run, *screw, *kneading, "fig05", std::nullopt};
  if (!run->completed()) {
    p.failure = with_verdict(Verdict::NotRun, std::string("fig05: the combined impeller is ") +
                                                  to_string(run->status));
  }
  return p;
}

// fig05's planes where its tier has them, else fig09's isolated elements' mid-length planes.
Planes figure6_planes(const Studies& s) {
  if (auto p = combined_planes(s)) return *p;
  Planes p;
  p.study = "fig09";
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) {
    p.failure = with_verdict(Verdict::NotRun, l.missing);
    return p;
  }
  p.screw_run = l.runs[0], p.kneading_run = l.runs[1];
  return p;
}

std::optional<double> section_number(const RunData& run, std::size_t index,
                                     const std::string& key) {
  const auto sections = run.diagnostics.find("sections");
  if (sections == run.diagnostics.end() || !sections->is_array() || index >= sections->size()) {
    return std::nullopt;
  }
  const json& section = (*sections)[index];
  if (!section.is_object() || !section.contains(key) || !section[key].is_number()) {
    return std::nullopt;
  }
  return section[key].get<double>();
}

// The values of `keys` on Figure 6's screw and kneading planes, and where they were read.
struct SectionValues {
  std::vector<double> screw, kneading;
  std::string study;
  std::optional<Outcome> failure;
  std::string where() const {
    return study == "fig05" ? " (fig05: the combined impeller's planes)"
                            : " (fig09: the isolated elements' planes)";
  }
};

SectionValues section_values(const Studies& s, const std::vector<std::string>& keys) {
  SectionValues out;
  const Planes p = figure6_planes(s);
  out.study = p.study;
  if (p.failure) {
    out.failure = p.failure;
    return out;
  }
  for (const auto& key : keys) {
    const auto vs = section_number(*p.screw_run, p.screw_index, key);
    const auto vk = section_number(*p.kneading_run, p.kneading_index, key);
    if (!vs || !vk) {
      out.failure = with_verdict(Verdict::NotRun, p.study + "'s flow sections hold no " + key);
      return out;
    }
    out.screw.push_back(*vs), out.kneading.push_back(*vk);
  }
  return out;
}

// The outcome of a claim on these values: the studies it read, and where in its summary.
Outcome read_on(const SectionValues& v) {
  Outcome out = v.failure ? *v.failure : Outcome{};
  out.read = {v.study};
  return out;
}

}  // namespace

Outcome kneading_speed_3x_screw(const Studies& s) {
  const SectionValues v = section_values(s, {"peak_in_plane_speed_mm_s"});
  if (v.failure) return read_on(v);
  const double vs = v.screw[0], vk = v.kneading[0];
  if (vs <= 0) {
    Outcome out = read_on(v);
    out.verdict = Verdict::Fails;
    out.note = "the screw's plane does not move";
    return out;
  }
  Outcome out = read_on(v);
  out.measured = {{"peak_screw_mm_s", vs}, {"peak_kneading_mm_s", vk}, {"ratio", vk / vs}};
  out.summary = "peak in-plane speed kneading " + fmt(vk) + " mm/s vs screw " + fmt(vs) +
                " mm/s: ratio " + fmt(vk / vs);
  out.summary += v.where();
  out.verdict = vk / vs >= 2.0 && vk / vs <= 4.5 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome kneading_peak_36_mm_s(const Studies& s) {
  const SectionValues v = section_values(s, {"peak_in_plane_speed_mm_s"});
  if (v.failure) return read_on(v);
  const double vk = v.kneading[0];
  Outcome out = read_on(v);
  out.measured = {{"peak_kneading_mm_s", vk}};
  out.summary = "peak in-plane speed on the kneading plane " + fmt(vk) + " mm/s";
  out.summary += v.where();
  out.verdict = vk >= 24 && vk <= 48 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome ftle_screw_vs_kneading(const Studies& s) {
  const SectionValues v = section_values(s, {"ftle_eq11_max_1_s"});
  if (v.failure) return read_on(v);
  const SectionValues standard = section_values(s, {"ftle_max_1_s"});
  const double fs = v.screw[0], fk = v.kneading[0];
  Outcome out = read_on(v);
  out.measured = {{"ftle_eq11_max_screw_1_s", fs}, {"ftle_eq11_max_kneading_1_s", fk}};
  out.summary = "max eq. (11) FTLE on the plane: screw " + fmt(fs) + " 1/s, kneading " + fmt(fk) +
                " 1/s";
  if (!standard.failure) {
    out.measured["ftle_max_screw_1_s"] = standard.screw[0];
    out.measured["ftle_max_kneading_1_s"] = standard.kneading[0];
    out.summary += " (singular-value FTLE: " + fmt(standard.screw[0]) + ", " +
                   fmt(standard.kneading[0]) + ")";
  }
  out.summary += v.where();
  out.verdict = fs <= 0.3 && fk >= 0.35 && fk <= 1.05 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screws_convey_plus_z(const Studies& s) {
  const SectionValues v = section_values(s, {"mean_axial_velocity_mm_s"});
  if (v.failure) return read_on(v);
  Outcome out = read_on(v);
  out.measured = {{"mean_axial_velocity_mm_s", v.screw[0]}};
  out.summary = "mean axial velocity on the screw plane " + fmt(v.screw[0]) + " mm/s";
  out.summary += v.where();
  out.verdict = v.screw[0] > 0.5 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screw_axial_homogeneous(const Studies& s) {
  const SectionValues v =
      section_values(s, {"mean_axial_velocity_mm_s", "std_axial_velocity_mm_s"});
  if (v.failure) return read_on(v);
  const double mean = v.screw[0], spread = v.screw[1], spread_k = v.kneading[1];
  Outcome out = read_on(v);
  out.measured = {{"screw_mean_axial_mm_s", mean}, {"screw_std_axial_mm_s", spread},
                  {"kneading_std_axial_mm_s", spread_k}};
  out.summary = "std of v_z: screw " + fmt(spread) + " mm/s (mean " + fmt(mean) +
                "), kneading " + fmt(spread_k) + " mm/s";
  out.summary += v.where();
  out.verdict = spread <= std::abs(mean) && spread_k >= 2 * spread ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome kneading_backflow_fast(const Studies& s) {
  const SectionValues v =
      section_values(s, {"mean_axial_velocity_mm_s", "p01_axial_velocity_mm_s"});
  if (v.failure) return read_on(v);
  const double mean = v.kneading[0], back = v.kneading[1];
  Outcome out = read_on(v);
  out.measured = {{"kneading_mean_axial_mm_s", mean}, {"kneading_p01_axial_mm_s", back}};
  out.summary = "kneading plane: 1st percentile of v_z " + fmt(back) + " mm/s, mean " +
                fmt(mean) + " mm/s";
  out.summary += v.where();
  out.verdict = back < 0 && -back >= 3 * std::abs(mean) ? Verdict::Holds : Verdict::Fails;
  return out;
}

}  // namespace twinmix::orchestrator::trends
