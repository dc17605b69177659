// The claims on full fills (Figures 5 and 9-13): rates of mixing (the fitted rate k of
// trends_data.h) compared between elements, volumes and parameters, and levels of <M>.
#include <algorithm>
#include <cmath>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_evaluators.h"
#include "solver/scene/scene.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

// The paper's horizons (Figure 9: 60 s; Volume Two of the kneading block saturates after 30 s).
constexpr double kPaperEnd_s = 60;
constexpr double kKneadingAxialSaturation_s = 30;
// The screws mix linearly after 10 s (section 5), which licenses a linear extrapolation.
constexpr double kScrewLinearFrom_s = 10;
// Figure 5: "At small times (t < 5 s)".
constexpr double kCombinedEarly_s = 5;

const std::vector<json> kElements = {scene::Element::Screw, scene::Element::Kneading};
const std::vector<json> kLeads_mm = {37.5, 50, 75};
const std::vector<json> kGaps_mm = {1.0, 1.5, 3.0};


void append(std::string& text, const std::string& part) {
  text += (text.empty() ? "" : "; ") + part;
}

// A level claim read on a run whose L is not the paper's is inconclusive (docs/trends.md).
void gate_on_length(Outcome& out, const RunData& run) {
  const auto mismatch = length_mismatch(run);
  if (!mismatch || out.verdict == Verdict::NotRun) return;
  out.verdict = Verdict::Inconclusive;
  out.note = *mismatch;
}

// Relative change over a sweep of both volumes' rates, or the failure of the lookup.
struct SweepChange {
  double one = 0, two = 0;
  std::optional<Outcome> failure;
};

SweepChange sweep_change(const Studies& s, const std::string& study, const std::string& path,
                         const std::vector<json>& values) {
  SweepChange out;
  const Lookup l = lookup(s, study, path, values);
  if (!l.ok()) {
    out.failure = with_verdict(Verdict::NotRun, l.missing);
    return out;
  }
  const Rates r = rates_of(l.runs);
  if (!r.ok()) {
    out.failure = r.failure();
    return out;
  }
  out.one = relative_change(r.one), out.two = relative_change(r.two);
  return out;
}

// Both volumes' relative changes as measured and shown, "over the leads" or "over the gaps".
Outcome change_shown(const SweepChange& c, const std::string& over) {
  Outcome out;
  out.measured = {{"relative_change_one", c.one}, {"relative_change_two", c.two}};
  out.summary = "relative change of k over the " + over + ": V2 " + fmt(c.two) + " vs V1 " + fmt(c.one);
  return out;
}

}  // namespace

Outcome kneading_faster_than_screws(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", kElements);
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const Rates r = rates_of(l.runs);
  if (!r.ok()) return r.failure();
  Outcome out;
  bool holds = true;
  for (Volume v : kVolumes) {
    const auto& k = v == Volume::One ? r.one : r.two;
    const double ks = k[0], kk = k[1];
    out.measured["screw_rate_" + word(v) + "_1_s"] = ks;
    out.measured["kneading_rate_" + word(v) + "_1_s"] = kk;
    append(out.summary, label(v) + " k kneading " + fmt(kk) + " vs screw " + fmt(ks) + " 1/s");
    holds = holds && kk >= 3.0 * std::max(ks, 0.0) && kk > 0;
  }
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screws_below_011(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {scene::Element::Screw});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const RunData& screw = *l.runs[0];
  const auto t_end = end_time(screw);
  if (!t_end) return with_verdict(Verdict::NotRun, "no <M>(t) curves");
  constexpr double kBound = 0.11 + 0.03;
  Outcome out;
  bool above = false, decided = true;
  for (Volume v : kVolumes) {
    const Curve& c = *curve_of(screw, v);
    const auto now = final_m(c);
    std::optional<double> at60 = *t_end >= kPaperEnd_s ? m_at(c, kPaperEnd_s) : std::nullopt;
    if (!at60 && *t_end >= kScrewLinearFrom_s) at60 = extrapolate_m(c, kPaperEnd_s);
    out.measured["m_end_" + word(v)] = num(now);
    out.measured["m_60s_" + word(v)] = num(at60);
    append(out.summary,
           label(v) + " <M>(" + fmt(*t_end) + " s) " + fmt(now) + ", at 60 s " + fmt(at60));
    if (now && *now > kBound) above = true;
    if (at60 && *at60 > kBound) above = true;
    if (!at60) decided = false;
  }
  if (*t_end < kPaperEnd_s && *t_end >= kScrewLinearFrom_s) out.note = "60 s value extrapolated";
  if (above) {
    out.verdict = Verdict::Fails;
  } else if (decided) {
    out.verdict = Verdict::Holds;
  } else {
    out.verdict = Verdict::Inconclusive;
    out.note = "runs shorter than 10 s do not reach the linear regime";
  }
  gate_on_length(out, screw);
  return out;
}

