#include "solver/geometry/fill_level.h"

#include <cmath>
#include <limits>

namespace twinmix::geometry {
namespace {

// Simpson steps along a screw piece: one per half degree of turn keeps the quadrature error of
// the smooth area-versus-angle curve far below 1e-6 of the volume.
constexpr double kQuadratureStep_rad = 0.5 * M_PI / 180;
constexpr int kLevelBisections = 60;

double impeller_area_below(const Impeller& imp, double angle_rad, double level_m) {
  double area = 0;
  for (const Arc& a : imp.profile().arcs()) {
    area += a.rotated(angle_rad).translated(imp.axis()).x_dy_below(level_m);
  }
  return area;
}

double free_area_at_phase(const ExtruderGeometry& g, double phase_rad, double level_m) {
  double area = area_below(g.barrel().boundary(), level_m);
  for (int i = 0; i < 2; ++i) {
    area -=
        impeller_area_below(g.impeller(i), phase_rad + g.impeller(i).phase_offset_rad(), level_m);
  }
  return area;
}

}  // namespace

double free_area_below_m2(const ExtruderGeometry& g, double z_m, double level_m) {
  return free_area_at_phase(g, g.layout().phase(z_m), level_m);
}

double free_volume_below_m3(const ExtruderGeometry& g, double level_m) {
  double volume = 0;
  for (const AxialPiece& piece : g.layout().pieces()) {
    const double length = piece.z1_m - piece.z0_m;
    if (piece.twist_rad_m == 0) {
      volume += length * free_area_at_phase(g, piece.phase0_rad, level_m);
      continue;
    }
    int n = static_cast<int>(std::ceil(std::abs(piece.twist_rad_m) * length / kQuadratureStep_rad));
    n += n % 2;  // Simpson needs an even count
    const double h = length / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 == 1 ? 4 : 2);
      sum += w * free_area_at_phase(g, piece.phase(piece.z0_m + i * h), level_m);
    }
    volume += sum * h / 3;
  }
  return volume;
}

double free_volume_m3(const ExtruderGeometry& g) {
  return g.length_m() * (g.barrel().area_m2() - 2 * g.profile().area_m2());
}

double fill_level_m(const ExtruderGeometry& g, double fraction) {
  if (fraction >= 1) return std::numeric_limits<double>::infinity();
  const double target = fraction * free_volume_m3(g);
  const double R = g.barrel().bore_radius_m();
  double lo = -R, hi = R;
  for (int k = 0; k < kLevelBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (free_volume_below_m3(g, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace twinmix::geometry
