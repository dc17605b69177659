#include "solver/geometry/closed_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace twinmix::geometry {
namespace {

// 2^-36 of the search radius: far below a nanometre for any extruder.
constexpr int kBisections = 36;

}  // namespace

ClosedCurve ClosedCurve::from_arcs(const std::vector<Arc>& chain, double max_spacing_m) {
  ClosedCurve c;
  std::vector<std::size_t> first_vertex;
  for (const Arc& a : chain) {
    first_vertex.push_back(c.points_.size());
    const int n = std::max(1, static_cast<int>(std::ceil(a.length() / max_spacing_m)));
    for (int i = 0; i < n; ++i) c.points_.push_back(a.point(a.start_rad + a.sweep_rad * i / n));
  }
  c.finish();
  c.arcs_ = chain;
  for (std::size_t v : first_vertex) c.arc_start_s_.push_back(c.arc_length_[v]);
  return c;
}

ClosedCurve ClosedCurve::from_polar(const std::vector<double>& radius_m) {
  ClosedCurve c;
  const std::size_t n = radius_m.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = 2 * M_PI * i / n;
    c.points_.push_back(radius_m[i] * Vec2(std::cos(theta), std::sin(theta)));
  }
  c.finish();
  return c;
}

void ClosedCurve::finish() {
  if (points_.size() < 3) throw std::invalid_argument("a closed curve needs three vertices");
  arc_length_.assign(points_.size() + 1, 0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Vec2& next = points_[(i + 1) % points_.size()];
    arc_length_[i + 1] = arc_length_[i] + (next - points_[i]).norm();
  }
}

void ClosedCurve::at(double s_m, Vec2& point, Vec2& tangent) const {
  const double L = length_m();
  double s = std::fmod(s_m, L);
  if (s < 0) s += L;
  if (!arcs_.empty()) {
    auto it = std::upper_bound(arc_start_s_.begin(), arc_start_s_.end(), s);
    const std::size_t k =
        it == arc_start_s_.begin() ? 0 : static_cast<std::size_t>(it - arc_start_s_.begin() - 1);
    const double end = k + 1 < arcs_.size() ? arc_start_s_[k + 1] : L;
    const Arc& a = arcs_[k];
    const double phi =
        a.start_rad +
        a.sweep_rad * std::clamp((s - arc_start_s_[k]) / (end - arc_start_s_[k]), 0.0, 1.0);
    point = a.point(phi);
    tangent = (a.sweep_rad >= 0 ? 1.0 : -1.0) * Vec2(-std::sin(phi), std::cos(phi));
    return;
  }
  auto it = std::upper_bound(arc_length_.begin(), arc_length_.end(), s);
  std::size_t i =
      it == arc_length_.begin() ? 0 : static_cast<std::size_t>(it - arc_length_.begin() - 1);
  i = std::min(i, points_.size() - 1);
  const Vec2& a = points_[i];
  const Vec2& b = points_[(i + 1) % points_.size()];
  const double len = arc_length_[i + 1] - arc_length_[i];
  const double u = len > 0 ? (s - arc_length_[i]) / len : 0;
  point = a + u * (b - a);
  tangent = len > 0 ? Vec2((b - a) / len) : Vec2(1, 0);
}

std::vector<double> ClosedCurve::sharp_corners(double min_turn_rad) const {
  std::vector<double> corners;
  const std::size_t n = points_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = points_[i] - points_[(i + n - 1) % n];
    const Vec2 out = points_[(i + 1) % n] - points_[i];
    const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    if (std::abs(turn) > min_turn_rad) corners.push_back(arc_length_[i]);
  }
  return corners;
}

ClosedCurve inner_level_curve(const std::function<double(const Vec2&)>& signed_distance,
                              double depth_m, double r_max_m, int rays, bool half_turn_symmetric) {
  const int computed = half_turn_symmetric ? rays / 2 : rays;
  if (half_turn_symmetric && rays % 2 != 0) throw std::invalid_argument("rays must be even");
  std::vector<double> radius(rays);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < computed; ++i) {
    const double theta = 2 * M_PI * i / rays;
    const Vec2 u(std::cos(theta), std::sin(theta));
    // Inside at the origin (deeper than depth_m), outside or shallower at r_max.
    double lo = 0, hi = r_max_m;
    for (int k = 0; k < kBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (signed_distance(mid * u) + depth_m < 0 ? lo : hi) = mid;
    }
    radius[i] = 0.5 * (lo + hi);
  }
  if (half_turn_symmetric) {
    for (int i = computed; i < rays; ++i) radius[i] = radius[i - computed];
  }
  return ClosedCurve::from_polar(radius);
}

}  // namespace twinmix::geometry
