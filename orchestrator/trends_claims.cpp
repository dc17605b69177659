#include "orchestrator/trends_claims.h"

#include <algorithm>
#include <cmath>

#include "orchestrator/trends.h"
#include "orchestrator/trends_checks.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

// The paper's horizons (Figure 9: 60 s; Volume Two of the kneading block saturates after 30 s).
constexpr double kPaperEnd_s = 60;
constexpr double kKneadingAxialSaturation_s = 30;
// The screws mix linearly after 10 s (section 5), which licenses a linear extrapolation.
constexpr double kScrewLinearFrom_s = 10;

const std::vector<json> kElements = {"screw", "kneading"};

Outcome kneading_faster(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const RunData& screw = *l.runs[0];
  const RunData& knead = *l.runs[1];
  Outcome out;
  bool holds = true;
  for (const std::string v : {"one", "two"}) {
    const auto gs = final_gain(screw, v), gk = final_gain(knead, v);
    if (!gs || !gk) return with_verdict(kVerdictNotRun, "no <M>(t) curves");
    out.measured["screw_gain_" + v] = *gs;
    out.measured["kneading_gain_" + v] = *gk;
    out.summary += std::string(out.summary.empty() ? "" : "; ") + "V" + (v == "one" ? "1" : "2") +
                   " gain kneading " + fmt(*gk) + " vs screw " + fmt(*gs);
    holds = holds && *gk >= 3.0 * std::max(*gs, 0.0) && *gk > 0;
  }
  out.summary += " (t_end " + fmt(end_time(knead)) + " s)";
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome screw_below_011(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {"screw"});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const RunData& screw = *l.runs[0];
  const auto t_end = end_time(screw);
  if (!t_end) return with_verdict(kVerdictNotRun, "no <M>(t) curves");
  constexpr double kBound = 0.11 + 0.03;
  Outcome out;
  bool above = false, decided = true;
  for (const std::string v : {"one", "two"}) {
    const Curve& c = *curve_of(screw, v);
    const auto now = final_m(c);
    std::optional<double> at60 = *t_end >= kPaperEnd_s ? m_at(c, kPaperEnd_s) : std::nullopt;
    if (!at60 && *t_end >= kScrewLinearFrom_s) at60 = extrapolate_m(c, kPaperEnd_s);
    out.measured["m_end_" + v] = num(now);
    out.measured["m_60s_" + v] = num(at60);
    out.summary += std::string(out.summary.empty() ? "" : "; ") + "V" + (v == "one" ? "1" : "2") +
                   " <M>(" + fmt(*t_end) + " s) " + fmt(now) + ", at 60 s " + fmt(at60);
    if (now && *now > kBound) above = true;
    if (at60 && *at60 > kBound) above = true;
    if (!at60) decided = false;
  }
  if (*t_end < kPaperEnd_s && *t_end >= kScrewLinearFrom_s) out.note = "60 s value extrapolated";
  if (above) {
    out.verdict = kVerdictFails;
  } else if (decided) {
    out.verdict = kVerdictHolds;
  } else {
    out.verdict = kVerdictInconclusive;
    out.note = "runs shorter than 10 s do not reach the linear regime";
  }
  return out;
}

Outcome kneading_reach_09(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {"kneading"});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const RunData& knead = *l.runs[0];
  const auto t_end = end_time(knead);
  if (!t_end) return with_verdict(kVerdictNotRun, "no <M>(t) curves");
  constexpr double kLevel = 0.9 - 0.1;
  Outcome out;
  bool decided = true, holds = true;
  const std::pair<std::string, double> checks[] = {{"two", kKneadingAxialSaturation_s},
                                                   {"one", kPaperEnd_s}};
  for (const auto& [v, t] : checks) {
    const Curve& c = *curve_of(knead, v);
    const auto at = m_at(c, std::min(t, *t_end));
    out.measured["m_" + v] = num(at);
    out.measured["t_" + v + "_s"] = std::min(t, *t_end);
    out.summary += std::string(out.summary.empty() ? "" : "; ") + "V" + (v == "one" ? "1" : "2") +
                   " <M>(" + fmt(std::min(t, *t_end)) + " s) " + fmt(at);
    if (!at) return with_verdict(kVerdictNotRun, "no <M>(t) curves");
    if (*at >= kLevel) continue;
    if (*t_end >= t) {
      holds = false;
    } else {
      decided = false;
    }
  }
  out.verdict = !holds ? kVerdictFails : decided ? kVerdictHolds : kVerdictInconclusive;
  if (!decided && holds) out.note = "the run ends before the paper's time";
  return out;
}

