#include "solver/geometry/cross_section_svg.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "solver/geometry/measurements.h"

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180;
constexpr double kMargin_mm = 10;      // around the barrel's bores, for the wall and labels
constexpr double kTitleBand_mm = 17;   // above the picture
constexpr double kLegendBand_mm = 19;  // below it
constexpr double kScaleBar_mm = 10;
constexpr const char* kFluidColour = "#9ecae1";
constexpr const char* kBarrelColour = "#969696";
constexpr const char* kImpellerColour = "#d9d9d9";
constexpr const char* kInkColour = "#252525";
constexpr const char* kParticleColours[] = {"#525252", "#d94801", "#6a51a3"};  // by body
constexpr const char* kFluidParticleColour = "#08519c";

// Coordinates, to a micrometre.
std::string num(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << v;
  return s.str();
}

// Figures for a reader: four significant digits.
std::string fig(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << (std::abs(v) < 1e-9 ? 0.0 : v);  // rounding noise reads 0
  return s.str();
}

// A closed chain of arcs as SVG path data in mm (y up: drawn inside a flipped group, where the
// sweep flag 1 is counter-clockwise).
std::string arc_path(const std::vector<Arc>& chain) {
  std::ostringstream d;
  const Vec2 start = chain.front().start() / kMm;
  d << "M " << num(start.x()) << " " << num(start.y());
  for (const Arc& a : chain) {
    // Split arcs longer than a half turn so that each SVG arc is unambiguous.
    const int pieces = std::abs(a.sweep_rad) > M_PI ? 2 : 1;
    for (int k = 1; k <= pieces; ++k) {
      const Vec2 end = a.point(a.start_rad + a.sweep_rad * k / pieces) / kMm;
      d << " A " << num(a.radius / kMm) << " " << num(a.radius / kMm) << " 0 0 "
        << (a.sweep_rad > 0 ? 1 : 0) << " " << num(end.x()) << " " << num(end.y());
    }
  }
  d << " Z";
  return d.str();
}

}  // namespace

