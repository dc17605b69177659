// The table of the paper's claims (docs/trends.md, "The claim table of issue 21"): each row its
// words, tolerance and minimum window, and the evaluator of trends_evaluators.h that decides it.
#include "orchestrator/trends/trends_claims.h"

#include <algorithm>
#include <cmath>

#include "orchestrator/trends/trends_checks.h"
#include "orchestrator/trends/trends_evaluators.h"

namespace twinmix::orchestrator::trends {

using nlohmann::json;

namespace {

// Minimum windows (docs/trends.md, "Rules"): rates of full fills after the first revolution's
// transient and the start of the screws' linear regime; one revolution (omega = 1 rad/s) for the
// flow sections; the partial fills' curves cross after about 15 s.
constexpr double kRateWindow_s = 10;
constexpr double kRevolution_s = 2 * 3.14159265358979323846;
constexpr double kFillWindow_s = 15;
constexpr double kWholeRunWindow_s = 30;
constexpr double kLinearWindow_s = 20;
constexpr double kBuildUpWindow_s = 20;
constexpr double kEarlyWindow_s = 5;

Outcome density_below_1pct(const Studies& s) {
  std::optional<double> largest;
  std::size_t runs = 0;
  for (const auto& [name, study] : s) {
    for (const auto& run : study.runs) {
      if (!run.completed() || !run.max_density_deviation) continue;
      largest = std::max(largest.value_or(0.0), *run.max_density_deviation);
      ++runs;
    }
  }
  if (!largest) return with_verdict(Verdict::NotRun, "no completed run records its density");
  Outcome out;
  out.measured = {{"max_density_deviation", *largest}, {"runs", runs}};
  out.summary = "largest density deviation " + fmt(100 * *largest) + " % over " +
                std::to_string(runs) + " completed runs";
  out.verdict = *largest <= kPaperDensityDeviation ? Verdict::Holds : Verdict::Fails;
  return out;
}

std::vector<Claim> make_claims() {
  const std::string slack = "within 5 % of the largest, last > first by more than that";
  return {
      {"kneading_faster_than_screws", "Kneading blocks mix far faster than screw elements", "9",
       {"fig09"}, "the mixing rate of the screw elements is far slower than for the kneading blocks; orders of magnitude faster",
       "k of the kneading block >= 3 x the screw's, both volumes", kRateWindow_s,
       kneading_faster_than_screws},
      {"screws_below_0.11", "Screw elements stay below <M> = 0.11 at 60 s", "9b", {"fig09"},
       "the maximum mixing measure for both volumes not having yet reached 0.11 by the end of the simulations",
       "<M>(60 s) <= 0.14 both volumes (10-60 s runs extrapolated linearly from their second "
       "half); decided only at L = 2.25 mm",
       kRateWindow_s, screws_below_011},
      {"kneading_reach_0.9", "Kneading blocks reach <M> of about 0.9", "9a", {"fig09"},
       "Volume Two saturates at about 0.9 after 30 s; Volume One close to 0.9 at 60 s",
       "<M> >= 0.8 (V2 at 30 s, V1 at 60 s); decided only at L = 2.25 mm", kWholeRunWindow_s,
       kneading_reach_09},
      {"kneading_axial_dominant", "In kneading blocks axial mixing is faster than cross-channel",
       "9a", {"fig09"}, "not at all isotropic (being axially dominated); Volume Two clearly the quickest",
       "k of V2 > 1.05 x V1's", kRateWindow_s, kneading_axial_dominant},
      {"combined_cross_faster", "In the combined impeller cross-channel mixing beats axial", "5",
       {"fig05"}, "it is always lower than that of Volume One", "k of V1 > 1.05 x V2's",
       kRateWindow_s, combined_cross_faster},
      {"combined_v2_lower_early", "In the combined impeller Volume Two mixes much slower at first",
       "5", {"fig05"},
       "At small times (t < 5 s), the average mixing rate of Volume Two is much lower than Volume One",
       "gain at 5 s: V2 <= 0.5 x V1", kEarlyWindow_s, combined_v2_lower_early},
      {"pitch_increases_mixing", "Mixing increases with screw pitch, both volumes", "10",
       {"fig10"}, "an increase in the p leads to an increase in mixing rate (both volumes)",
       "k non-decreasing with the lead " + slack, kRateWindow_s, pitch_increases_mixing},
      {"pitch_axial_stronger", "The pitch matters slightly more for axial mixing", "10",
       {"fig10"}, "The effect is slightly stronger for the axial mixing",
       "relative change of k over the leads, V2 above V1 beyond 0.05 (inconclusive within)",
       kRateWindow_s, pitch_axial_stronger},
      {"stagger_30_best", "Stagger 30 deg mixes best; 45 and 60 deg slightly less", "11",
       {"fig11"}, "the original beta = 30 degree leads to the best mixing results; both rates decreasing slightly with increasing stagger",
       "k at 30 deg >= 0.95 x those at 45 and 60 deg, both volumes", kRateWindow_s,
       stagger_30_best},
      {"stagger_90_anisotropic", "Stagger 90 deg: faster cross-channel, slower axial", "11",
       {"fig11"}, "significantly reduced axial mixing and much more rapid azimuthal or cross-chamber mixing",
       "vs 30 deg: k of V1 >= 1.2 x, V2 <= 0.8 x", kRateWindow_s, stagger_90_anisotropic},
      {"gap_increases_screw_mixing", "Mixing in screw elements increases with gap", "13",
       {"fig13"}, "An increase in the g leads to an increase in the mixing in both the cross-channel and axial direction",
       "k non-decreasing with the gap " + slack + ", both volumes", kRateWindow_s,
       gap_increases_screw_mixing},
      {"gap_increases_kneading_cross", "Cross-channel mixing in kneading blocks increases with gap",
       "12", {"fig12"}, "an increase in the g leads to an increase in the mixing in the cross-channel direction",
       "k of V1 non-decreasing with the gap " + slack, kRateWindow_s,
       gap_increases_kneading_cross},
      {"gap_kneading_axial_weak", "Axial mixing in kneading blocks depends only weakly on gap",
       "12", {"fig12"}, "very weak in the axial direction for the kneading blocks",
       "abs(relative change of V2's k over the gaps) <= max(0.5 x V1's, 0.1)", kRateWindow_s,
       gap_kneading_axial_weak},
      {"gap_effect_larger_for_screws", "The gap matters more for screws than for kneading blocks",
       "12, 13", {"fig12", "fig13"}, "with the magnitude of the increase larger for the screw elements",
       "relative change of k over the gaps, screws above kneading beyond 0.05, both volumes "
       "(inconclusive within)",
       kRateWindow_s, gap_effect_larger_for_screws},
      {"gap_stronger_cross_channel", "The gap matters more for cross-channel than axial mixing",
       "12, 13", {"fig12", "fig13"}, "The effect is generally stronger in the cross-channel direction",
       "relative change of k over the gaps, V1 above V2 beyond 0.05, screws and kneading "
       "blocks (inconclusive within)",
       kRateWindow_s, gap_stronger_cross_channel},
      {"screws_linear_after_10s", "Screw mixing grows linearly after 10 s", "9b", {"fig09"},
       "For t > 10 sec, the increase of <M> becomes linear for both representative volumes",
       "slopes over the two halves of [10 s, end] > 0 and within a factor 1.3, both volumes",
       kLinearWindow_s, screws_linear_after_10s},
      {"screws_axial_slightly_faster", "In screws Volume Two mixes slightly faster than Volume One",
       "9b", {"fig09"}, "the (constant) rate of mixing for Volume Two being slightly higher than for Volume One; nearly isotropic",
       "slope over t >= 10 s, V2 / V1 in (1.05, 1.5]; inconclusive in [0.95, 1.05]",
       kLinearWindow_s, screws_axial_slightly_faster},
      {"partial_fills_faster_than_full", "Every partial fill of the screws mixes much faster than full",
       "15", {"fig15"}, "The mixing rate is much faster in both cross-chamber and axial directions for all the partial fill levels compared to that for the fully filled mixer",
       "k of 25, 50 and 75 % >= 1.5 x the full fill's, both volumes", kFillWindow_s,
       partial_fills_faster_than_full},
      {"screw_half_fill_best_cross", "Screws at 50 % fill have the fastest cross-channel mixing",
       "15a", {"fig15"}, "The 50% fill level has the highest mixing rate over the full simulation",
       "k of V1 at 50 % >= 0.95 x every other fill's", kWholeRunWindow_s,
       screw_half_fill_best_cross},
      {"fill25_early_fill75_late", "25 % fill mixes fastest early, 75 % after about 15 s", "15a",
       {"fig15"}, "the 25% fill having much faster mixing earlier on whereas the 75% case has relatively faster mixing after about 15 s",
       "V1 gain at 10 s of 25 % >= 1.2 x 75 %'s; V1 slope after 15 s of 75 % >= 1.05 x 25 %'s",
       kWholeRunWindow_s, fill25_early_fill75_late},
      {"screw_partial_axial_3x", "Partial fills mix axially about 3 x faster than full", "15b",
       {"fig15"}, "significantly faster (by a factor of around three) than for the fully filled case",
       "k of V2 / full's in [1.5, 6] for 25, 50, 75 %", kFillWindow_s, screw_partial_axial_3x},
      {"kneading_80_sooner", "Kneading at 80 % fill reaches <M> = 0.9 about 25 % sooner", "17a",
       {"fig17"}, "a fill level of 80% leads to around a 25% increase in the mixing rate (based on the time taken to reach 0.9)",
       "t(0.9) of V1, 80 % / full, in [0.6, 0.9]", kFillWindow_s,
       [](const Studies& s) { return kneading_fill_time_ratio(s, Volume::One, 0.8, 0.6, 0.9); }},
      {"kneading_90_as_full", "Kneading at 90 % fill mixes about as fast as full", "17a",
       {"fig17"}, "At a fill level of 90% the cross-chamber mixing is almost the same as for the fully filled variant",
       "t(0.9) of V1, 90 % / full, in [0.9, 1.1]", kFillWindow_s,
       [](const Studies& s) { return kneading_fill_time_ratio(s, Volume::One, 0.9, 0.9, 1.1); }},
      {"kneading_80_axial_16pct", "Kneading at 80 % fill mixes axially about 16 % faster", "17b",
       {"fig17"}, "an increase in mixing rate of 16% for the 80% fill level (axial)",
       "t(0.9) of V2, 80 % / full, in [0.76, 0.96]", kFillWindow_s,
       [](const Studies& s) { return kneading_fill_time_ratio(s, Volume::Two, 0.8, 0.76, 0.96); }},
      {"kneading_90_axial_marginal", "Kneading at 90 % fill mixes axially only marginally faster",
       "17b", {"fig17"}, "only a very marginal increase for a 90% fill level (axial)",
       "t(0.9) of V2, 90 % / full, in [0.9, 1.05]", kFillWindow_s,
       [](const Studies& s) { return kneading_fill_time_ratio(s, Volume::Two, 0.9, 0.9, 1.05); }},
      {"reversed_block_halves_t08", "A reversed kneading block halves the time to <M> = 0.8",
       "20a", {"fig20"}, "a nearly 50% reduction in time to reach <M> = 0.8 (cross-chamber)",
       "t(0.8) of V1, -30 / +30 deg, in [0.35, 0.7]", 0, reversed_block_halves_t08},
      {"reversed_axial_smaller_gain", "A reversed block improves axial mixing much less", "20b",
       {"fig20"}, "The mixing rate in the axial direction is also improved although to a much smaller degree",
       "k(-30) / k(+30) - 1: V2's > 0 and <= 0.5 x V1's", kRateWindow_s,
       reversed_axial_smaller_gain},
      {"reversed_block_builds_up", "Fluid builds up in a reversed kneading block", "18, 19",
       {"fig20"}, "build-up of fluid in the kneading block mixing zone",
       "kneading-section fill fraction (last third of the run) at -30 >= +30's + 0.05",
       kBuildUpWindow_s, reversed_block_builds_up},
      {"kneading_speed_3x_screw", "Peak in-plane speed in kneading blocks about 3 x the screw's",
       "6c", {"fig05", "fig09"}, "This is approximately 3 times higher than the peak x - y velocity in the screw elements",
       "peak in-plane speed ratio, kneading / screw plane, in [2, 4.5]", kRevolution_s,
       kneading_speed_3x_screw},
      {"kneading_peak_36_mm_s", "Peak in-plane speed behind the kneading tips about 36 mm/s",
       "6c", {"fig05", "fig09"}, "reaching a maximum of 36 mm/s just behind the tip of each block",
       "peak in-plane speed on the kneading plane in [24, 48] mm/s", kRevolution_s,
       kneading_peak_36_mm_s},
      {"ftle_screw_vs_kneading", "FTLE below about 0.2 in screws, up to about 0.7 in kneading",
       "6a", {"fig05", "fig09"}, "In the screw element the FTLE values are very low (less than 0.2); kneading high values reaching up to 0.7",
       "eq. (11) FTLE, max on the plane: screw <= 0.3, kneading in [0.35, 1.05] 1/s",
       kRevolution_s, ftle_screw_vs_kneading},
      {"screws_convey_plus_z", "Screw elements convey in +z", "6b", {"fig05", "fig09"},
       "the screw acts as a bulk fluid transport element (toward +z, right-handed)",
       "mean axial velocity on the screw plane > 0.5 mm/s", kRevolution_s,
       screws_convey_plus_z},
      {"screw_axial_homogeneous", "Axial velocity nearly uniform in screws, variable in kneading",
       "6b", {"fig05", "fig09"}, "For the screw section, this velocity field is almost homogenous; Within the kneading blocks, the axial velocity is highly variable",
       "screw plane: std of v_z <= abs(mean); kneading plane's std >= 2 x the screw's",
       kRevolution_s, screw_axial_homogeneous},
      {"kneading_backflow_fast", "Backflow in kneading blocks much faster than the transport",
       "6b", {"fig05", "fig09"}, "This backflow is quite rapid and has a much higher speeds than the average transport velocity",
       "kneading plane: 1st percentile of v_z < 0, magnitude >= 3 x abs(mean v_z)",
       kRevolution_s, kneading_backflow_fast},
      {"no_fluid_in_clearances", "No fluid between the tips and the barrel in partial fills",
       "14, 16", {"fig15", "fig17"}, "there is no fluid between the outermost edge of the screw blade (the tip) and its neighboring screw impellor; no fluid between the kneading block tips and the mixer barrel",
       "time-mean fluid fraction of the tip clearances <= 0.1 (fig15 25-75 %, fig17 80-90 %)",
       kRevolution_s, no_fluid_in_clearances},
      {"density_below_1pct", "Density varies by less than 1 %", "3", study_names(),
       "ensures that density variations were less than 1%",
       "largest density deviation <= 0.01 in every completed run at the tier", 0,
       density_below_1pct},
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
