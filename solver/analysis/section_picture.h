// SVG pictures of a field on a plane section: cells coloured by value, an optional field of
// direction arrows, a colour bar with its unit, and axes in mm.
#pragma once

#include <string>
#include <vector>

namespace twinmix::analysis {

enum class ColourScale {
  Sequential,  // viridis, for magnitudes
  Diverging,   // blue - white - red, symmetric about zero, for signed values
};

struct HeatMap {
  std::string title;  // e.g. "axial velocity, z = 50.0 mm, t = 60.0 s"
  std::string unit;   // label of the colour bar, e.g. "axial velocity (mm/s)"
  int nx = 0, ny = 0;
  double x0_mm = 0, y0_mm = 0, spacing_mm = 1;
  std::vector<double> values;  // nx * ny, i fastest; NaN cells are not drawn
  ColourScale scale = ColourScale::Sequential;
  double lo = 0, hi = 1;                     // colour range
  std::vector<double> arrow_u, arrow_v;      // optional in-plane direction field (same layout)
  std::vector<double> wall_x_mm, wall_y_mm;  // optional wall points, drawn as dark dots
};

// The colour of value t in [0, 1] on the scale, as "#rrggbb".
std::string scale_colour(ColourScale scale, double t);

// The whole SVG document.
std::string render_svg(const HeatMap& map);

}  // namespace twinmix::analysis
