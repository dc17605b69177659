#include "solver/geometry/arc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twinmix::geometry {
namespace {

constexpr double kTwoPi = 2 * M_PI;

// Antiderivative of x dy along a circle: x = cx + R cos(phi), dy = R cos(phi) dphi.
double x_dy_antiderivative(const Arc& a, double phi) {
  const double R = a.radius;
  return a.centre.x() * R * std::sin(phi) + R * R * (0.5 * phi + 0.25 * std::sin(2 * phi));
}

}  // namespace

Vec2 rotate(const Vec2& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double wrap_angle(double angle_rad) {
  double a = std::fmod(angle_rad, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a >= kTwoPi ? 0 : a;
}

Vec2 Arc::point(double angle_rad) const {
  return centre + radius * Vec2(std::cos(angle_rad), std::sin(angle_rad));
}

double Arc::length() const { return radius * std::abs(sweep_rad); }

bool Arc::covers(double angle_rad) const {
  const double from_start =
      sweep_rad >= 0 ? wrap_angle(angle_rad - start_rad) : wrap_angle(start_rad - angle_rad);
  return from_start <= std::abs(sweep_rad);
}

double Arc::distance(const Vec2& p) const {
  const Vec2 d = p - centre;
  const double r = d.norm();
  if (r > 0 && covers(std::atan2(d.y(), d.x()))) return std::abs(r - radius);
  return std::min((p - start()).norm(), (p - end()).norm());
}

double Arc::x_dy_below(double level_m) const {
  const double lo = std::min(start_rad, start_rad + sweep_rad);
  const double hi = std::max(start_rad, start_rad + sweep_rad);
  const double sign = sweep_rad >= 0 ? 1 : -1;
  if (level_m >= centre.y() + radius) {
    return sign * (x_dy_antiderivative(*this, hi) - x_dy_antiderivative(*this, lo));
  }
  if (level_m <= centre.y() - radius) return 0;
  // y < level  <=>  sin(phi) < s  <=>  phi in (a - (pi + 2 a), a) + 2 pi m, a = asin(s).
  const double a = std::asin((level_m - centre.y()) / radius);
  const double width = M_PI + 2 * a;
  double sum = 0;
  const int m_lo = static_cast<int>(std::floor((lo - a) / kTwoPi));
  const int m_hi = static_cast<int>(std::ceil((hi - a + width) / kTwoPi));
  for (int m = m_lo; m <= m_hi; ++m) {
    const double top = a + kTwoPi * m;
    const double from = std::max(lo, top - width), to = std::min(hi, top);
    if (to > from) sum += x_dy_antiderivative(*this, to) - x_dy_antiderivative(*this, from);
  }
  return sign * sum;
}

Arc Arc::rotated(double angle_rad) const {
  return {rotate(centre, angle_rad), radius, start_rad + angle_rad, sweep_rad};
}

Arc Arc::translated(const Vec2& by) const { return {centre + by, radius, start_rad, sweep_rad}; }

double area_below(const std::vector<Arc>& chain, double level_m) {
  double area = 0;
  for (const Arc& a : chain) area += a.x_dy_below(level_m);
  return area;
}

double distance_to_chain(const std::vector<Arc>& chain, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Arc& a : chain) d = std::min(d, a.distance(p));
  return d;
}

}  // namespace twinmix::geometry
