// Measured clearances of the cross-section (SI units): what `twinmix geometry` reports to check
// the construction against the closed forms.
#pragma once

#include <functional>
#include <vector>

#include "solver/geometry/extruder_geometry.h"

namespace twinmix::geometry {

// Minimum of f over the points of a chain of arcs: sampled, then refined by golden section.
double minimum_over_chain(const std::vector<Arc>& chain,
                          const std::function<double(const Vec2&)>& f);

// The profile's arcs as placed in the plane: turned by angle_rad about the origin, then moved to
// axis.
std::vector<Arc> placed_arcs(const BooyProfile& profile, double angle_rad, const Vec2& axis_m);

// Smallest distance between the two impellers' cross-sections when the left one's tips stand at
// angle_rad (the right one's at angle_rad + 90 deg).
double impeller_gap_m(const ExtruderGeometry& geometry, double angle_rad);
// Smallest distance from either impeller's cross-section to the barrel at that angle.
double barrel_clearance_m(const ExtruderGeometry& geometry, double angle_rad);

struct RangeOverTurn {
  double min_m, max_m;
};
// The same over a revolution, sampled at `angles` evenly spaced angles.
RangeOverTurn impeller_gap_over_turn(const ExtruderGeometry& geometry, int angles);
RangeOverTurn barrel_clearance_over_turn(const ExtruderGeometry& geometry, int angles);

}  // namespace twinmix::geometry