std::string cross_section_svg(const ExtruderGeometry& g, double z_m, double angle_rad,
                              double fill_level_m, const ExtruderParticles* particles) {
  const double Rb = g.barrel().bore_radius_m() / kMm, half_c = g.centre_distance_m() / 2 / kMm;
  const double x0 = -half_c - Rb - kMargin_mm, x1 = half_c + Rb + kMargin_mm;
  const double y0 = -Rb - kMargin_mm, y1 = Rb + kMargin_mm;
  const double width = x1 - x0, height = (y1 - y0) + kTitleBand_mm + kLegendBand_mm;
  const double z = g.layout().wrap_z(z_m);
  std::ostringstream svg;
  // Outer coordinates: x in mm, y in mm downwards from the top of the title band.
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << num(x0) << " 0 " << num(width)
      << " " << num(height) << "\" width=\"" << num(width * 8) << "\" height=\"" << num(height * 8)
      << "\" font-family=\"sans-serif\">\n";
  svg << "<rect x=\"" << num(x0) << "\" y=\"0\" width=\"" << num(width) << "\" height=\""
      << num(height) << "\" fill=\"white\"/>\n";
  const AxialPiece& piece = g.layout().pieces()[g.layout().piece_at(z)];
  const std::string element = piece.twist_rad_m != 0 ? "screw" : "kneading disc";
  const auto text = [&](double y, double size, const std::string& line) {
    svg << "<text x=\"" << num(x0 + 2) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size)
        << "\" fill=\"" << kInkColour << "\">" << line << "</text>\n";
  };
  text(5.5, 3.1,
       "z = " + fig(z / kMm) + " mm: " + element + " (section " +
           std::to_string(piece.section + 1) + "), impellers turned " + fig(angle_rad / kDeg) +
           " deg from t = 0");
  text(10, 2.5,
       "R_t " + fig(g.profile().tip_radius_m() / kMm) + ", R_s " +
           fig(g.profile().root_radius_m() / kMm) + ", R_b " + fig(Rb) + ", C " + fig(2 * half_c) +
           ", g " + fig(g.gap_m() / kMm) + " mm; tip angle " +
           fig(g.profile().tip_angle_rad() / kDeg) + " deg");
  const double left_tips = wrap_angle(g.impeller(0).slice_angle_rad(z, 0) + angle_rad) / kDeg;
  const double right_tips = wrap_angle(g.impeller(1).slice_angle_rad(z, 0) + angle_rad) / kDeg;
  text(14, 2.5,
       "tips of the left impeller at " + fig(left_tips) + " deg, of the right at " +
           fig(right_tips) + " deg from +x; seen from +z");

  // The picture, y up, origin midway between the axes.
  const double cy = kTitleBand_mm + y1;
  svg << "<g transform=\"translate(0 " << num(cy) << ") scale(1 -1)\">\n";
  const std::string bores = arc_path(g.barrel().boundary());
  svg << "<defs><clipPath id=\"below-level\"><rect x=\"" << num(x0) << "\" y=\"" << num(y0)
      << "\" width=\"" << num(width) << "\" height=\""
      << num(std::isfinite(fill_level_m) ? fill_level_m / kMm - y0 : y1 - y0)
      << "\"/></clipPath></defs>\n";
  svg << "<path d=\"M " << num(x0 + 2) << " " << num(y0 + 2) << " H " << num(x1 - 2) << " V "
      << num(y1 - 2) << " H " << num(x0 + 2) << " Z " << bores << "\" fill=\"" << kBarrelColour
      << "\" fill-rule=\"evenodd\" stroke=\"" << kInkColour << "\" stroke-width=\"0.3\"/>\n";
  svg << "<path d=\"" << bores << "\" fill=\"" << kFluidColour
      << "\" clip-path=\"url(#below-level)\"/>\n";
  for (int i = 0; i < 2; ++i) {
    const Impeller& imp = g.impeller(i);
    const double phi = imp.slice_angle_rad(z, 0) + angle_rad;
    svg << "<path d=\"" << arc_path(placed_arcs(imp.profile(), phi, imp.axis())) << "\" fill=\""
        << kImpellerColour << "\" stroke=\"" << kInkColour << "\" stroke-width=\"0.3\"/>\n";
    const Vec2 a = imp.axis() / kMm;
    svg << "<path d=\"M " << num(a.x() - 1.5) << " " << num(a.y()) << " h 3 M " << num(a.x()) << " "
        << num(a.y() - 1.5) << " v 3\" stroke=\"" << kInkColour << "\" stroke-width=\"0.25\"/>\n";
  }
  if (std::isfinite(fill_level_m)) {
    svg << "<path d=\"M " << num(x0 + 2) << " " << num(fill_level_m / kMm) << " H " << num(x1 - 2)
        << "\" stroke=\"" << kFluidParticleColour
        << "\" stroke-width=\"0.25\" stroke-dasharray=\"1 1\"/>\n";
  }
  if (particles != nullptr && angle_rad == 0) {
    // Particles within half a spacing of the plane; impeller wall particles are carried along
    // their sweep onto the plane, where they lie on the drawn outline.
    const sph::Particles& ps = particles->setup.particles;
    // Half a lattice spacing either side, both ends included: one or two layers of particles.
    const double half_slab = 0.5 * std::max(particles->dp_m, particles->dz_m) * (1 + 1e-9);
    const double L = g.length_m();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (std::abs(std::remainder(ps.z[i] - z, L)) > half_slab) continue;
      Vec2 at(ps.x[i], ps.y[i]);
      const char* colour = kFluidParticleColour;
      if (!ps.is_fluid(i)) {
        const int body = ps.body[i - ps.n_fluid];
        colour = kParticleColours[body];
        if (body != kBarrelBody) {
          const Impeller& imp = g.impeller(body - kLeftImpellerBody);
          const double turn = imp.slice_angle_rad(z, 0) - imp.slice_angle_rad(ps.z[i], 0);
          at = imp.axis() + rotate(at - imp.axis(), piece.twist_rad_m != 0 ? turn : 0.0);
        }
      }
      svg << "<circle cx=\"" << num(at.x() / kMm) << "\" cy=\"" << num(at.y() / kMm) << "\" r=\""
          << num(0.3 * particles->dp_m / kMm) << "\" fill=\"" << colour << "\"/>\n";
    }
  }
  svg << "</g>\n";

  // Legend and scale bar below the picture.
  const double ly = kTitleBand_mm + (y1 - y0) + 6;
  const auto swatch = [&](double x, const char* colour, const std::string& label) {
    svg << "<rect x=\"" << num(x) << "\" y=\"" << num(ly - 3)
        << "\" width=\"4\" height=\"3\" fill=\"" << colour << "\" stroke=\"" << kInkColour
        << "\" stroke-width=\"0.2\"/><text x=\"" << num(x + 5) << "\" y=\"" << num(ly)
        << "\" font-size=\"3\" fill=\"" << kInkColour << "\">" << label << "</text>\n";
  };
  swatch(x0 + 2, kBarrelColour, "barrel (body 0)");
  swatch(x0 + 32, kImpellerColour, "impellers (bodies 1, 2)");
  swatch(x0 + 78, kFluidColour, "fluid");
  svg << "<path d=\"M " << num(x1 - 4 - kScaleBar_mm) << " " << num(ly) << " h "
      << num(kScaleBar_mm) << "\" stroke=\"" << kInkColour << "\" stroke-width=\"0.5\"/><text x=\""
      << num(x1 - 4 - kScaleBar_mm) << "\" y=\"" << num(ly - 1.5) << "\" font-size=\"3\" fill=\""
      << kInkColour << "\">" << static_cast<int>(kScaleBar_mm) << " mm</text>\n";
  const std::string dots = particles != nullptr && angle_rad == 0
                               ? "; dots: the particles within half a spacing of the plane (dp = " +
                                     fig(particles->dp_m / kMm) + " mm)"
                               : "";
  text(ly + 6, 2.5,
       "Both impellers turn counter-clockwise at " + fig(g.omega_rad_s()) +
           " rad/s; periodic length " + fig(g.length_m() / kMm) + " mm");
  if (!dots.empty()) text(ly + 9.5, 2.5, dots.substr(2));
  if (std::isfinite(fill_level_m)) {
    text(ly + 13, 2.5, "dashed: the fill level, y = " + fig(fill_level_m / kMm) + " mm");
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace twinmix::geometry