Outcome kneading_reach_09(const Studies& s) {
  const Lookup l = lookup(s, "fig09", "geometry.element", {scene::Element::Kneading});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const RunData& knead = *l.runs[0];
  const auto t_end = end_time(knead);
  if (!t_end) return with_verdict(Verdict::NotRun, "no <M>(t) curves");
  constexpr double kLevel = 0.9 - 0.1;
  Outcome out;
  bool decided = true, holds = true;
  const std::pair<Volume, double> checks[] = {{Volume::Two, kKneadingAxialSaturation_s},
                                              {Volume::One, kPaperEnd_s}};
  for (const auto& [v, t] : checks) {
    const Curve& c = *curve_of(knead, v);
    const auto at = m_at(c, std::min(t, *t_end));
    out.measured["m_" + word(v)] = num(at);
    out.measured["t_" + word(v) + "_s"] = std::min(t, *t_end);
    append(out.summary, label(v) + " <M>(" + fmt(std::min(t, *t_end)) + " s) " + fmt(at));
    if (!at) return with_verdict(Verdict::NotRun, "no <M>(t) curves");
    if (*at >= kLevel) continue;
    if (*t_end >= t) {
      holds = false;
    } else {
      decided = false;
    }
  }
  out.verdict = !holds ? Verdict::Fails : decided ? Verdict::Holds : Verdict::Inconclusive;
  if (!decided && holds) out.note = "the run ends before the paper's time";
  gate_on_length(out, knead);
  return out;
}

namespace {

// "Volume `faster` mixes clearly faster than the other" on one run of `study`.
Outcome volume_dominant(const Studies& s, const std::string& study, scene::Element element,
                        bool axial) {
  const Lookup l = lookup(s, study, "geometry.element", {json(element)});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const Rates r = rates_of(l.runs);
  if (!r.ok()) return r.failure();
  Outcome out;
  out.measured = {{"rate_one_1_s", r.one[0]}, {"rate_two_1_s", r.two[0]}};
  out.summary = describe(element) + " k V1 " + fmt(r.one[0]) + " vs V2 " + fmt(r.two[0]) + " 1/s";
  const double fast = axial ? r.two[0] : r.one[0], slow = axial ? r.one[0] : r.two[0];
  out.verdict = fast > (1 + kRelativeSlack) * slow ? Verdict::Holds : Verdict::Fails;
  return out;
}

}  // namespace

Outcome kneading_axial_dominant(const Studies& s) {
  return volume_dominant(s, "fig09", scene::Element::Kneading, true);
}

Outcome combined_cross_faster(const Studies& s) {
  return volume_dominant(s, "fig05", scene::Element::Combined, false);
}

