#include "solver/geometry/measurements.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/geometry/golden_section.h"

namespace twinmix::geometry {
namespace {

constexpr int kSamplesPerArc = 128;
constexpr int kGoldenSteps = 60;

}  // namespace

double minimum_over_chain(const std::vector<Arc>& chain,
                          const std::function<double(const Vec2&)>& f) {
  double best = std::numeric_limits<double>::infinity();
  for (const Arc& a : chain) {
    const auto g = [&](double u) { return f(a.point(a.start_rad + a.sweep_rad * u)); };
    int best_i = 0;
    double best_arc = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSamplesPerArc; ++i) {
      const double v = g(double(i) / kSamplesPerArc);
      if (v < best_arc) best_arc = v, best_i = i;
    }
    // Golden-section search in the bracket of the best sample.
    const double lo = std::max(0, best_i - 1) / double(kSamplesPerArc);
    const double hi = std::min(kSamplesPerArc, best_i + 1) / double(kSamplesPerArc);
    best = std::min({best, best_arc, golden_section_minimum(g, lo, hi, kGoldenSteps)});
  }
  return best;
}

std::vector<Arc> placed_arcs(const BooyProfile& profile, double angle_rad, const Vec2& axis_m) {
  std::vector<Arc> out;
  for (const Arc& a : profile.arcs()) out.push_back(a.rotated(angle_rad).translated(axis_m));
  return out;
}

double impeller_gap_m(const ExtruderGeometry& g, double angle_rad) {
  const Impeller& left = g.impeller(0);
  const Impeller& right = g.impeller(1);
  const auto to_left = [&](const Vec2& p) {
    return left.profile().signed_distance(rotate(p - left.axis(), -angle_rad));
  };
  return minimum_over_chain(
      placed_arcs(right.profile(), angle_rad + right.phase_offset_rad(), right.axis()), to_left);
}

double barrel_clearance_m(const ExtruderGeometry& g, double angle_rad) {
  const auto to_barrel = [&](const Vec2& p) { return g.barrel().signed_distance(p); };
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2; ++i) {
    const Impeller& imp = g.impeller(i);
    best = std::min(
        best,
        minimum_over_chain(
            placed_arcs(imp.profile(), angle_rad + imp.phase_offset_rad(), imp.axis()), to_barrel));
  }
  return best;
}

namespace {

RangeOverTurn over_turn(const std::function<double(double)>& at, int angles) {
  RangeOverTurn r{std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < angles; ++i) {
    const double v = at(2 * M_PI * i / angles);
    r.min_m = std::min(r.min_m, v), r.max_m = std::max(r.max_m, v);
  }
  return r;
}

}  // namespace

RangeOverTurn impeller_gap_over_turn(const ExtruderGeometry& g, int angles) {
  return over_turn([&](double a) { return impeller_gap_m(g, a); }, angles);
}

RangeOverTurn barrel_clearance_over_turn(const ExtruderGeometry& g, int angles) {
  return over_turn([&](double a) { return barrel_clearance_m(g, a); }, angles);
}

}  // namespace twinmix::geometry
