// The Booy profile and the barrel against closed forms derived here, independently of the code.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/geometry/barrel.h"
#include "solver/geometry/booy_profile.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/measurements.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;
constexpr double kRt = 25 * kMm, kRs = 13.75 * kMm, kRb = 26.5 * kMm, kGap = 1.5 * kMm;
constexpr double kDeg = M_PI / 180;

// Closed forms of the paper's profile. With C0 = R_t + R_s and psi = arccos(C0 / (2 R_t)), the
// profile is two tip sectors (radius R_t, angle alpha each), two root sectors (R_s, alpha) and
// four flank regions. A flank region is bounded by the radius from the axis O to the root point S,
// the flank arc S -> P (radius C0 about Q, |OQ| = R_t, angle psi at Q) and the radius P -> O. O
// lies on the segment QS, so the region is the circular sector Q-S-P minus the triangle Q-O-P: C0^2
// psi / 2 - R_t C0 sin(psi) / 2. Hence A = alpha (R_t^2 + R_s^2) + 2 C0 (C0 psi - R_t sin psi).
double closed_form_profile_area() {
  const double C0 = kRt + kRs, psi = std::acos(C0 / (2 * kRt)), alpha = M_PI / 2 - 2 * psi;
  return alpha * (kRt * kRt + kRs * kRs) + 2 * C0 * (C0 * psi - kRt * std::sin(psi));
}

// Two discs of radius R_b at distance C: their union is 2 pi R_b^2 minus the lens they share,
// 2 R_b^2 arccos(C / (2 R_b)) - (C / 2) sqrt(4 R_b^2 - C^2).
double closed_form_barrel_area(double C) {
  const double lens =
      2 * kRb * kRb * std::acos(C / (2 * kRb)) - C / 2 * std::sqrt(4 * kRb * kRb - C * C);
  return 2 * M_PI * kRb * kRb - lens;
}

// Dense samples of a chain of arcs, and the even-odd rule on the polygon they make.
std::vector<Vec2> sample_chain(const std::vector<Arc>& chain, int per_arc) {
  std::vector<Vec2> pts;
  for (const Arc& a : chain) {
    for (int i = 0; i < per_arc; ++i) {
      const double phi = a.start_rad + a.sweep_rad * i / per_arc;
      pts.push_back(a.centre + a.radius * Vec2(std::cos(phi), std::sin(phi)));
    }
  }
  return pts;
}

bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                    poly[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

double brute_distance(const std::vector<Vec2>& pts, const Vec2& p) {
  double d = 1e300;
  for (const Vec2& q : pts) d = std::min(d, (p - q).norm());
  return d;
}

double max_spacing(const std::vector<Vec2>& pts) {
  double s = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    s = std::max(s, (pts[(i + 1) % pts.size()] - pts[i]).norm());
  return s;
}

TEST(BooyProfile, TipAngleAndWipingDistanceOfThePaper) {
  const BooyProfile p(kRt, kRs);
  EXPECT_NEAR(p.tip_angle_rad() / kDeg, 11.61, 0.01);
  EXPECT_DOUBLE_EQ(p.wiping_distance_m(), 38.75 * kMm);
  // The paper's C = 40.25 mm is C0 + g.
  EXPECT_NEAR(p.wiping_distance_m() + kGap, 40.25 * kMm, 1e-12);
}

TEST(BooyProfile, ArcsJoinIntoTheClosedTwoLobedCurve) {
  const BooyProfile p(kRt, kRs);
  const auto& arcs = p.arcs();
  ASSERT_EQ(arcs.size(), 8u);
  const double C0 = kRt + kRs;
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Arc& a = arcs[i];
    const Arc& next = arcs[(i + 1) % arcs.size()];
    EXPECT_LT((a.end() - next.start()).norm(), 1e-12) << "arc " << i;
    EXPECT_GT(a.sweep_rad, 0) << "counter-clockwise";
    if (i % 2 == 1) {  // flanks: radius C0, centred at R_t from the axis
      EXPECT_NEAR(a.radius, C0, 1e-15);
      EXPECT_NEAR(a.centre.norm(), kRt, 1e-15);
    } else {  // tips and roots: about the axis
      EXPECT_LT(a.centre.norm(), 1e-15);
      EXPECT_NEAR(a.radius, i % 4 == 0 ? kRt : kRs, 1e-15);
    }
  }
  // Flank and root are tangent (C1); flank and tip meet at the tip edge at the angle psi.
  const auto tangent_at_end = [](const Arc& a) {
    const double phi = a.start_rad + a.sweep_rad;
    return Vec2(-std::sin(phi), std::cos(phi));
  };
  const auto tangent_at_start = [](const Arc& a) {
    return Vec2(-std::sin(a.start_rad), std::cos(a.start_rad));
  };
  EXPECT_NEAR(tangent_at_end(arcs[1]).dot(tangent_at_start(arcs[2])), 1.0, 1e-12);
  const double psi = std::acos(C0 / (2 * kRt));
  EXPECT_NEAR(std::acos(tangent_at_end(arcs[0]).dot(tangent_at_start(arcs[1]))), psi, 1e-9);
}

TEST(BooyProfile, AreaMatchesClosedForm) {
  const BooyProfile p(kRt, kRs);
  const double exact = closed_form_profile_area();
  EXPECT_NEAR(p.area_m2() / exact, 1.0, 1e-3);   // the 0.1 %
  EXPECT_NEAR(p.area_m2() / exact, 1.0, 1e-12);  // both are exact
  // The two-lobed profile lies between its root and tip circles.
  EXPECT_GT(p.area_m2(), M_PI * kRs * kRs);
  EXPECT_LT(p.area_m2(), M_PI * kRt * kRt);
}