Outcome combined_v2_lower_early(const Studies& s) {
  const Lookup l = lookup(s, "fig05", "geometry.element", {scene::Element::Combined});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const auto g1 = gain_at(*l.runs[0], Volume::One, kCombinedEarly_s);
  const auto g2 = gain_at(*l.runs[0], Volume::Two, kCombinedEarly_s);
  Outcome out;
  out.measured = {{"gain_5s_one", num(g1)}, {"gain_5s_two", num(g2)}};
  out.summary = "gain at 5 s: V1 " + fmt(g1) + ", V2 " + fmt(g2);
  if (!g1 || !g2) {
    out.verdict = Verdict::Inconclusive;
    out.note = "the run ends before 5 s";
    return out;
  }
  out.verdict = *g1 > 0 && *g2 <= 0.5 * *g1 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome pitch_increases_mixing(const Studies& s) {
  return increases_with(s, "fig10", "geometry.lead_mm", kLeads_mm, true, true);
}

Outcome pitch_axial_stronger(const Studies& s) {
  const SweepChange c = sweep_change(s, "fig10", "geometry.lead_mm", kLeads_mm);
  if (c.failure) return *c.failure;
  Outcome out = change_shown(c, "leads");
  out.verdict = ordered(c.two, c.one, kRelativeChangeSlack);
  if (out.verdict == Verdict::Inconclusive) out.note = "within the slack of 0.05";
  return out;
}

namespace {

// Both volumes' rates of fig11 at `staggers`, shown and measured; nullopt with `failure` set
// when they cannot be had.
std::optional<Rates> stagger_rates(const Studies& s, const std::vector<json>& staggers,
                                   Outcome& out) {
  const Lookup l = lookup(s, "fig11", "geometry.stagger_deg", staggers);
  if (!l.ok()) {
    out = with_verdict(Verdict::NotRun, l.missing);
    return std::nullopt;
  }
  Rates r = rates_of(l.runs);
  if (!r.ok()) {
    out = r.failure();
    return std::nullopt;
  }
  out.measured = {{"rate_one_1_s", keyed(staggers, r.one)}, {"rate_two_1_s", keyed(staggers, r.two)}};
  out.summary = series("V1 k", staggers, r.one) + "; " + series("V2 k", staggers, r.two);
  return r;
}

}  // namespace

Outcome stagger_30_best(const Studies& s) {
  Outcome out;
  const auto r = stagger_rates(s, {30, 45, 60}, out);
  if (!r) return out;
  bool holds = true;
  for (std::size_t i = 1; i < r->one.size(); ++i) {
    holds = holds && r->one[0] >= (1 - kRelativeSlack) * r->one[i] &&
            r->two[0] >= (1 - kRelativeSlack) * r->two[i];
  }
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome stagger_90_anisotropic(const Studies& s) {
  constexpr double kMuch = 0.2;
  Outcome out;
  const auto r = stagger_rates(s, {30, 90}, out);
  if (!r) return out;
  const bool holds = r->one[1] >= (1 + kMuch) * r->one[0] && r->two[1] <= (1 - kMuch) * r->two[0];
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome gap_increases_screw_mixing(const Studies& s) {
  return increases_with(s, "fig13", "geometry.gap_mm", kGaps_mm, true, true);
}

Outcome gap_increases_kneading_cross(const Studies& s) {
  return increases_with(s, "fig12", "geometry.gap_mm", kGaps_mm, true, false);
}

Outcome gap_kneading_axial_weak(const Studies& s) {
  const SweepChange c = sweep_change(s, "fig12", "geometry.gap_mm", kGaps_mm);
  if (c.failure) return *c.failure;
  Outcome out = change_shown(c, "gaps");
  out.verdict = std::abs(c.two) <= std::max(0.5 * c.one, 0.1) ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome gap_effect_larger_for_screws(const Studies& s) {
  const SweepChange screw = sweep_change(s, "fig13", "geometry.gap_mm", kGaps_mm);
  if (screw.failure) return *screw.failure;
  const SweepChange knead = sweep_change(s, "fig12", "geometry.gap_mm", kGaps_mm);
  if (knead.failure) return *knead.failure;
  Outcome out;
  Verdict verdict = Verdict::Holds;
  for (Volume v : kVolumes) {
    const double rs = v == Volume::One ? screw.one : screw.two;
    const double rk = v == Volume::One ? knead.one : knead.two;
    out.measured["screw_relative_change_" + word(v)] = rs;
    out.measured["kneading_relative_change_" + word(v)] = rk;
    append(out.summary, label(v) + " screw " + fmt(rs) + " vs kneading " + fmt(rk));
    verdict = worse(verdict, ordered(rs, rk, kRelativeChangeSlack));
  }
  out.verdict = verdict;
  if (out.verdict == Verdict::Inconclusive) out.note = "within the slack of 0.05";
  return out;
}

Outcome gap_stronger_cross_channel(const Studies& s) {
  const SweepChange screw = sweep_change(s, "fig13", "geometry.gap_mm", kGaps_mm);
  if (screw.failure) return *screw.failure;
  const SweepChange knead = sweep_change(s, "fig12", "geometry.gap_mm", kGaps_mm);
  if (knead.failure) return *knead.failure;
  Outcome out;
  out.measured = {{"screw_relative_change_one", screw.one}, {"screw_relative_change_two", screw.two},
                  {"kneading_relative_change_one", knead.one},
                  {"kneading_relative_change_two", knead.two}};
  out.summary = "relative change of k over the gaps, V1 vs V2: screw " + fmt(screw.one) + " vs " +
                fmt(screw.two) + "; kneading " + fmt(knead.one) + " vs " + fmt(knead.two);
  out.verdict = worse(ordered(screw.one, screw.two, kRelativeChangeSlack),
                      ordered(knead.one, knead.two, kRelativeChangeSlack));
  if (out.verdict == Verdict::Inconclusive) out.note = "within the slack of 0.05";
  return out;
}

namespace {

// The slopes of both volumes of fig09's screw over [10 s, end], and over its two halves.
struct LinearSlopes {
  std::optional<double> whole[2], first[2], second[2];
  std::optional<Outcome> failure;
};

LinearSlopes screw_slopes(const Studies& s) {
  LinearSlopes out;
  const Lookup l = lookup(s, "fig09", "geometry.element", {scene::Element::Screw});
  if (!l.ok()) {
    out.failure = with_verdict(Verdict::NotRun, l.missing);
    return out;
  }
  const auto t_end = end_time(*l.runs[0]);
  if (!t_end) {
    out.failure = with_verdict(Verdict::NotRun, "no <M>(t) curves");
    return out;
  }
  const double mid = (kScrewLinearFrom_s + *t_end) / 2;
  for (int k = 0; k < 2; ++k) {
    const Curve& c = *curve_of(*l.runs[0], kVolumes[k]);
    out.whole[k] = slope_between(c, kScrewLinearFrom_s, *t_end);
    out.first[k] = slope_between(c, kScrewLinearFrom_s, mid);
    out.second[k] = slope_between(c, mid, *t_end);
  }
  return out;
}

}  // namespace

Outcome screws_linear_after_10s(const Studies& s) {
  const LinearSlopes sl = screw_slopes(s);
  if (sl.failure) return *sl.failure;
  constexpr double kLinearFactor = 1.3;
  Outcome out;
  bool holds = true;
  for (int k = 0; k < 2; ++k) {
    const Volume v = kVolumes[k];
    out.measured["slope_first_half_" + word(v) + "_1_s"] = num(sl.first[k]);
    out.measured["slope_second_half_" + word(v) + "_1_s"] = num(sl.second[k]);
    append(out.summary, label(v) + " slope " + fmt(sl.first[k]) + " then " + fmt(sl.second[k]) +
                            " 1/s");
    if (!sl.first[k] || !sl.second[k]) {
      out.verdict = Verdict::Inconclusive;
      out.note = "fewer than two samples in a half of [10 s, end]";
      return out;
    }
    const double a = *sl.first[k], b = *sl.second[k];
    holds = holds && a > 0 && b > 0 && std::max(a, b) <= kLinearFactor * std::min(a, b);
  }
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screws_axial_slightly_faster(const Studies& s) {
  const LinearSlopes sl = screw_slopes(s);
  if (sl.failure) return *sl.failure;
  Outcome out;
  out.measured = {{"slope_one_1_s", num(sl.whole[0])}, {"slope_two_1_s", num(sl.whole[1])}};
  out.summary = "slope over t >= 10 s: V2 " + fmt(sl.whole[1]) + " vs V1 " + fmt(sl.whole[0]) + " 1/s";
  if (!sl.whole[0] || !sl.whole[1]) {
    out.verdict = Verdict::Inconclusive;
    out.note = "fewer than two samples after 10 s";
    return out;
  }
  if (*sl.whole[0] <= 0) {
    out.verdict = Verdict::Fails;
    out.note = "Volume One does not mix after 10 s";
    return out;
  }
  const double ratio = *sl.whole[1] / *sl.whole[0];
  out.measured["ratio"] = ratio;
  out.summary += ": ratio " + fmt(ratio);
  if (ratio > 1 + kRelativeSlack && ratio <= 1.5) {
    out.verdict = Verdict::Holds;
  } else if (ratio >= 1 - kRelativeSlack && ratio <= 1 + kRelativeSlack) {
    out.verdict = Verdict::Inconclusive;
    out.note = "within the slack of 5 %";
  } else {
    out.verdict = Verdict::Fails;
  }
  return out;
}

}  // namespace twinmix::orchestrator::trends
