#include "solver/geometry/wall_sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace twinmix::geometry {
namespace {

// A vertex turning by more than this is an edge of the surface.
constexpr double kSharpCornerTurn_rad = 10 * M_PI / 180;
// Corner vertices closer than this (in dp) are one corner (a polyline may round it over two).
constexpr double kCornerMerge_dp = 0.5;
// Face candidates per dp along each axis.
constexpr int kFaceCandidatesPerDp = 10;

// Cross-row distance per unit arc length of the curve at a point c with unit tangent t.
double row_metric(const Vec2& c, const Vec2& t, double twist) {
  const double r = c.norm();
  if (r == 0 || twist == 0) return 1;
  const double kr2 = twist * twist * r * r;
  const double sin_b = t.dot(c / r);  // radial part of the tangent
  return std::sqrt((1 + kr2 * sin_b * sin_b) / (1 + kr2));
}

// Shortest distance between the sweep lines through body points a and b: helices of one twist,
// min over dz of |R(k dz) a - b|^2 + dz^2 (the minimum has |dz| <= |a - b|), or parallel lines.
double sweep_line_distance(const Vec2& a, const Vec2& b, double twist) {
  const double w = (a - b).norm();
  if (twist == 0 || w == 0) return w;
  const auto f = [&](double dz) { return std::hypot((rotate(a, twist * dz) - b).norm(), dz); };
  constexpr int kSamples = 32, kGolden = 40;
  int best = 0;
  double best_f = f(-w);
  for (int i = 1; i <= kSamples; ++i) {
    const double v = f(-w + 2 * w * i / kSamples);
    if (v < best_f) best_f = v, best = i;
  }
  double lo = -w + 2 * w * std::max(0, best - 1) / kSamples;
  double hi = -w + 2 * w * std::min(kSamples, best + 1) / kSamples;
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < kGolden; ++k) {
    const double u1 = hi - ratio * (hi - lo), u2 = lo + ratio * (hi - lo);
    (f(u1) < f(u2) ? hi : lo) = f(u1) < f(u2) ? u2 : u1;
  }
  return std::min(best_f, f(0.5 * (lo + hi)));
}