TEST(Barrel, FreeCrossSectionMatchesClosedForm) {
  const double C = kRt + kRs + kGap;
  const Barrel barrel(kRb, C);
  EXPECT_NEAR(barrel.area_m2() / closed_form_barrel_area(C), 1.0, 1e-12);
  const double free_exact = closed_form_barrel_area(C) - 2 * closed_form_profile_area();
  const double free = barrel.area_m2() - 2 * BooyProfile(kRt, kRs).area_m2();
  EXPECT_NEAR(free / free_exact, 1.0, 1e-3);
}

TEST(BooyProfile, AreaBelowALevelAddsUp) {
  const BooyProfile p(kRt, kRs);
  std::vector<Arc> turned;
  for (const Arc& a : p.arcs()) turned.push_back(a.rotated(0.3).translated(Vec2(-0.02, 0.001)));
  for (double level : {-0.02, -0.005, 0.0, 0.013}) {
    // Above plus below: the area of the mirror image below -level is the area above level.
    std::vector<Arc> mirrored;
    for (const Arc& a : turned) {
      mirrored.push_back(
          {Vec2(a.centre.x(), -a.centre.y()), a.radius, -(a.start_rad + a.sweep_rad), a.sweep_rad});
    }
    EXPECT_NEAR(area_below(turned, level) + area_below(mirrored, -level), p.area_m2(), 1e-15);
  }
}

TEST(BooyProfile, SignedDistanceMatchesBruteForceSampling) {
  const BooyProfile p(kRt, kRs);
  const auto pts = sample_chain(p.arcs(), 20000);
  const double spacing = max_spacing(pts);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-30 * kMm, 30 * kMm);
  for (int n = 0; n < 400; ++n) {
    const Vec2 q(u(rng), u(rng));
    const double sd = p.signed_distance(q);
    const double bf = brute_distance(pts, q);
    // Distance to samples is never below the true one and exceeds it by at most half a spacing.
    EXPECT_LE(std::abs(sd), bf + 1e-12);
    EXPECT_LE(bf - std::abs(sd), spacing / 2 + 1e-12);
    if (std::abs(sd) > spacing) {
      EXPECT_EQ(sd < 0, inside_polygon(pts, q)) << q.transpose();
    }
  }
}

TEST(Barrel, SignedDistanceMatchesBruteForceSampling) {
  const Barrel barrel(kRb, kRt + kRs + kGap);
  const auto pts = sample_chain(barrel.boundary(), 40000);
  const double spacing = max_spacing(pts);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-50 * kMm, 50 * kMm), uy(-30 * kMm, 30 * kMm);
  for (int n = 0; n < 400; ++n) {
    const Vec2 q(ux(rng), uy(rng));
    const double sd = barrel.signed_distance(q);
    const double bf = brute_distance(pts, q);
    EXPECT_LE(std::abs(sd), bf + 1e-12);
    EXPECT_LE(bf - std::abs(sd), spacing / 2 + 1e-12);
    if (std::abs(sd) > spacing) {
      EXPECT_EQ(sd > 0, inside_polygon(pts, q)) << q.transpose();
    }
  }
}

// Self-wiping at C0 + g: for convex profiles touching at C0 with the contact normal along the
// line of centres (true of tip-on-flank and tip-on-root contacts of the Booy construction), moving
// one by g along that line opens the gap to exactly g; the issue asks for 2 %.
TEST(ExtruderGeometry, GapBetweenImpellersIsGAtEveryAngleOfARevolution) {
  const ExtruderGeometry g(testing::paper("screw", 0.75));
  const int angles = 720;
  for (int i = 0; i < angles; ++i) {
    const double gap = impeller_gap_m(g, 2 * M_PI * i / angles);
    ASSERT_NEAR(gap / kGap, 1.0, 0.02) << "angle " << 360.0 * i / angles << " deg";
    ASSERT_NEAR(gap / kGap, 1.0, 1e-6) << "angle " << 360.0 * i / angles << " deg";
  }
}

TEST(ExtruderGeometry, GapAgreesWithBruteForceBetweenSampledProfiles) {
  const ExtruderGeometry g(testing::paper("screw", 0.75));
  for (double angle_deg : {0.0, 7.0, 33.0, 61.0}) {
    const double a = angle_deg * kDeg;
    const auto left = sample_chain(placed_arcs(g.profile(), a, g.impeller(0).axis()), 1500);
    const auto right =
        sample_chain(placed_arcs(g.profile(), a + M_PI / 2, g.impeller(1).axis()), 1500);
    double bf = 1e300;
    for (const Vec2& p : left) bf = std::min(bf, brute_distance(right, p));
    EXPECT_NEAR(bf, impeller_gap_m(g, a), max_spacing(left)) << angle_deg;
  }
}

TEST(ExtruderGeometry, TipToBarrelClearanceIsTheRadiusDifference) {
  const ExtruderGeometry g(testing::paper("kneading", 0.75));
  const RangeOverTurn r = barrel_clearance_over_turn(g, 360);
  EXPECT_NEAR(r.min_m, 1.5 * kMm, 1e-9);
}

}  // namespace
}  // namespace twinmix::geometry
