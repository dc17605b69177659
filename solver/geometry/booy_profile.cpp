#include "solver/geometry/booy_profile.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace twinmix::geometry {

std::string BooyProfile::invalid_reason(double tip_radius_m, double root_radius_m) {
  if (!(root_radius_m > 0)) return "the root radius must be positive";
  if (!(root_radius_m < tip_radius_m)) return "the root radius must be smaller than the tip radius";
  // alpha > 0  <=>  psi < pi/4  <=>  C0 / (2 R_t) > cos(pi/4)  <=>  R_s > (sqrt 2 - 1) R_t
  if (!(root_radius_m > (std::sqrt(2.0) - 1) * tip_radius_m)) {
    std::ostringstream limit;
    limit << std::setprecision(4) << (std::sqrt(2.0) - 1) * tip_radius_m * 1e3;
    return "a two-lobed self-wiping profile needs R_s > (sqrt(2) - 1) R_t (= " + limit.str() +
           " mm here); below it the tip angle alpha = pi/2 - 2 psi is not positive";
  }
  return "";
}

BooyProfile::BooyProfile(double tip_radius_m, double root_radius_m)
    : tip_radius_m_(tip_radius_m), root_radius_m_(root_radius_m) {
  const std::string reason = invalid_reason(tip_radius_m, root_radius_m);
  if (!reason.empty()) throw std::invalid_argument(reason);
  const double Rt = tip_radius_m_, Rs = root_radius_m_, C0 = wiping_distance_m();
  const double alpha = tip_angle_rad(), psi = flank_half_angle_rad();
  // The flank of the first quadrant is traced by the tip edge of the partner screw: centred at
  // Q = -R_t (sin(alpha/2), cos(alpha/2)), it runs from the tip edge (at 45 deg seen from Q) to
  // the root (at pi/2 - alpha/2 seen from Q, where it is tangent to the root circle).
  const Vec2 q(-Rt * std::sin(alpha / 2), -Rt * std::cos(alpha / 2));
  cos_half_alpha_ = std::cos(alpha / 2), sin_half_alpha_ = std::sin(alpha / 2);
  flank_centre_ = q;
  tip_edge_ = Rt * Vec2(cos_half_alpha_, sin_half_alpha_);
  root_point_ = Rs * Vec2(sin_half_alpha_, cos_half_alpha_);
  const Arc flank{q, C0, M_PI / 4, psi};
  // Counter-clockwise: the whole tip on +x, the first-quadrant flank, the root on +y, the flank
  // of the second quadrant (the mirror image of the first across the y axis), then all four
  // turned by pi.
  const Arc half_turn[4] = {
      {Vec2::Zero(), Rt, -alpha / 2, alpha},
      flank,
      {Vec2::Zero(), Rs, M_PI / 2 - alpha / 2, alpha},
      {Vec2(-q.x(), q.y()), C0, M_PI / 2 + alpha / 2, psi},
  };
  for (const Arc& a : half_turn) arcs_.push_back(a);
  for (const Arc& a : half_turn) arcs_.push_back(a.rotated(M_PI));
}

double BooyProfile::flank_half_angle_rad() const {
  return std::acos(wiping_distance_m() / (2 * tip_radius_m_));
}

double BooyProfile::tip_angle_rad() const { return M_PI / 2 - 2 * flank_half_angle_rad(); }

double BooyProfile::area_m2() const {
  return area_below(arcs_, std::numeric_limits<double>::infinity());
}

double BooyProfile::perimeter_m() const {
  double p = 0;
  for (const Arc& a : arcs_) p += a.length();
  return p;
}

// The profile is convex and symmetric about both body axes, so the nearest boundary point of a
// point in the first quadrant lies in the first quadrant: the tip arc up to the tip edge P, the
// flank from P to the root point S (between the directions (1, 1)/sqrt 2 and S - Q from Q), and
// the root arc from S. The sector tests are cross products.
double BooyProfile::signed_distance(const Vec2& p) const {
  const Vec2 f(std::abs(p.x()), std::abs(p.y()));
  const double c = cos_half_alpha_, s = sin_half_alpha_;
  const bool tip_sector = f.y() * c - f.x() * s <= 0;   // angle <= alpha / 2
  const bool root_sector = f.y() * s - f.x() * c >= 0;  // angle >= pi/2 - alpha / 2
  const double r = f.norm();
  const double to_tip = tip_sector ? std::abs(r - tip_radius_m_) : (f - tip_edge_).norm();
  const double to_root = root_sector ? std::abs(r - root_radius_m_) : (f - root_point_).norm();
  const Vec2 d = f - flank_centre_;
  const double rq = d.norm();
  // Seen from Q the flank spans from direction (1, 1) to direction (s, c).
  const bool flank_sector = d.y() - d.x() >= 0 && d.x() * c - d.y() * s >= 0;
  const double C0 = wiping_distance_m();
  const double to_flank =
      flank_sector ? std::abs(rq - C0) : std::min((f - tip_edge_).norm(), (f - root_point_).norm());
  const bool inside = tip_sector ? r < tip_radius_m_ : (root_sector ? r < root_radius_m_ : rq < C0);
  const double distance = std::min({to_tip, to_flank, to_root});
  return inside ? -distance : distance;
}

// Star-shaped about the axis: within the angular sector of each first-quadrant arc, inside means
// inside that arc's circle.
bool BooyProfile::contains(const Vec2& p) const {
  const Vec2 f(std::abs(p.x()), std::abs(p.y()));
  const double c = cos_half_alpha_, s = sin_half_alpha_;
  if (f.y() * c - f.x() * s <= 0) return f.norm() < tip_radius_m_;
  if (f.y() * s - f.x() * c >= 0) return f.norm() < root_radius_m_;
  return (f - flank_centre_).norm() < wiping_distance_m();
}

}  // namespace twinmix::geometry