// Row positions (arc length on the curve), evenly spaced in the cross-row distance sigma between
// consecutive sharp corners (or around the whole curve when it has none, in an even number).
std::vector<double> row_positions(const ClosedCurve& curve, double twist, double dp) {
  const auto& pts = curve.points();
  const auto& s = curve.arc_length();
  const std::size_t n = pts.size();
  std::vector<double> sigma(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % n];
    const double len = s[i + 1] - s[i];
    sigma[i + 1] = sigma[i] + (len > 0 ? len * row_metric(0.5 * (a + b), (b - a) / len, twist) : 0);
  }
  const auto interpolate = [n](const std::vector<double>& from, const std::vector<double>& to,
                               double v) {
    auto it = std::upper_bound(from.begin(), from.end(), v);
    std::size_t i = it == from.begin() ? 0 : static_cast<std::size_t>(it - from.begin() - 1);
    i = std::min(i, n - 1);
    const double span = from[i + 1] - from[i];
    return to[i] + (span > 0 ? (v - from[i]) / span : 0) * (to[i + 1] - to[i]);
  };
  const double total = sigma[n];
  std::vector<double> marks;
  for (double c : curve.sharp_corners(kSharpCornerTurn_rad)) {
    const double m = interpolate(s, sigma, c);
    if (marks.empty() || m - marks.back() > kCornerMerge_dp * dp) marks.push_back(m);
  }
  if (marks.size() > 1 && marks.front() + total - marks.back() <= kCornerMerge_dp * dp)
    marks.pop_back();
  // Two edges nearer than the spacing (a narrow helical tip strip) share one row, midway.
  for (bool merged = true; merged && marks.size() > 1;) {
    merged = false;
    for (std::size_t k = 0; k < marks.size(); ++k) {
      const std::size_t next = (k + 1) % marks.size();
      const double gap = next > k ? marks[next] - marks[k] : marks[next] + total - marks[k];
      if (gap >= kMinWallSpacing_dp * dp) continue;
      marks[k] = std::fmod(marks[k] + gap / 2, total);
      marks.erase(marks.begin() + static_cast<long>(next));
      std::sort(marks.begin(), marks.end());
      merged = true;
      break;
    }
  }
  std::vector<double> rows;
  if (marks.empty()) {
    // A curve symmetric under a half turn maps an even number of rows onto each other, so the
    // rows of a helix continue into each other across the periodic boundary.
    int count = std::max(2, static_cast<int>(std::lround(total / dp)));
    if (count % 2 == 1) count += total / (count + 1) >= kMinWallSpacing_dp * dp ? 1 : -1;
    for (int j = 0; j < count; ++j)
      rows.push_back(interpolate(sigma, s, (j + 0.5) * total / count));
    return rows;
  }
  const auto s_at = [&](double sig) { return interpolate(sigma, s, std::fmod(sig, total)); };
  const auto point_at = [&](double sig) {
    Vec2 c, t;
    curve.at(s_at(sig), c, t);
    return c;
  };
  // The sigma-distance from a row at `from` (along `direction`) to the first row of its
  // neighbours: dp measured between the sweep lines themselves, which across a sharp edge of the
  // surface is shorter than along it.
  const auto first_offset = [&](double from, double direction, double limit) {
    const Vec2 c = point_at(from);
    double lo = 0, hi = limit;
    if (sweep_line_distance(c, point_at(from + direction * hi), twist) < dp) return hi;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      (sweep_line_distance(c, point_at(from + direction * mid), twist) < dp ? lo : hi) = mid;
    }
    return hi;
  };
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const double from = marks[k];
    const double to = k + 1 < marks.size() ? marks[k + 1] : marks[0] + total;
    const double length = to - from;
    rows.push_back(s_at(from));
    const double a = first_offset(from, 1, length), b = first_offset(to + total, -1, length);
    if (a + b > length) {  // too short for both offsets: even rows between the marks
      const int count = intervals_along(length, dp);
      for (int j = 1; j < count; ++j) rows.push_back(s_at(from + j * length / count));
      continue;
    }
    const double inner = length - a - b;
    const int count = intervals_along(inner, dp);
    for (int j = 0; j <= count; ++j) {
      if (inner == 0 && j > 0) break;
      rows.push_back(s_at(from + a + j * inner / count));
    }
  }
  return rows;
}

}  // namespace

int intervals_along(double length_m, double dp_m) {
  int n = std::max(1, static_cast<int>(std::lround(length_m / dp_m)));
  if (n > 1 && length_m / n < kMinWallSpacing_dp * dp_m) --n;
  return n;
}

std::vector<WallPoint> sample_sweep(const ClosedCurve& curve, const Sweep& sweep, double dp_m,
                                    bool fluid_outside) {
  std::vector<WallPoint> out;
  const double k = sweep.twist_rad_m, length = sweep.z1_m - sweep.z0_m;
  for (double s : row_positions(curve, k, dp_m)) {
    Vec2 c, t;
    curve.at(s, c, t);
    // X_s x X_z for X(s, z) = (R(k z) c(s), z): (t_y, -t_x, k t.c), the outward normal of a
    // counter-clockwise curve tilted by the helix.
    Eigen::Vector3d normal(t.y(), -t.x(), k * t.dot(c));
    normal.normalize();
    if (!fluid_outside) normal = -normal;
    // Positions along the row: on an edge end, half a spacing short of any other end; an edge
    // end that is the rim of an exposed face is moved in by the layer's depth (edge_inset_m).
    const bool at_start = sweep.edge_at_start, at_end = sweep.edge_at_end;
    const auto inset = [&](bool end) {
      if (!sweep.edge_inset_m || !(end ? at_end : at_start)) return 0.0;
      return sweep.edge_inset_m(rotate(c, sweep.phase0_rad + k * (end ? length : 0.0)), end);
    };
    const double inset_start = inset(false), inset_end = inset(true);
    const double z_start = sweep.z0_m + inset_start, row_length = length - inset_start - inset_end;
    if (row_length < 0) continue;
    const int n = intervals_along(row_length * std::hypot(1.0, k * c.norm()), dp_m);
    const int points = at_start && at_end ? n + 1 : n;
    const double step = row_length / (at_start == at_end ? n : n - 0.5);
    const double first = at_start ? 0 : 0.5;
    for (int m = 0; m < points; ++m) {
      const double z = z_start + (first + m) * step;
      const double phi = sweep.phase0_rad + k * (z - sweep.z0_m);
      const Vec2 at = sweep.axis_m + rotate(c, phi);
      const Vec2 n_xy = rotate(Vec2(normal.x(), normal.y()), phi);
      out.push_back(
          {Eigen::Vector3d(at.x(), at.y(), z), Eigen::Vector3d(n_xy.x(), n_xy.y(), normal.z())});
    }
  }
  return out;
}

