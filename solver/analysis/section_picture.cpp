#include "solver/analysis/section_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace twinmix::analysis {
namespace {

constexpr double kPlotWidthPx = 640;
constexpr double kMarginPx = 50;
constexpr double kTitlePx = 30;
constexpr double kBarWidthPx = 18;
constexpr double kBarGapPx = 20;
constexpr double kBarLabelPx = 110;
constexpr int kColourLevels = 64;  // cells of one level are merged into one rectangle
constexpr int kArrowsAcross = 32;  // about this many arrows along x
constexpr int kBarTicks = 5;

using Rgb = std::array<double, 3>;

struct Stop {
  double t;
  Rgb rgb;
};

// viridis (matplotlib) sampled at nine points
constexpr Stop kViridis[] = {
    {0.0, {68, 1, 84}},      {0.125, {72, 40, 120}},  {0.25, {62, 73, 137}},
    {0.375, {49, 104, 142}}, {0.5, {38, 130, 142}},   {0.625, {31, 158, 137}},
    {0.75, {53, 183, 121}},  {0.875, {110, 206, 88}}, {1.0, {253, 231, 37}}};
// RdBu reversed (ColorBrewer)
constexpr Stop kDiverging[] = {{0.0, {33, 102, 172}},
                               {0.25, {103, 169, 207}},
                               {0.5, {247, 247, 247}},
                               {0.75, {239, 138, 98}},
                               {1.0, {178, 24, 43}}};

template <std::size_t N>
std::string interpolate(const Stop (&stops)[N], double t) {
  t = std::clamp(t, 0.0, 1.0);
  std::size_t k = 1;
  while (k + 1 < N && stops[k].t < t) ++k;
  const Stop &a = stops[k - 1], &b = stops[k];
  const double f = (t - a.t) / (b.t - a.t);
  char out[8];
  std::snprintf(out, sizeof out, "#%02x%02x%02x",
                int(std::lround(a.rgb[0] + f * (b.rgb[0] - a.rgb[0]))),
                int(std::lround(a.rgb[1] + f * (b.rgb[1] - a.rgb[1]))),
                int(std::lround(a.rgb[2] + f * (b.rgb[2] - a.rgb[2]))));
  return out;
}

int level_of(double v, double lo, double hi) {
  const double t = hi > lo ? (v - lo) / (hi - lo) : 0.5;
  return std::clamp(int(std::floor(t * kColourLevels)), 0, kColourLevels - 1);
}

std::string number(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.3g", v);
  return out;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

struct Frame {
  double scale;  // px per mm
  double left, top, width, height;
  double px(double x_mm, const HeatMap& m) const { return left + (x_mm - m.x0_mm) * scale; }
  double py(double y_mm, const HeatMap& m) const {
    return top + height - (y_mm - m.y0_mm) * scale;  // y up
  }
};

void draw_cells(std::ostream& out, const HeatMap& m, const Frame& f) {
  const double cell = m.spacing_mm * f.scale;
  for (int j = 0; j < m.ny; ++j) {
    int i = 0;
    while (i < m.nx) {
      const double v = m.values[std::size_t(j) * m.nx + i];
      if (std::isnan(v)) {
        ++i;
        continue;
      }
      const int level = level_of(v, m.lo, m.hi);
      int end = i + 1;
      while (end < m.nx) {
        const double w = m.values[std::size_t(j) * m.nx + end];
        if (std::isnan(w) || level_of(w, m.lo, m.hi) != level) break;
        ++end;
      }
      out << "<rect x=\"" << number(f.left + i * cell) << "\" y=\""
          << number(f.top + f.height - (j + 1) * cell) << "\" width=\""
          << number((end - i) * cell + 0.3) << "\" height=\"" << number(cell + 0.3) << "\" fill=\""
          << scale_colour(m.scale, (level + 0.5) / kColourLevels) << "\"/>\n";
      i = end;
    }
  }
}

void draw_arrows(std::ostream& out, const HeatMap& m, const Frame& f) {
  if (m.arrow_u.size() != m.values.size() || m.arrow_v.size() != m.values.size()) return;
  const int every = std::max(1, m.nx / kArrowsAcross);
  double peak = 0;
  for (std::size_t p = 0; p < m.values.size(); ++p) {
    if (!std::isnan(m.arrow_u[p])) peak = std::max(peak, std::hypot(m.arrow_u[p], m.arrow_v[p]));
  }
  if (peak <= 0) return;
  const double longest_px = 0.9 * every * m.spacing_mm * f.scale;
  for (int j = every / 2; j < m.ny; j += every) {
    for (int i = every / 2; i < m.nx; i += every) {
      const std::size_t p = std::size_t(j) * m.nx + i;
      if (std::isnan(m.arrow_u[p]) || std::isnan(m.arrow_v[p])) continue;
      const double x = f.px(m.x0_mm + (i + 0.5) * m.spacing_mm, m);
      const double y = f.py(m.y0_mm + (j + 0.5) * m.spacing_mm, m);
      const double ux = m.arrow_u[p] / peak * longest_px, uy = -m.arrow_v[p] / peak * longest_px;
      out << "<line x1=\"" << number(x - ux / 2) << "\" y1=\"" << number(y - uy / 2) << "\" x2=\""
          << number(x + ux / 2) << "\" y2=\"" << number(y + uy / 2)
          << "\" stroke=\"black\" stroke-width=\"1\" marker-end=\"url(#head)\"/>\n";
    }
  }
}

void draw_walls(std::ostream& out, const HeatMap& m, const Frame& f) {
  const double radius_px = std::max(0.8, 0.3 * m.spacing_mm * f.scale);
  for (std::size_t k = 0; k < m.wall_x_mm.size() && k < m.wall_y_mm.size(); ++k) {
    out << "<circle cx=\"" << number(f.px(m.wall_x_mm[k], m)) << "\" cy=\""
        << number(f.py(m.wall_y_mm[k], m)) << "\" r=\"" << number(radius_px)
        << "\" fill=\"#404040\"/>\n";
  }
}

void draw_colour_bar(std::ostream& out, const HeatMap& m, const Frame& f) {
  const double x = f.left + f.width + kBarGapPx, top = f.top, h = f.height;
  for (int k = 0; k < kColourLevels; ++k) {
    const double y = top + h - (k + 1) * h / kColourLevels;
    out << "<rect x=\"" << number(x) << "\" y=\"" << number(y) << "\" width=\"" << kBarWidthPx
        << "\" height=\"" << number(h / kColourLevels + 0.3) << "\" fill=\""
        << scale_colour(m.scale, (k + 0.5) / kColourLevels) << "\"/>\n";
  }
  out << "<rect x=\"" << number(x) << "\" y=\"" << number(top) << "\" width=\"" << kBarWidthPx
      << "\" height=\"" << number(h) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k < kBarTicks; ++k) {
    const double t = double(k) / (kBarTicks - 1);
    const double y = top + h - t * h;
    out << "<text x=\"" << number(x + kBarWidthPx + 4) << "\" y=\"" << number(y + 4)
        << "\" font-size=\"11\">" << number(m.lo + t * (m.hi - m.lo)) << "</text>\n";
  }
  const double lx = x + kBarWidthPx + 50, ly = top + h / 2;
  out << "<text x=\"" << number(lx) << "\" y=\"" << number(ly) << "\" font-size=\"12\" "
      << "text-anchor=\"middle\" transform=\"rotate(90 " << number(lx) << " " << number(ly)
      << ")\">" << escape(m.unit) << "</text>\n";
}

void draw_axes(std::ostream& out, const HeatMap& m, const Frame& f) {
  out << "<rect x=\"" << number(f.left) << "\" y=\"" << number(f.top) << "\" width=\""
      << number(f.width) << "\" height=\"" << number(f.height)
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  const double x_hi = m.x0_mm + m.nx * m.spacing_mm, y_hi = m.y0_mm + m.ny * m.spacing_mm;
  const double bottom = f.top + f.height;
  out << "<text x=\"" << number(f.left) << "\" y=\"" << number(bottom + 15)
      << "\" font-size=\"11\" text-anchor=\"middle\">" << number(m.x0_mm) << "</text>\n"
      << "<text x=\"" << number(f.left + f.width) << "\" y=\"" << number(bottom + 15)
      << "\" font-size=\"11\" text-anchor=\"middle\">" << number(x_hi) << "</text>\n"
      << "<text x=\"" << number(f.left + f.width / 2) << "\" y=\"" << number(bottom + 30)
      << "\" font-size=\"12\" text-anchor=\"middle\">x (mm)</text>\n"
      << "<text x=\"" << number(f.left - 5) << "\" y=\"" << number(bottom)
      << "\" font-size=\"11\" text-anchor=\"end\">" << number(m.y0_mm) << "</text>\n"
      << "<text x=\"" << number(f.left - 5) << "\" y=\"" << number(f.top + 10)
      << "\" font-size=\"11\" text-anchor=\"end\">" << number(y_hi) << "</text>\n"
      << "<text x=\"" << number(f.left - 30) << "\" y=\"" << number(f.top + f.height / 2)
      << "\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 " << number(f.left - 30)
      << " " << number(f.top + f.height / 2) << ")\">y (mm)</text>\n";
}

}  // namespace

