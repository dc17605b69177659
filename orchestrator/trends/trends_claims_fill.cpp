// The claims on partial fills (Figures 14-17) and on the combined impeller with a reversed
// kneading block (Figures 18-20).
#include <algorithm>
#include <cmath>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_evaluators.h"
#include "solver/scene/scene.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

const std::vector<json> kScrewFills = {0.25, 0.5, 0.75, 1.0};
const std::vector<json> kPartialScrewFills = {0.25, 0.5, 0.75};
// Figure 15a: the 25 % fill is faster "earlier on", the 75 % fill "after about 15 s".
constexpr double kEarly_s = 10, kLateFrom_s = 15;


struct FillRates {
  Rates rates;
  std::optional<Outcome> failure;
};

FillRates screw_fill_rates(const Studies& s) {
  FillRates out;
  const Lookup l = lookup(s, "fig15", "fluid.fill_fraction", kScrewFills);
  if (!l.ok()) {
    out.failure = with_verdict(Verdict::NotRun, l.missing);
    return out;
  }
  out.rates = rates_of(l.runs);
  if (!out.rates.ok()) out.failure = out.rates.failure();
  return out;
}

}  // namespace

Outcome partial_fills_faster_than_full(const Studies& s) {
  const FillRates f = screw_fill_rates(s);
  if (f.failure) return *f.failure;
  constexpr double kMuchFaster = 1.5;
  Outcome out;
  bool holds = true;
  for (Volume v : kVolumes) {
    const std::vector<double>& k = v == Volume::One ? f.rates.one : f.rates.two;
    std::vector<double> ratios;
    for (std::size_t i = 0; i + 1 < k.size(); ++i) {
      ratios.push_back(k.back() > 0 ? k[i] / k.back() : 0.0);
      holds = holds && k.back() > 0 && ratios.back() >= kMuchFaster;
    }
    out.measured["rate_" + word(v) + "_1_s"] = keyed(kScrewFills, k);
    out.measured["ratio_to_full_" + word(v)] = keyed(kPartialScrewFills, ratios);
    out.summary += std::string(out.summary.empty() ? "" : "; ") +
                   series(label(v) + " k / full", kPartialScrewFills, ratios);
  }
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screw_half_fill_best_cross(const Studies& s) {
  const FillRates f = screw_fill_rates(s);
  if (f.failure) return *f.failure;
  const std::vector<double>& k = f.rates.one;
  Outcome out;
  out.measured = {{"rate_one_1_s", keyed(kScrewFills, k)}};
  out.summary = series("V1 k", kScrewFills, k);
  bool holds = true;
  for (double other : k) holds = holds && k[1] >= (1 - kRelativeSlack) * other;
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome fill25_early_fill75_late(const Studies& s) {
  const Lookup l = lookup(s, "fig15", "fluid.fill_fraction", {0.25, 0.75});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const RunData &q25 = *l.runs[0], &q75 = *l.runs[1];
  const auto g25 = gain_at(q25, Volume::One, kEarly_s), g75 = gain_at(q75, Volume::One, kEarly_s);
  const auto t_end = end_time(q25);
  std::optional<double> s25, s75;
  if (t_end && curve_of(q25, Volume::One) && curve_of(q75, Volume::One)) {
    s25 = slope_between(*curve_of(q25, Volume::One), kLateFrom_s, *t_end);
    s75 = slope_between(*curve_of(q75, Volume::One), kLateFrom_s, *t_end);
  }
  Outcome out;
  out.measured = {{"gain_10s_25", num(g25)}, {"gain_10s_75", num(g75)},
                  {"slope_after_15s_25_1_s", num(s25)}, {"slope_after_15s_75_1_s", num(s75)}};
  out.summary = "V1 gain at 10 s: 25 % " + fmt(g25) + " vs 75 % " + fmt(g75) +
                "; slope after 15 s: 75 % " + fmt(s75) + " vs 25 % " + fmt(s25) + " 1/s";
  if (!g25 || !g75 || !s25 || !s75) {
    out.verdict = Verdict::Inconclusive;
    out.note = "the runs end before 15 s and two samples after it";
    return out;
  }
  constexpr double kMuchFaster = 1.2;
  const bool early = *g25 > 0 && *g25 >= kMuchFaster * std::max(*g75, 0.0);
  const bool late = *s75 > 0 && *s75 >= (1 + kRelativeSlack) * std::max(*s25, 0.0);
  out.verdict = early && late ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome screw_partial_axial_3x(const Studies& s) {
  const FillRates f = screw_fill_rates(s);
  if (f.failure) return *f.failure;
  const std::vector<double>& k = f.rates.two;
  const double full = k.back();
  Outcome out;
  bool holds = full > 0;
  std::vector<double> ratios;
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    ratios.push_back(full > 0 ? k[i] / full : 0.0);
    holds = holds && ratios.back() >= 1.5 && ratios.back() <= 6.0;
  }
  out.measured = {{"rate_two_1_s", keyed(kScrewFills, k)},
                  {"ratio_to_full", keyed(kPartialScrewFills, ratios)}};
  out.summary = series("V2 k / full", kPartialScrewFills, ratios);
  out.verdict = holds ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome kneading_fill_time_ratio(const Studies& s, Volume volume, double fill,
                                 double lo, double hi) {
  const Lookup l = lookup(s, "fig17", "fluid.fill_fraction", {fill, 1.0});
  if (!l.ok()) return with_verdict(Verdict::NotRun, l.missing);
  const auto t_fill = time_to(*l.runs[0], volume, 0.9), t_full = time_to(*l.runs[1], volume, 0.9);
  Outcome out;
  out.measured = {{"t09_fill_s", num(t_fill)}, {"t09_full_s", num(t_full)}};
  out.summary = "t(0.9) " + label(volume) + " " + fmt(t_fill) + " s vs full " + fmt(t_full) + " s";
  if (!t_fill || !t_full) {
    out.verdict = Verdict::Inconclusive;
    out.note = "<M> = 0.9 not reached by t = " + fmt(end_time(*l.runs[1])) + " s";
    return out;
  }
  const double ratio = *t_fill / *t_full;
  out.measured["ratio"] = ratio;
  out.summary += ": ratio " + fmt(ratio);
  out.verdict = ratio >= lo && ratio <= hi ? Verdict::Holds : Verdict::Fails;
  return out;
}

namespace {

// The fig20 runs are told apart by the kneading section's stagger.
const RunData* fig20_run(const StudyData& study, double stagger) {
  for (const auto& run : study.runs) {
    for (const auto& section : scene_value(run.scene, "geometry.sections")) {
      if (section.value("element", "") == scene::word(scene::Element::Kneading) && section.contains("stagger_deg") &&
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

// Mean fill fraction over the bins inside the kneading section, averaged over the outputs of the
// last third of the run (the paper's "steady state fluid distribution").
std::optional<double> kneading_fill(const RunData& run) {
  const json& profile = run.diagnostics.value("fill_profile", json::object());
  if (!profile.contains("z_mm") || !profile.contains("fraction") || !profile.contains("t_s")) {
    return std::nullopt;
  }
  double z0 = 0, z1 = 0;
  for (const auto& span : section_spans(run)) {
    if (span.element == scene::word(scene::Element::Kneading)) z0 = span.z0_mm, z1 = span.z1_mm;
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

}  // namespace

Outcome reversed_block_halves_t08(const Studies& s) {
  const HandedRuns h = handed_runs(s);
  if (!h.missing.empty()) return with_verdict(Verdict::NotRun, h.missing);
  const auto tf = time_to(*h.forward, Volume::One, 0.8), tr = time_to(*h.reversed, Volume::One, 0.8);
  Outcome out;
  out.measured = {{"t08_forward_s", num(tf)}, {"t08_reversed_s", num(tr)}};
  out.summary = "t(0.8) V1: -30 " + fmt(tr) + " s vs +30 " + fmt(tf) + " s";
  if (!tf || !tr) {
    out.verdict = Verdict::Inconclusive;
    out.note = "<M> = 0.8 not reached by t = " + fmt(end_time(*h.forward)) + " s";
    return out;
  }
  const double ratio = *tr / *tf;
  out.measured["ratio"] = ratio;
  out.summary += ": ratio " + fmt(ratio);
  out.verdict = ratio >= 0.35 && ratio <= 0.7 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome reversed_axial_smaller_gain(const Studies& s) {
  const HandedRuns h = handed_runs(s);
  if (!h.missing.empty()) return with_verdict(Verdict::NotRun, h.missing);
  const Rates r = rates_of({h.forward, h.reversed});
  if (!r.ok()) return r.failure();
  Outcome out;
  if (r.one[0] <= 0 || r.two[0] <= 0) {
    out.verdict = Verdict::Fails;
    out.note = "the forward block does not mix";
    return out;
  }
  const double up1 = r.one[1] / r.one[0] - 1, up2 = r.two[1] / r.two[0] - 1;
  out.measured = {{"improvement_one", up1}, {"improvement_two", up2}};
  out.summary = "k(-30) / k(+30) - 1: V2 " + fmt(up2) + " vs V1 " + fmt(up1);
  out.verdict = up2 > 0 && up2 <= 0.5 * up1 ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome reversed_block_builds_up(const Studies& s) {
  const HandedRuns h = handed_runs(s);
  if (!h.missing.empty()) return with_verdict(Verdict::NotRun, h.missing);
  const auto ff = kneading_fill(*h.forward), fr = kneading_fill(*h.reversed);
  if (!ff || !fr) return with_verdict(Verdict::NotRun, "fig20 runs have no fill profile");
  constexpr double kBuildUp = 0.05;
  Outcome out;
  out.measured = {{"kneading_fill_forward", *ff}, {"kneading_fill_reversed", *fr}};
  out.summary = "kneading-section fill: -30 " + fmt(*fr) + " vs +30 " + fmt(*ff);
  out.verdict = *fr >= *ff + kBuildUp ? Verdict::Holds : Verdict::Fails;
  return out;
}

Outcome no_fluid_in_clearances(const Studies& s) {
  const Lookup screws = lookup(s, "fig15", "fluid.fill_fraction", kPartialScrewFills);
  if (!screws.ok()) return with_verdict(Verdict::NotRun, screws.missing);
  const Lookup blocks = lookup(s, "fig17", "fluid.fill_fraction", {0.8, 0.9});
  if (!blocks.ok()) return with_verdict(Verdict::NotRun, blocks.missing);
  constexpr double kEmpty = 0.1;
  std::vector<const RunData*> runs = screws.runs;
  runs.insert(runs.end(), blocks.runs.begin(), blocks.runs.end());
  Outcome out;
  double largest = 0;
  for (const RunData* run : runs) {
    const json v = run->diagnostics.value("clearances", json::object())
                       .value("tip_fluid_fraction_mean", json());
    if (!v.is_number()) {
      return with_verdict(Verdict::NotRun,
                          "the runs record no clearance analysis (diagnostics.clearances)");
    }
    largest = std::max(largest, v.get<double>());
  }
  out.measured = {{"largest_tip_fluid_fraction", largest}};
  out.summary = "largest time-mean fluid fraction of the tip clearances " + fmt(largest);
  out.verdict = largest <= kEmpty ? Verdict::Holds : Verdict::Fails;
  return out;
}

}  // namespace twinmix::orchestrator::trends