namespace {
// The in-plane outward normal of the slice turned by phase_rad at q (by central differences).
Vec2 outward_normal(const BooyProfile& profile, const Vec2& q, double phase_rad, double step_m) {
  const double h = 1e-3 * step_m;
  const auto sd = [&](const Vec2& p) { return profile.signed_distance(rotate(p, -phase_rad)); };
  const Vec2 g(sd(q + Vec2(h, 0)) - sd(q - Vec2(h, 0)), sd(q + Vec2(0, h)) - sd(q - Vec2(0, h)));
  return g.norm() > 0 ? Vec2(g / g.norm()) : Vec2(0, 0);
}
}  // namespace

std::vector<WallPoint> step_face_candidates(const BooyProfile& profile, const Vec2& axis_m,
                                            double z_face_m, double phase_below_rad,
                                            double phase_above_rad, double depth_m, double dp_m) {
  std::vector<WallPoint> out;
  std::vector<double> rim_distance;
  const double R = profile.tip_radius_m(), spacing = dp_m / kFaceCandidatesPerDp;
  const int half = static_cast<int>(std::ceil(R / spacing));
  for (int i = -half; i <= half; ++i) {
    for (int j = -half; j <= half; ++j) {
      const Vec2 q = spacing * Vec2(i, j);
      const double below = profile.signed_distance(rotate(q, -phase_below_rad));
      const double above = profile.signed_distance(rotate(q, -phase_above_rad));
      const Vec2 at = axis_m + q;
      if (below < 0 && above > 0) {
        out.push_back({{at.x(), at.y(), z_face_m - depth_m}, {0, 0, 1}});
        rim_distance.push_back(std::min(-below, above));
      } else if (above < 0 && below > 0) {
        out.push_back({{at.x(), at.y(), z_face_m + depth_m}, {0, 0, -1}});
        rim_distance.push_back(std::min(-above, below));
      } else if (above < 0 && below < 0) {
        // Inside both slices: under a rim where one slice's side meets the other's face (a
        // concave edge seen from the fluid), the solid's layer at depth d is the quarter circle
        // of radius d about the rim, which neither the side's rows (they end on the face's
        // plane) nor the face's lattice (it ends on the rim) reach.
        const auto wedge = [&](double inside_m, double phase_rad, double side) {
          if (!(-inside_m < depth_m)) return;
          const double a = -inside_m, b = std::sqrt(depth_m * depth_m - a * a);
          const Vec2 n = outward_normal(profile, q, phase_rad, spacing);
          const Eigen::Vector3d normal = Eigen::Vector3d(a * n.x(), a * n.y(), -side * b).normalized();
          out.push_back({{at.x(), at.y(), z_face_m + side * b}, normal});
          rim_distance.push_back(0);
        };
        wedge(above, phase_above_rad, -1.0);  // the upper slice's side over the lower's face
        wedge(below, phase_below_rad, 1.0);   // the lower slice's side under the upper's face
      }
    }
  }
  std::vector<std::size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rim_distance[a] < rim_distance[b]; });
  std::vector<WallPoint> sorted;
  for (std::size_t i : order) sorted.push_back(out[i]);
  return sorted;
}

}  // namespace twinmix::geometry