Outcome kneading_axial_dominant(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {"kneading"});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  Outcome out;
  out.measured = {{"mean_gain_one", g.one[0]}, {"mean_gain_two", g.two[0]}};
  out.summary = "kneading mean gain V2 " + fmt(g.two[0]) + " vs V1 " + fmt(g.one[0]);
  out.verdict = g.two[0] > (1 + kRelativeSlack) * g.one[0] ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome combined_cross_faster(const Studies& s) {
  const Lookup l = lookup(s, "fig05", "geometry.element", {"combined"});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  Outcome out;
  out.measured = {{"mean_gain_one", g.one[0]}, {"mean_gain_two", g.two[0]}};
  out.summary = "combined mean gain V1 " + fmt(g.one[0]) + " vs V2 " + fmt(g.two[0]);
  out.verdict = g.one[0] > (1 + kRelativeSlack) * g.two[0] ? kVerdictHolds : kVerdictFails;
  return out;
}

const std::vector<json> kLeads_mm = {37.5, 50, 75};
const std::vector<json> kStaggers_deg = {30, 45, 60, 90};
const std::vector<json> kGaps_mm = {1.0, 1.5, 3.0};
const std::vector<json> kScrewFills = {0.25, 0.5, 0.75, 1.0};
const std::vector<json> kKneadingFills = {0.8, 0.9, 1.0};

