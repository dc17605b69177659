// The trend checker (orchestrator/trends/trends.h) on a synthetic store whose curves and
// diagnostics are made by hand, so that each verdict is known: the paper's claims.
#include "orchestrator/trends/trends.h"

#include <gtest/gtest.h>

#include "tests/orchestrator/trends_support.h"

namespace twinmix::orchestrator {
namespace {

using namespace trends_testing;
using testing::TempDir;

// The rate measure of docs/trends.md ("Rules"): an exponential approach 25 % slower shows as
// 0.75 x the fitted rate, where the mean gain of the old checker shows it as about 0.95 x.
TEST(TrendData, FittedRateSeesA25PercentSlowerApproachThatTheMeanGainFlattens) {
  const Curve fast = curve_of(approach(0.1, 0.4), 30), slow = curve_of(approach(0.1, 0.3), 30);
  const double rate_ratio = *trends::fitted_rate(slow) / *trends::fitted_rate(fast);
  const double gain_ratio = *trends::mean_gain(slow) / *trends::mean_gain(fast);
  EXPECT_NEAR(*trends::fitted_rate(fast), 0.4, 1e-9);
  EXPECT_NEAR(rate_ratio, 0.75, 1e-9);
  EXPECT_GT(gain_ratio, 0.93);  // the saturation the fitted rate removes
  // Far from saturation a linear rise gives its slope over 1 - <M>(0), to first order.
  EXPECT_NEAR(*trends::fitted_rate(curve_of(ramp(0.05, 0.11, 60), 60)), 0.001 / 0.95, 5e-5);
  // A curve past the ceiling at its first sample has no rate.
  EXPECT_FALSE(trends::fitted_rate(curve_of(approach(0.1, 20), 30)));
  // Least-squares slope over a window.
  EXPECT_NEAR(*trends::slope_between(curve_of(ramp(0.1, 0.7, 60), 60), 10, 40), 0.01, 1e-12);
}

// fig09 as the paper describes it: screws slow, linear after 10 s with Volume Two slightly
// faster, conveying with a nearly uniform axial velocity; the kneading block fast, axial, with a
// rapid backflow and the speeds and FTLE of Figure 6.
void fig09(Store& store, bool paper_like, double t_end = 60, double length_mm = 2.25) {
  run_study(store, "fig09", "smoke", [&](const json& scene) {
    const bool screw = scene["geometry"]["element"] == "screw";
    if (paper_like) {
      return screw ? result(ramp(0.05, 0.100, 60), ramp(0.05, 0.106, 60), t_end,
                            section({12, 0.15, 4.0, 2.0, 1.0}), length_mm)
                   : result(approach(0.05, 0.04), approach(0.05, 0.12), t_end,
                            section({36, 0.7, 0.5, 8.0, -6.0}), length_mm);
    }
    // The opposite: a screw that mixes fast and saturates, with a swirling, variable flow; a
    // kneading block that mixes slowly, across faster than along, and has no backflow.
    return screw ? result(approach(0.05, 0.04), approach(0.05, 0.12), t_end,
                          section({36, 0.7, 0.5, 8.0, -6.0}), length_mm)
                 : result(ramp(0.05, 0.106, 60), ramp(0.05, 0.100, 60), t_end,
                          section({12, 0.15, 4.0, 2.0, 1.0}), length_mm);
  });
}

const std::vector<std::string> kFig09Claims = {
    "kneading_faster_than_screws", "screws_below_0.11",       "kneading_reach_0.9",
    "kneading_axial_dominant",     "screws_linear_after_10s", "screws_axial_slightly_faster",
    "kneading_speed_3x_screw",     "kneading_peak_36_mm_s",   "ftle_screw_vs_kneading",
    "screws_convey_plus_z",        "screw_axial_homogeneous", "kneading_backflow_fast"};

TEST(Trends, PaperLikeFig09HoldsAndTheOppositeFails) {
  TempDir dir;
  {
    Store store(dir / "good.db");
    fig09(store, true);
    const json report = evaluate_trends(store, "smoke");
    expect_verdicts(report, kFig09Claims, Verdict::Holds);
    EXPECT_NEAR(row(report, "kneading_speed_3x_screw")["measured"]["ratio"].get<double>(), 3.0, 1e-12);
    EXPECT_NEAR(row(report, "kneading_axial_dominant")["measured"]["rate_two_1_s"].get<double>(),
                0.12, 1e-3);
    EXPECT_EQ(verdict(report, "pitch_increases_mixing"), Verdict::NotRun);
    EXPECT_EQ(report["counts"]["not run"].get<int>() + report["counts"]["holds"].get<int>() +
                  report["counts"]["fails"].get<int>() + report["counts"]["inconclusive"].get<int>(),
              int(report["claims"].size()));
    EXPECT_GE(report["claims"].size(), 35u);
  }
  Store store(dir / "bad.db");
  fig09(store, false);
  expect_verdicts(evaluate_trends(store, "smoke"), kFig09Claims, Verdict::Fails);
}

TEST(Trends, LevelsOfMAreDecidedOnlyAtThePapersMixingLength) {
  TempDir dir;
  Store store(dir / "s.db");
  fig09(store, true, 60, 9.0);
  const json report = evaluate_trends(store, "smoke");
  for (const std::string id : {"screws_below_0.11", "kneading_reach_0.9"}) {
    EXPECT_EQ(verdict(report, id), Verdict::Inconclusive) << row(report, id).dump();
    EXPECT_NE(row(report, id)["note"].get<std::string>().find("L = 9 mm"), std::string::npos);
  }
  EXPECT_EQ(verdict(report, "kneading_axial_dominant"), Verdict::Holds);  // a rate: L-free
}

TEST(Trends, ClaimsBelowTheirMinimumWindowAreInconclusiveWhicheverWayTheyPoint) {
  TempDir dir;
  for (const bool paper_like : {true, false}) {
    Store store(dir / (paper_like ? "good.db" : "bad.db"));
    fig09(store, paper_like, 6);
    const json report = evaluate_trends(store, "smoke");
    for (const std::string id : {"kneading_faster_than_screws", "kneading_axial_dominant",
                                 "kneading_speed_3x_screw", "screws_convey_plus_z",
                                 "screws_linear_after_10s"}) {
      const json& r = row(report, id);
      EXPECT_EQ(r["verdict"], Verdict::Inconclusive) << r.dump();
      EXPECT_NE(r["note"].get<std::string>().find("minimum window"), std::string::npos) << r.dump();
      EXPECT_FALSE(r["summary"].get<std::string>().empty()) << "the numbers are still shown";
      EXPECT_DOUBLE_EQ(r["shortest_run_s"].get<double>(), 6);
    }
  }
  Store ten(dir / "ten.db");
  fig09(ten, true, 10);
  const json report = evaluate_trends(ten, "smoke");
  EXPECT_EQ(verdict(report, "kneading_axial_dominant"), Verdict::Holds);  // W = 10 s
  EXPECT_EQ(verdict(report, "screws_linear_after_10s"), Verdict::Inconclusive);  // W = 20 s
}

TEST(Trends, FtleIsReadAsThePapersEquation11) {
  TempDir dir;
  Store store(dir / "s.db");
  // Sections that hold only the singular-value FTLE (runs before issue 21) decide nothing.
  run_study(store, "fig09", "smoke", [](const json&) {
    return result(0.3, 0.5, 60,
                  {{"sections", {{{"z_mm", 37.5}, {"ftle_max_1_s", 0.1}, {"peak_in_plane_speed_mm_s", 1.0}}}}});
  });
  EXPECT_EQ(verdict(evaluate_trends(store, "smoke"), "ftle_screw_vs_kneading"), Verdict::NotRun);
}

// fig10: rates rise with the lead (V2 dips by 2 %, within the 5 % slack), and the axial rate's
// relative change is `axial_extra` above the cross-channel one's.
void fig10(Store& store, double v1_rise, double v2_rise) {
  run_study(store, "fig10", "smoke", [=](const json& scene) {
    const double lead = scene["geometry"]["lead_mm"].get<double>();
    const double x = (lead - 37.5) / 37.5;  // 0, 1/3, 1
    const double dip = lead == 50 ? 0.98 : 1.0;
    return result(approach(0.1, 0.02 * (1 + v1_rise * x)),
                  approach(0.1, 0.03 * (1 + v2_rise * x) * dip), 12);
  });
}

TEST(Trends, SweepsAreMonotoneWithinTheSlackAndOrderingsHaveAnInconclusiveBand) {
  TempDir dir;
  {
    Store store(dir / "a.db");
    fig10(store, 0.3, 0.5);  // axial relative change 0.5 vs 0.3: stronger beyond 0.05
    const json report = evaluate_trends(store, "smoke");
    EXPECT_EQ(verdict(report, "pitch_increases_mixing"), Verdict::Holds) << row(report, "pitch_increases_mixing");
    EXPECT_EQ(verdict(report, "pitch_axial_stronger"), Verdict::Holds) << row(report, "pitch_axial_stronger");
  }
  {
    Store store(dir / "b.db");
    fig10(store, 0.3, 0.32);  // within the slack
    EXPECT_EQ(verdict(evaluate_trends(store, "smoke"), "pitch_axial_stronger"), Verdict::Inconclusive);
  }
  {
    Store store(dir / "c.db");
    fig10(store, 0.5, 0.3);
    EXPECT_EQ(verdict(evaluate_trends(store, "smoke"), "pitch_axial_stronger"), Verdict::Fails);
  }
  Store falling(dir / "f.db");
  fig10(falling, -0.3, 0.5);
  EXPECT_EQ(verdict(evaluate_trends(falling, "smoke"), "pitch_increases_mixing"), Verdict::Fails);
}

// fig12 (kneading) and fig13 (screws) over the gaps 1, 1.5, 3 mm: each volume's rate grows by the
// given relative change from the first gap to the last.
void gap_sweeps(Store& store, double screw_one, double screw_two, double knead_one,
                double knead_two) {
  for (const std::string name : {"fig12", "fig13"}) {
    const bool screws = name == "fig13";
    run_study(store, name, "smoke", [=](const json& scene) {
      const double x = (scene["geometry"]["gap_mm"].get<double>() - 1.0) / 2.0;
      const double r1 = screws ? screw_one : knead_one, r2 = screws ? screw_two : knead_two;
      return result(approach(0.1, 0.02 * (1 + r1 * x)), approach(0.1, 0.03 * (1 + r2 * x)), 12);
    });
  }
}

TEST(Trends, GapClaimsOrderRelativeChangesWithSlack) {
  TempDir dir;
  {
    Store store(dir / "paper.db");  // screws gain more; cross-channel more than axial; kneading
    gap_sweeps(store, 0.6, 0.4, 0.3, 0.02);  // axial nearly flat
    const json report = evaluate_trends(store, "smoke");
    expect_verdicts(report, {"gap_increases_screw_mixing", "gap_increases_kneading_cross",
                             "gap_kneading_axial_weak", "gap_effect_larger_for_screws",
                             "gap_stronger_cross_channel"},
                    Verdict::Holds);
  }
  {
    Store store(dir / "close.db");  // the screws' V2 change equals the kneading block's (+-0.02)
    gap_sweeps(store, 0.6, 0.04, 0.3, 0.02);
    const json report = evaluate_trends(store, "smoke");
    EXPECT_EQ(verdict(report, "gap_effect_larger_for_screws"), Verdict::Inconclusive)
        << row(report, "gap_effect_larger_for_screws");
  }
  {
    Store store(dir / "falling.db");  // every rate falls with the gap (by a quarter), both elements
    gap_sweeps(store, -0.25, -0.25, -0.25, 0.02);
    const json report = evaluate_trends(store, "smoke");
    expect_verdicts(report, {"gap_increases_screw_mixing", "gap_increases_kneading_cross"},
                    Verdict::Fails);
  }
  {
    Store store(dir / "axial_falls.db");  // the screws' cross-channel rate grows, its axial falls
    gap_sweeps(store, 0.6, -0.25, 0.3, 0.02);
    EXPECT_EQ(verdict(evaluate_trends(store, "smoke"), "gap_increases_screw_mixing"), Verdict::Fails);
  }
  Store store(dir / "opposite.db");  // kneading gains more, axially more than across
  gap_sweeps(store, 0.1, 0.3, 0.4, 0.6);
  const json report = evaluate_trends(store, "smoke");
  expect_verdicts(report, {"gap_kneading_axial_weak", "gap_effect_larger_for_screws",
                           "gap_stronger_cross_channel"},
                  Verdict::Fails);
}

TEST(Trends, CombinedImpellerCrossChannelFasterAndVolumeTwoLateStarting) {
  TempDir dir;
  {
    Store store(dir / "a.db");
    // Volume Two waits 5 s in the screws, then mixes; Volume One mixes from the start, faster.
    run_study(store, "fig05", "smoke", [](const json&) {
      return result(approach(0.1, 0.05),
                    [](double t) { return t < 5 ? 0.1 : 1 - 0.9 * std::exp(-0.02 * (t - 5)); }, 20);
    });
    const json report = evaluate_trends(store, "smoke");
    expect_verdicts(report, {"combined_cross_faster", "combined_v2_lower_early"}, Verdict::Holds);
  }
  Store store(dir / "b.db");
  run_study(store, "fig05", "smoke",
            [](const json&) { return result(approach(0.1, 0.02), approach(0.1, 0.05), 20); });
  expect_verdicts(evaluate_trends(store, "smoke"),
                  {"combined_cross_faster", "combined_v2_lower_early"}, Verdict::Fails);
}

TEST(Trends, StaggerClaimsOnRates) {
  TempDir dir;
  auto fig11 = [&](const std::string& db, bool paper_like) {
    Store store(dir / db);
    run_study(store, "fig11", "smoke", [=](const json& scene) {
      const double b = scene["geometry"]["stagger_deg"].get<double>();
      if (!paper_like) return result(approach(0.1, 0.02 + b * 1e-4), approach(0.1, 0.03 + b * 1e-4), 12);
      if (b == 90) return result(approach(0.1, 0.04), approach(0.1, 0.015), 12);
      return result(approach(0.1, 0.03 - b * 1e-4), approach(0.1, 0.05 - b * 1e-4), 12);
    });
    return evaluate_trends(store, "smoke");
  };
  expect_verdicts(fig11("a.db", true), {"stagger_30_best", "stagger_90_anisotropic"}, Verdict::Holds);
  expect_verdicts(fig11("b.db", false), {"stagger_30_best", "stagger_90_anisotropic"}, Verdict::Fails);
}

// fig15 as the paper has it: every partial fill much faster than the full fill (about 3 x
// axially), 50 % the fastest across, 25 % fast early and slow later, 75 % the reverse.
RunResult fig15_point(double fill, bool paper_like) {
  if (!paper_like) return result(approach(0.05, 0.01 * (2 - fill)), approach(0.05, 0.02), 40);
  if (fill == 1.0) return result(ramp(0.05, 0.25, 40), approach(0.05, 0.01), 40);
  const Shape two = approach(0.05, 0.03);
  if (fill == 0.5) return result(approach(0.05, 0.03), two, 40);
  if (fill == 0.25) {  // fast to 10 s, then slow
    return result([](double t) { return t < 10 ? 0.05 + 0.02 * t : 0.25 + 0.002 * (t - 10); }, two, 40);
  }
  return result([](double t) { return t < 15 ? 0.05 + 0.01 * t : 0.2 + 0.015 * (t - 15); }, two, 40);
}

const std::vector<std::string> kFig15Claims = {"partial_fills_faster_than_full",
                                               "screw_half_fill_best_cross",
                                               "fill25_early_fill75_late", "screw_partial_axial_3x"};

TEST(Trends, ScrewFillClaimsHoldOnPaperLikeCurvesAndFailOtherwise) {
  TempDir dir;
  for (const bool paper_like : {true, false}) {
    Store store(dir / (paper_like ? "a.db" : "b.db"));
    run_study(store, "fig15", "smoke", [=](const json& scene) {
      return fig15_point(scene["fluid"]["fill_fraction"].get<double>(), paper_like);
    });
    expect_verdicts(evaluate_trends(store, "smoke"), kFig15Claims,
                    paper_like ? Verdict::Holds : Verdict::Fails);
  }
}

TEST(Trends, TimesToThresholdGiveRatiosOrInconclusive) {
  TempDir dir;
  Store store(dir / "s.db");
  // Ramps from 0.1: t(0.9) = 0.8 / slope. Full: 1.0 at 60 s -> 53.3 s; 80 %: 42.7 s (0.8 x);
  // 90 %: 1.0 at 62 s -> 55.1 s (1.03 x). Axially: full 0.95 at 30 s -> 28.2 s; 80 % 0.86 x;
  // 90 % 0.97 x.
  run_study(store, "fig17", "smoke", [](const json& scene) {
    const double fill = scene["fluid"]["fill_fraction"].get<double>();
    const double end = fill == 0.8 ? 1.225 : fill == 0.9 ? 0.9710 : 1.0;
    const double axial = fill == 0.8 ? 30 * 0.86 : fill == 0.9 ? 30 * 0.97 : 30;
    return result(ramp(0.1, end, 60), ramp(0.1, 0.95, axial), 60);
  });
  const json report = evaluate_trends(store, "smoke");
  expect_verdicts(report, {"kneading_80_sooner", "kneading_90_as_full", "kneading_80_axial_16pct",
                           "kneading_90_axial_marginal"},
                  Verdict::Holds);
  EXPECT_NEAR(row(report, "kneading_80_sooner")["measured"]["ratio"].get<double>(), 1.0 / 1.25, 0.01);

  Store opposite(dir / "o.db");  // the partial fills slower than the full fill
  run_study(opposite, "fig17", "smoke", [](const json& scene) {
    const double fill = scene["fluid"]["fill_fraction"].get<double>();
    return fill == 1.0 ? result(ramp(0.1, 1.0, 40), ramp(0.1, 0.95, 30), 60)
                       : result(ramp(0.1, 1.0, 55), ramp(0.1, 0.95, 40), 60);
  });
  expect_verdicts(evaluate_trends(opposite, "smoke"),
                  {"kneading_80_sooner", "kneading_90_as_full", "kneading_80_axial_16pct",
                   "kneading_90_axial_marginal"},
                  Verdict::Fails);

  Store slow(dir / "slow.db");
  run_study(slow, "fig17", "smoke", [](const json&) { return result(0.5, 0.5, 20); });
  EXPECT_EQ(verdict(evaluate_trends(slow, "smoke"), "kneading_80_sooner"), Verdict::Inconclusive);
}

TEST(Trends, ReversedBlockBuildUpTimeAndAxialGain) {
  TempDir dir;
  for (const bool paper_like : {true, false}) {
    Store store(dir / (paper_like ? "a.db" : "b.db"));
    run_study(store, "fig20", "smoke", [=](const json& scene) {
      const bool reversed = scene["geometry"]["sections"][1]["stagger_deg"] == -30;
      // 42 bins of 6.25 mm; the kneading block is 68.75 <= z < 193.75 (bins 11..30).
      json z = json::array(), row = json::array();
      for (int b = 0; b < 42; ++b) {
        z.push_back(6.25 * (b + 0.5));
        const bool kneading = b >= 11 && b <= 30;
        row.push_back(reversed && paper_like ? (kneading ? 0.8 : 0.2) : 0.5);
      }
      json profile = {{"z_mm", z}, {"t_s", {0.0, 1.0}}, {"fraction", {row, row}}};
      // V1: the reversed block twice as fast (t(0.8) halved); V2: 20 % faster (paper) or 2.5 x.
      const double k1 = reversed && paper_like ? 0.1 : 0.05;
      const double k2 = reversed ? (paper_like ? 0.036 : 0.075) : 0.03;
      return result(approach(0.1, k1), approach(0.1, k2), 60, {{"fill_profile", profile}});
    });
    expect_verdicts(evaluate_trends(store, "smoke"),
                    {"reversed_block_builds_up", "reversed_block_halves_t08",
                     "reversed_axial_smaller_gain"},
                    paper_like ? Verdict::Holds : Verdict::Fails);
  }
}

TEST(Trends, NoFluidInTheClearancesNeedsTheClearanceAnalysis) {
  TempDir dir;
  auto report_with = [&](const std::string& db, const json& clearances) {
    Store store(dir / db);
    for (const std::string name : {"fig15", "fig17"}) {
      run_study(store, name, "smoke", [&](const json&) {
        json d = json::object();
        if (!clearances.is_null()) d["clearances"] = clearances;
        return result(0.5, 0.5, 10, d);
      });
    }
    return evaluate_trends(store, "smoke");
  };
  EXPECT_EQ(verdict(report_with("none.db", nullptr), "no_fluid_in_clearances"), Verdict::NotRun);
  EXPECT_EQ(verdict(report_with("dry.db", {{"tip_fluid_fraction_mean", 0.02}}), "no_fluid_in_clearances"),
            Verdict::Holds);
  EXPECT_EQ(verdict(report_with("wet.db", {{"tip_fluid_fraction_mean", 0.4}}), "no_fluid_in_clearances"),
            Verdict::Fails);
}

// Figure 6 is cut through the combined impeller (the paper's section 5). Where fig05's tier cuts
// a plane through a screw section and one through its kneading block, the six flow claims read
// those planes and rest on that run's density; a tier whose fig05 has no planes reads fig09's
// isolated elements, as before.
TEST(Trends, Figure6ClaimsReadTheCombinedImpellersPlanesWhereItsTierHasThem) {
  const std::vector<std::string> flow = {"kneading_speed_3x_screw", "kneading_peak_36_mm_s",
                                         "ftle_screw_vs_kneading",  "screws_convey_plus_z",
                                         "screw_axial_homogeneous", "kneading_backflow_fast"};
  const Plane screw{12, 0.15, 4.0, 2.0, 1.0}, kneading{36, 0.7, 0.5, 8.0, -6.0};
  // fig05's fine_10s tier cuts z = 33.33 mm (its first screw) and 135.43 mm (its block).
  auto planes = [](const Plane& at_33, const Plane& at_135) {
    json d = section(at_33);
    d["sections"].push_back(section(at_135)["sections"][0]);
    d["sections"][0]["z_mm"] = 33.33;
    d["sections"][1]["z_mm"] = 135.43;
    return d;
  };
  // fig09 with `paper_like` planes or the two swapped.
  auto isolated = [&](Store& store, const std::string& tier, bool paper_like) {
    run_study(store, "fig09", tier, [&](const json& scene) {
      const bool is_screw = (scene["geometry"]["element"] == "screw") == paper_like;
      return result(0.2, 0.3, 10, section(is_screw ? screw : kneading));
    });
  };
  TempDir dir;
  for (const bool paper_like : {true, false}) {
    Store store(dir / (paper_like ? "a.db" : "b.db"));
    isolated(store, "fine_10s", !paper_like);  // fig09 says the opposite: it must not be read
    run_study(store, "fig05", "fine_10s", [&](const json&) {
      return result(approach(0.05, 0.05), approach(0.05, 0.03), 10,
                    paper_like ? planes(screw, kneading) : planes(kneading, screw), 2.25, 0.02);
    });
    const json report = evaluate_trends(store, "fine_10s");
    expect_verdicts(report, flow, paper_like ? Verdict::Holds : Verdict::Fails);
    for (const auto& id : flow) {
      const json& r = row(report, id);
      EXPECT_EQ(r["study"], "fig05") << r.dump();
      EXPECT_DOUBLE_EQ(r["max_density_deviation"].get<double>(), 0.02) << "fig05's run, not fig09's";
      EXPECT_NE(r["summary"].get<std::string>().find("combined impeller"), std::string::npos);
    }
  }
  {
    // The tier asks for fig05's planes and its run did not complete: not run, not fig09's.
    Store store(dir / "c.db");
    isolated(store, "fine_10s", true);
    run_study(store, "fig05", "fine_10s", [&](const json&) {
      RunResult r = result(0.2, 0.3, 3, planes(screw, kneading));
      r.status = run::result::Status::Unstable;
      return r;
    });
    const json report = evaluate_trends(store, "fine_10s");
    expect_verdicts(report, flow, Verdict::NotRun);
    EXPECT_NE(row(report, "kneading_backflow_fast")["note"].get<std::string>().find("fig05"),
              std::string::npos);
  }
  // fig05's smoke tier cuts no plane: fig09's isolated elements are read.
  Store store(dir / "d.db");
  isolated(store, "smoke", true);
  run_study(store, "fig05", "smoke", [&](const json&) {
    return result(0.2, 0.3, 10, planes(kneading, screw));
  });
  const json report = evaluate_trends(store, "smoke");
  expect_verdicts(report, flow, Verdict::Holds);
  for (const auto& id : flow) EXPECT_EQ(row(report, id)["study"], "fig09");
}

TEST(Trends, EveryVerdictShowsTheDensityAndSolidsOfItsRuns) {
  TempDir dir;
  {
    Store store(dir / "a.db");
    fig09(store, true);
    const json report = evaluate_trends(store, "smoke");
    EXPECT_EQ(verdict(report, "density_below_1pct"), Verdict::Holds);
    const json& r = row(report, "kneading_axial_dominant");
    EXPECT_DOUBLE_EQ(r["max_density_deviation"].get<double>(), 0.005);
    EXPECT_DOUBLE_EQ(r["max_particles_inside_solid"].get<double>(), 3);
    EXPECT_FALSE(r["beyond_paper_density"].get<bool>());
  }
  Store store(dir / "b.db");
  run_study(store, "fig09", "smoke", [](const json& scene) {
    const double density = scene["geometry"]["element"] == "screw" ? 0.004 : 0.23;
    return result(approach(0.05, 0.04), approach(0.05, 0.12), 60, json::object(), 2.25, density);
  });
  const json report = evaluate_trends(store, "smoke");
  EXPECT_EQ(verdict(report, "density_below_1pct"), Verdict::Fails);
  const json& r = row(report, "kneading_axial_dominant");
  EXPECT_EQ(r["verdict"], Verdict::Holds);
  EXPECT_TRUE(r["beyond_paper_density"].get<bool>());
  EXPECT_NE(r["note"].get<std::string>().find("beyond the paper's 1 %"), std::string::npos);
}

}  // namespace
}  // namespace twinmix::orchestrator
