// Wall particles on swept surfaces: a closed cross-section curve carried along z by a rigid
// screw motion (a helix of twist k, or a straight prism when k = 0), and the flat faces where the
// cross-section steps (between staggered discs). SI units; positions and normals at t = 0.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "solver/geometry/booy_profile.h"
#include "solver/geometry/closed_curve.h"

namespace twinmix::geometry {

// No two wall particles of one layer of one body are placed closer than this (in dp).
constexpr double kMinWallSpacing_dp = 0.9;

struct WallPoint {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;  // unit, pointing into the fluid
};

// The sweep of a curve given in the body frame: at height z its points are turned by
// phase0 + twist (z - z0) and shifted to the axis. An end that is an edge (a face of a staggered
// disc meets the sweep there) carries particles on it; elsewhere the rows stop half a spacing
// short, to continue seamlessly into the next piece.
struct Sweep {
  Vec2 axis_m = Vec2::Zero();
  double z0_m = 0, z1_m = 0;
  double phase0_rad = 0;
  double twist_rad_m = 0;
  bool edge_at_start = false, edge_at_end = false;
  // How far short of an edge end the row through a point of the curve stops (the point given
  // relative to the axis, turned to that end; at_end false for the start): a dummy layer at depth
  // d below a convex edge (the rim of an exposed face) turns into the face's layer at d below
  // the face, so its rows must end on that corner line, d short of the end (docs/physics.md,
  // "Walls"). Empty: every row runs to the end.
  std::function<double(const Vec2& at_end_point, bool at_end)> edge_inset_m = nullptr;
};

// Particles in rows along the sweep lines (helices; straight lines when k = 0). The rows are
// spaced dp apart as measured across them within the surface, whose metric for the sweep X(s, z)
// = (R(k z) c(s), z) is ds^2 + 2 k r cos(b) ds dz + (1 + k^2 r^2) dz^2 (b the angle between the
// curve and the circle through the point): the distance between neighbouring rows is
// ds sqrt((1 + k^2 r^2 sin^2 b) / (1 + k^2 r^2)). A row runs along every sharp corner of the curve
// (the tips' edges, the barrel's ridges), so that no two rows straddle an edge. Along a row the
// particles are about dp apart on the helix of length (z1 - z0) sqrt(1 + k^2 r^2).
// fluid_outside: the fluid lies outside the curve (an impeller) or inside it (the barrel).
std::vector<WallPoint> sample_sweep(const ClosedCurve& curve, const Sweep& sweep, double dp_m,
                                    bool fluid_outside);

// The flat face at z_face where an impeller's cross-section turns from phase_below to phase_above:
// the part of the lower slice the upper does not cover (at depth_m below the face, normal +z) and
// the part of the upper slice the lower does not cover (depth_m above, normal -z). Returns
// candidates on a lattice of spacing dp / 10, nearest the face's rim first: placed after the
// sweeps' edge particles and thinned to kMinWallSpacing_dp, they fill the face from its rim inward.
std::vector<WallPoint> step_face_candidates(const BooyProfile& profile, const Vec2& axis_m,
                                            double z_face_m, double phase_below_rad,
                                            double phase_above_rad, double depth_m, double dp_m);

// Number of intervals along a line of the given length: about one per dp, none shorter than
// kMinWallSpacing_dp.
int intervals_along(double length_m, double dp_m);

}  // namespace twinmix::geometry