std::string scale_colour(ColourScale scale, double t) {
  return scale == ColourScale::Sequential ? interpolate(kViridis, t) : interpolate(kDiverging, t);
}

std::string render_svg(const HeatMap& m) {
  const double width_mm = std::max(m.nx * m.spacing_mm, 1e-9);
  Frame f;
  f.scale = kPlotWidthPx / width_mm;
  f.left = kMarginPx;
  f.top = kMarginPx + kTitlePx;
  f.width = kPlotWidthPx;
  f.height = m.ny * m.spacing_mm * f.scale;
  const double total_w = f.left + f.width + kBarGapPx + kBarWidthPx + kBarLabelPx;
  const double total_h = f.top + f.height + kMarginPx;
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(total_w) << "\" height=\""
      << number(total_h) << "\" viewBox=\"0 0 " << number(total_w) << " " << number(total_h)
      << "\" font-family=\"sans-serif\">\n"
      << "<defs><marker id=\"head\" markerWidth=\"6\" markerHeight=\"6\" refX=\"5\" refY=\"3\" "
      << "orient=\"auto\"><path d=\"M0,0 L6,3 L0,6 z\" fill=\"black\"/></marker></defs>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << number(f.left) << "\" y=\"" << number(kMarginPx) << "\" font-size=\"14\">"
      << escape(m.title) << "</text>\n"
      << "<rect x=\"" << number(f.left) << "\" y=\"" << number(f.top) << "\" width=\""
      << number(f.width) << "\" height=\"" << number(f.height) << "\" fill=\"#d0d0d0\"/>\n";
  draw_cells(out, m, f);
  draw_walls(out, m, f);
  draw_arrows(out, m, f);
  draw_axes(out, m, f);
  draw_colour_bar(out, m, f);
  out << "</svg>\n";
  return out.str();
}

}  // namespace twinmix::analysis
