// The evaluators of the claims in trends_claims.cpp's table, by the figures they read:
// trends_claims_mixing.cpp (full fills: Figures 5 and 9-13), trends_claims_fill.cpp (partial
// fills: Figures 14-20) and trends_claims_flow.cpp (the flow sections of Figure 6). Each reads
// the studies and returns its verdict with the numbers it compared (docs/trends.md).
#pragma once

#include "orchestrator/trends/trends_claims.h"

namespace twinmix::orchestrator::trends {

// Figures 5 and 9-13: rates (fitted k) and levels of <M> in full fills.
Outcome kneading_faster_than_screws(const Studies& s);
Outcome screws_below_011(const Studies& s);
Outcome kneading_reach_09(const Studies& s);
Outcome kneading_axial_dominant(const Studies& s);
Outcome combined_cross_faster(const Studies& s);
Outcome combined_v2_lower_early(const Studies& s);
Outcome pitch_increases_mixing(const Studies& s);
Outcome pitch_axial_stronger(const Studies& s);
Outcome stagger_30_best(const Studies& s);
Outcome stagger_90_anisotropic(const Studies& s);
Outcome gap_increases_screw_mixing(const Studies& s);
Outcome gap_increases_kneading_cross(const Studies& s);
Outcome gap_kneading_axial_weak(const Studies& s);
Outcome gap_effect_larger_for_screws(const Studies& s);
Outcome gap_stronger_cross_channel(const Studies& s);
Outcome screws_linear_after_10s(const Studies& s);
Outcome screws_axial_slightly_faster(const Studies& s);

// Figures 14-20: partial fills and the reversed block.
Outcome partial_fills_faster_than_full(const Studies& s);
Outcome screw_half_fill_best_cross(const Studies& s);
Outcome fill25_early_fill75_late(const Studies& s);
Outcome screw_partial_axial_3x(const Studies& s);
// t(0.9) of `volume` at `fill` over the full fill's (fig17), within [lo, hi].
Outcome kneading_fill_time_ratio(const Studies& s, Volume volume, double fill,
                                 double lo, double hi);
Outcome reversed_block_halves_t08(const Studies& s);
Outcome reversed_axial_smaller_gain(const Studies& s);
Outcome reversed_block_builds_up(const Studies& s);
Outcome no_fluid_in_clearances(const Studies& s);

// Figure 6: the flow sections of fig09.
Outcome kneading_speed_3x_screw(const Studies& s);
Outcome kneading_peak_36_mm_s(const Studies& s);
Outcome ftle_screw_vs_kneading(const Studies& s);
Outcome screws_convey_plus_z(const Studies& s);
Outcome screw_axial_homogeneous(const Studies& s);
Outcome kneading_backflow_fast(const Studies& s);

}  // namespace twinmix::orchestrator::trends