Outcome stagger30_best(const Studies& s) {
  const std::vector<json> staggers = {30, 45, 60};
  const Lookup l = lookup(s, "fig11", "geometry.stagger_deg", staggers);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  Outcome out;
  out.measured = {{"mean_gain_one", keyed(staggers, g.one)}, {"mean_gain_two", keyed(staggers, g.two)}};
  out.summary = series("V1", staggers, g.one) + "; " + series("V2", staggers, g.two);
  bool holds = true;
  for (std::size_t i = 1; i < staggers.size(); ++i) {
    holds = holds && g.one[0] >= (1 - kRelativeSlack) * g.one[i] &&
            g.two[0] >= (1 - kRelativeSlack) * g.two[i];
  }
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome stagger90(const Studies& s) {
  const std::vector<json> staggers = {30, 90};
  const Lookup l = lookup(s, "fig11", "geometry.stagger_deg", staggers);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  constexpr double kMuch = 0.2;
  Outcome out;
  out.measured = {{"mean_gain_one", keyed(staggers, g.one)}, {"mean_gain_two", keyed(staggers, g.two)}};
  out.summary = series("V1", staggers, g.one) + "; " + series("V2", staggers, g.two);
  const bool holds = g.one[1] >= (1 + kMuch) * g.one[0] && g.two[1] <= (1 - kMuch) * g.two[0];
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome gap_kneading_axial_weak(const Studies& s) {
  const Lookup l = lookup(s, "fig12", "geometry.gap_mm", kGaps_mm);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  const double r1 = relative_change(g.one), r2 = relative_change(g.two);
  Outcome out;
  out.measured = {{"relative_change_one", r1}, {"relative_change_two", r2}};
  out.summary = "relative change over the gaps: V2 " + fmt(r2) + " vs V1 " + fmt(r1);
  out.verdict = std::abs(r2) <= std::max(0.5 * r1, 0.1) ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome gap_more_for_screws(const Studies& s) {
  const Lookup ls = lookup(s, "fig13", "geometry.gap_mm", kGaps_mm);
  if (!ls.ok()) return with_verdict(kVerdictNotRun, ls.missing);
  const Lookup lk = lookup(s, "fig12", "geometry.gap_mm", kGaps_mm);
  if (!lk.ok()) return with_verdict(kVerdictNotRun, lk.missing);
  const Gains gs = gains_of(ls.runs), gk = gains_of(lk.runs);
  if (!gs.missing.empty() || !gk.missing.empty()) return with_verdict(kVerdictNotRun, "no curves");
  Outcome out;
  bool holds = true;
  for (const std::string v : {"one", "two"}) {
    const double rs = relative_change(v == "one" ? gs.one : gs.two);
    const double rk = relative_change(v == "one" ? gk.one : gk.two);
    out.measured["screw_relative_change_" + v] = rs;
    out.measured["kneading_relative_change_" + v] = rk;
    out.summary += std::string(out.summary.empty() ? "" : "; ") + "V" + (v == "one" ? "1" : "2") +
                   " screw " + fmt(rs) + " vs kneading " + fmt(rk);
    holds = holds && rs > rk;
  }
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome half_fill_best_cross(const Studies& s) {
  const Lookup l = lookup(s, "fig15", "fluid.fill_fraction", kScrewFills);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  Outcome out;
  out.measured = {{"mean_gain_one", keyed(kScrewFills, g.one)}};
  out.summary = series("V1", kScrewFills, g.one);
  bool holds = true;
  for (std::size_t i = 0; i < g.one.size(); ++i) holds = holds && g.one[1] >= (1 - kRelativeSlack) * g.one[i];
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome partial_axial_3x(const Studies& s) {
  const Lookup l = lookup(s, "fig15", "fluid.fill_fraction", kScrewFills);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const Gains g = gains_of(l.runs);
  if (!g.missing.empty()) return with_verdict(kVerdictNotRun, g.missing);
  const double full = g.two.back();
  Outcome out;
  bool holds = full > 0;
  std::vector<double> ratios;
  for (std::size_t i = 0; i + 1 < g.two.size(); ++i) {
    ratios.push_back(full > 0 ? g.two[i] / full : 0.0);
    holds = holds && ratios.back() >= 1.5 && ratios.back() <= 6.0;
  }
  const std::vector<json> partial(kScrewFills.begin(), kScrewFills.end() - 1);
  out.measured = {{"mean_gain_two", keyed(kScrewFills, g.two)}, {"ratio_to_full", keyed(partial, ratios)}};
  out.summary = series("V2 gain / full", partial, ratios);
  out.verdict = holds ? kVerdictHolds : kVerdictFails;
  return out;
}

// t(<M> = 0.9) of Volume One at `fill` over the full fill's, within [lo, hi].
Outcome kneading_fill_t09(const Studies& s, double fill, double lo, double hi) {
  const Lookup l = lookup(s, "fig17", "fluid.fill_fraction", {fill, 1.0});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const auto t_fill = time_to(*l.runs[0], "one", 0.9), t_full = time_to(*l.runs[1], "one", 0.9);
  Outcome out;
  out.measured = {{"t09_fill_s", num(t_fill)}, {"t09_full_s", num(t_full)}};
  if (!t_fill || !t_full) {
    out.verdict = kVerdictInconclusive;
    out.summary = "t(0.9) V1: " + fmt(t_fill) + " s vs full " + fmt(t_full) + " s";
    out.note = "<M> = 0.9 not reached by t = " + fmt(end_time(*l.runs[1])) + " s";
    return out;
  }
  const double ratio = *t_fill / *t_full;
  out.measured["ratio"] = ratio;
  out.summary = "t(0.9) V1 " + fmt(*t_fill) + " s vs full " + fmt(*t_full) + " s: ratio " + fmt(ratio);
  out.verdict = ratio >= lo && ratio <= hi ? kVerdictHolds : kVerdictFails;
  return out;
}

const std::vector<json> kHandedStaggers = {30, -30};

// The fig20 runs are told apart by the kneading section's stagger.
const RunData* fig20_run(const StudyData& study, double stagger) {
  for (const auto& run : study.runs) {
    for (const auto& section : scene_value(run.scene, "geometry.sections")) {
      if (section.value("element", "") == "kneading" && section.contains("stagger_deg") &&
          std::abs(section["stagger_deg"].get<double>() - stagger) < 1e-9) {
        return &run;
      }
    }
  }
  return nullptr;
}

struct HandedRuns {
  const RunData* forward = nullptr;
  const RunData* reversed = nullptr;
  std::string missing;
};

HandedRuns handed_runs(const Studies& s) {
  HandedRuns out;
  const auto it = s.find("fig20");
  if (it == s.end() || !it->second.found) {
    out.missing = "fig20 was not run at this tier";
    return out;
  }
  out.forward = fig20_run(it->second, 30);
  out.reversed = fig20_run(it->second, -30);
  if (!out.forward || !out.reversed) {
    out.missing = "fig20 lacks a kneading section at +30 or -30 deg";
  } else if (!out.forward->completed() || !out.reversed->completed()) {
    out.missing = std::string("fig20 runs: ") + to_string(out.forward->status) + ", " +
                  to_string(out.reversed->status);
  }
  return out;
}

Outcome reverse_halves_t08(const Studies& s) {
  const HandedRuns h = handed_runs(s);
  if (!h.missing.empty()) return with_verdict(kVerdictNotRun, h.missing);
  const auto tf = time_to(*h.forward, "one", 0.8), tr = time_to(*h.reversed, "one", 0.8);
  Outcome out;
  out.measured = {{"t08_forward_s", num(tf)}, {"t08_reversed_s", num(tr)}};
  out.summary = "t(0.8) V1: -30 " + fmt(tr) + " s vs +30 " + fmt(tf) + " s";
  if (!tf || !tr) {
    out.verdict = kVerdictInconclusive;
    out.note = "<M> = 0.8 not reached by t = " + fmt(end_time(*h.forward)) + " s";
    return out;
  }
  const double ratio = *tr / *tf;
  out.measured["ratio"] = ratio;
  out.summary += ": ratio " + fmt(ratio);
  out.verdict = ratio >= 0.35 && ratio <= 0.7 ? kVerdictHolds : kVerdictFails;
  return out;
}

// Mean fill fraction over the bins inside the kneading section, averaged over the outputs of the
// last third of the run (the paper's "steady state fluid distribution").
std::optional<double> kneading_fill(const RunData& run) {
  const json& profile = run.diagnostics.value("fill_profile", json::object());
  if (!profile.contains("z_mm") || !profile.contains("fraction") || !profile.contains("t_s")) {
    return std::nullopt;
  }
  double z0 = 0, z1 = 0, z = 0;
  for (const auto& section : scene_value(run.scene, "geometry.sections")) {
    const double length = section.value("length_mm", 0.0);
    if (section.value("element", "") == "kneading") {
      z0 = z;
      z1 = z + length;
    }
    z += length;
  }
  const auto& t = profile["t_s"];
  const auto& rows = profile["fraction"];
  if (t.empty() || rows.size() != t.size()) return std::nullopt;
  const double t_from = t.back().get<double>() * 2.0 / 3.0;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (t[i].get<double>() < t_from) continue;
    for (std::size_t b = 0; b < profile["z_mm"].size() && b < rows[i].size(); ++b) {
      const double zb = profile["z_mm"][b].get<double>();
      if (zb >= z0 && zb < z1 && rows[i][b].is_number()) {
        sum += rows[i][b].get<double>();
        ++n;
      }
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

Outcome fluid_builds_up(const Studies& s) {
  const HandedRuns h = handed_runs(s);
  if (!h.missing.empty()) return with_verdict(kVerdictNotRun, h.missing);
  const auto ff = kneading_fill(*h.forward), fr = kneading_fill(*h.reversed);
  if (!ff || !fr) return with_verdict(kVerdictNotRun, "fig20 runs have no fill profile");
  constexpr double kBuildUp = 0.05;
  Outcome out;
  out.measured = {{"kneading_fill_forward", *ff}, {"kneading_fill_reversed", *fr}};
  out.summary = "kneading-section fill: -30 " + fmt(*fr) + " vs +30 " + fmt(*ff);
  out.verdict = *fr >= *ff + kBuildUp ? kVerdictHolds : kVerdictFails;
  return out;
}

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

Outcome flow_speed_ratio(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const auto vs = section_number(*l.runs[0], "peak_in_plane_speed_mm_s");
  const auto vk = section_number(*l.runs[1], "peak_in_plane_speed_mm_s");
  if (!vs || !vk || *vs <= 0) return with_verdict(kVerdictNotRun, "fig09 runs have no flow section");
  Outcome out;
  out.measured = {{"peak_screw_mm_s", *vs}, {"peak_kneading_mm_s", *vk}, {"ratio", *vk / *vs}};
  out.summary = "peak in-plane speed kneading " + fmt(*vk) + " mm/s vs screw " + fmt(*vs) +
                " mm/s: ratio " + fmt(*vk / *vs);
  out.verdict = *vk / *vs >= 2.0 && *vk / *vs <= 4.5 ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome ftle_levels(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const auto fs = section_number(*l.runs[0], "ftle_max_1_s");
  const auto fk = section_number(*l.runs[1], "ftle_max_1_s");
  if (!fs || !fk) return with_verdict(kVerdictNotRun, "fig09 sections hold no FTLE");
  Outcome out;
  const json* window = mid_section(*l.runs[1]);
  out.measured = {{"ftle_max_screw_1_s", *fs}, {"ftle_max_kneading_1_s", *fk},
                  {"window_s", window ? window->value("ftle_window_s", json(nullptr)) : json(nullptr)}};
  out.summary = "max FTLE on the plane: screw " + fmt(*fs) + " 1/s, kneading " + fmt(*fk) + " 1/s";
  out.verdict = *fs <= 0.3 && *fk >= 0.35 && *fk <= 1.05 ? kVerdictHolds : kVerdictFails;
  return out;
}

Outcome screws_convey(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {"screw"});
  if (!l.ok()) return with_verdict(kVerdictNotRun, l.missing);
  const auto vz = section_number(*l.runs[0], "mean_axial_velocity_mm_s");
  if (!vz) return with_verdict(kVerdictNotRun, "fig09 screw run has no flow section");
  Outcome out;
  out.measured = {{"mean_axial_velocity_mm_s", *vz}};
  out.summary = "mean axial velocity on the screw plane " + fmt(*vz) + " mm/s";
  out.verdict = *vz > 0.5 ? kVerdictHolds : kVerdictFails;
  return out;
}

std::vector<Claim> make_claims() {
  const std::string slack = "within 5 % of the largest mean gain";
  return {
      {"kneading_faster_than_screws", "Kneading blocks mix far faster than screw elements", "9",
       {"fig09"}, "screws far slower; kneading orders of magnitude faster (section 5)",
       "<M>(t_end) - <M>(0) of the kneading block >= 3 x the screw's, both volumes",
       kneading_faster},
      {"screws_below_0.11", "Screw elements stay below <M> = 0.11 at 60 s", "9b", {"fig09"},
       "maximum <M> of both volumes below 0.11 at 60 s",
       "<M>(60 s) <= 0.14 both volumes; shorter runs of >= 10 s extrapolate the second half "
       "linearly",
       screw_below_011},
      {"kneading_reach_0.9", "Kneading blocks reach <M> of about 0.9", "9a", {"fig09"},
       "Volume Two saturates at about 0.9 after 30 s; Volume One close to 0.9 at 60 s",
       "<M> >= 0.8 (V2 at 30 s, V1 at 60 s)", kneading_reach_09},
      {"kneading_axial_dominant", "In kneading blocks axial mixing is faster than cross-channel",
       "9a", {"fig09"}, "Volume Two clearly the quickest",
       "mean gain of V2 > 1.05 x V1's", kneading_axial_dominant},
      {"combined_cross_faster", "In the combined impeller cross-channel mixing beats axial", "5",
       {"fig05"}, "Volume Two always lower than Volume One",
       "mean gain of V1 > 1.05 x V2's", combined_cross_faster},
      {"pitch_increases_mixing", "Mixing increases with screw pitch, both volumes", "10",
       {"fig10"}, "an increase in p leads to an increase in mixing rate (both volumes)",
       "mean gain non-decreasing with lead " + slack + ", last > first by more than that",
       [](const Studies& s) {
         return increases_with(s, "fig10", "geometry.lead_mm", kLeads_mm, true, true);
       }},
      {"stagger_30_best", "Stagger 30 deg mixes best; 45 and 60 deg slightly less", "11",
       {"fig11"}, "beta = 30 deg gives the best mixing; larger angles decrease both rates",
       "mean gain at 30 deg >= 0.95 x those at 45 and 60 deg, both volumes", stagger30_best},
      {"stagger_90_anisotropic", "Stagger 90 deg: faster cross-channel, slower axial", "11",
       {"fig11"}, "90 deg: much more rapid cross-chamber and significantly reduced axial mixing",
       "vs 30 deg: V1 mean gain >= 1.2 x, V2 <= 0.8 x", stagger90},
      {"gap_increases_screw_mixing", "Mixing in screw elements increases with gap", "13",
       {"fig13"}, "increase in g increases mixing in both directions, more for screws",
       "mean gain non-decreasing with gap " + slack + ", both volumes",
       [](const Studies& s) {
         return increases_with(s, "fig13", "geometry.gap_mm", kGaps_mm, true, true);
       }},
      {"gap_increases_kneading_cross", "Cross-channel mixing in kneading blocks increases with gap",
       "12", {"fig12"}, "increase in g increases cross-channel mixing",
       "V1 mean gain non-decreasing with gap " + slack,
       [](const Studies& s) {
         return increases_with(s, "fig12", "geometry.gap_mm", kGaps_mm, true, false);
       }},
      {"gap_kneading_axial_weak", "Axial mixing in kneading blocks depends only weakly on gap",
       "12", {"fig12"}, "very weak in the axial direction for the kneading blocks",
       "abs(relative change of V2 gain over the gaps) <= max(0.5 x V1's, 0.1)",
       gap_kneading_axial_weak},
      {"gap_effect_larger_for_screws", "The gap matters more for screws than for kneading blocks",
       "12, 13", {"fig12", "fig13"}, "the magnitude of the increase larger for the screw elements",
       "relative change of mean gain over the gaps larger for screws, both volumes",
       gap_more_for_screws},
      {"screw_half_fill_best_cross", "Screws at 50 % fill have the fastest cross-channel mixing",
       "15a", {"fig15"}, "the 50 % fill level has the highest mixing rate",
       "V1 mean gain at 50 % >= 0.95 x every other fill's", half_fill_best_cross},
      {"screw_partial_axial_3x", "Partial fills mix axially about 3 x faster than full", "15b",
       {"fig15"}, "all partial fills significantly faster (by a factor of around three)",
       "V2 mean gain / full's in [1.5, 6] for 25, 50, 75 %", partial_axial_3x},
      {"kneading_80_sooner", "Kneading at 80 % fill reaches <M> = 0.9 about 25 % sooner", "17a",
       {"fig17"}, "80 % fill: around a 25 % increase in the mixing rate (time to 0.9)",
       "t(0.9) V1 at 80 % / full in [0.6, 0.9]",
       [](const Studies& s) { return kneading_fill_t09(s, 0.8, 0.6, 0.9); }},
      {"kneading_90_as_full", "Kneading at 90 % fill mixes about as fast as full", "17a",
       {"fig17"}, "at 90 % the cross-chamber mixing is almost the same as fully filled",
       "t(0.9) V1 at 90 % / full in [0.9, 1.1]",
       [](const Studies& s) { return kneading_fill_t09(s, 0.9, 0.9, 1.1); }},
      {"reversed_block_halves_t08", "A reversed kneading block halves the time to <M> = 0.8",
       "20a", {"fig20"}, "nearly 50 % reduction in time to reach <M> = 0.8 (cross-chamber)",
       "t(0.8) V1 at -30 / +30 deg in [0.35, 0.7]", reverse_halves_t08},
      {"reversed_block_builds_up", "Fluid builds up in a reversed kneading block", "18, 19",
       {"fig20"}, "build-up of fluid in the kneading block mixing zone",
       "kneading-section fill fraction (last third of the run) at -30 >= +30's + 0.05",
       fluid_builds_up},
      {"kneading_speed_3x_screw", "Peak in-plane speed in kneading blocks about 3 x the screw's",
       "6c", {"fig09"}, "36 mm/s behind the kneading tips, about 3 x the screw's peak",
       "ratio in [2, 4.5]", flow_speed_ratio},
      {"ftle_screw_vs_kneading", "FTLE below about 0.2 in screws, up to about 0.7 in kneading",
       "6a", {"fig09"}, "screw FTLE < 0.2; kneading up to 0.7",
       "max on the mid plane: screw <= 0.3, kneading in [0.35, 1.05] (1/s, fig09's window)",
       ftle_levels},
      {"screws_convey_plus_z", "Screw elements convey in +z", "6b", {"fig09"},
       "bulk transport in the positive z direction", "mean axial velocity > 0.5 mm/s",
       screws_convey},
  };
}

}  // namespace

const std::vector<std::string>& study_names() {
  static const std::vector<std::string> names = {"fig05", "fig09", "fig10", "fig11", "fig12",
                                                 "fig13", "fig15", "fig17", "fig20"};
  return names;
}

const std::vector<Claim>& claims() {
  static const std::vector<Claim> list = make_claims();
  return list;
}

}  // namespace twinmix::orchestrator::trends
