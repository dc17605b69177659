#include "solver/analysis/sections_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "solver/analysis/error_indicators.h"
#include "solver/analysis/fluid_set.h"
#include "solver/analysis/plane_sampling.h"
#include "solver/analysis/section_picture.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

constexpr double kMmPerM = 1e3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The section grid over the x-y extent of all particles (walls included), spacing dp; along a
// periodic axis it spans the box exactly.
PlaneGrid section_grid(const sph::Simulation& sim, double z_m) {
  const sph::Particles& ps = sim.particles();
  const sph::Domain& d = sim.domain();
  const double dp = sim.constants().dp_m;
  PlaneGrid g;
  g.z_m = d.wrap_position(2, z_m);
  g.spacing_m = dp;
  const std::vector<double>* coord[2] = {&ps.x, &ps.y};
  double origin[2];
  int count[2];
  for (int a = 0; a < 2; ++a) {
    if (d.periodic[a]) {
      count[a] = std::max(1, int(std::lround(d.length(a) / dp)));
      origin[a] = d.lo[a];
      continue;
    }
    const auto [lo, hi] = std::minmax_element(coord[a]->begin(), coord[a]->end());
    origin[a] = *lo;
    count[a] = std::max(1, int(std::ceil((*hi - *lo) / dp)));
  }
  g.x0_m = origin[0], g.y0_m = origin[1], g.nx = count[0], g.ny = count[1];
  // Along a periodic axis the cells must tile the box: stretch the spacing a little if needed.
  if (d.periodic[0]) g.spacing_m = d.length(0) / g.nx;
  if (d.periodic[1] && !d.periodic[0]) g.spacing_m = d.length(1) / g.ny;
  return g;
}

struct Section {
  PlaneGrid grid;
  // m/s and 1/s per grid point, NaN outside the fluid; ftle is the standard (singular-value)
  // FTLE, ftle_eq11 the paper's eq. (11) (solver/analysis/ftle.h).
  std::vector<double> vx, vy, vz, ftle, ftle_eq11;
  std::vector<double> wall_x_mm, wall_y_mm;  // wall particles within dp of the plane
};

Section sample_section(const sph::Simulation& sim, double z_m, const FtleAnalysis* ftle) {
  const sph::Particles& ps = sim.particles();
  Section s{section_grid(sim, z_m), {}, {}, {}, {}, {}, {}, {}};
  const double window = sim.constants().dp_m;
  for (std::size_t i = ps.n_fluid; i < ps.size(); ++i) {
    if (std::abs(sim.domain().wrap_delta(2, ps.z[i] - s.grid.z_m)) >= window) continue;
    s.wall_x_mm.push_back(ps.x[i] * kMmPerM), s.wall_y_mm.push_back(ps.y[i] * kMmPerM);
  }
  const sph::Particles fluid = fluid_positions(ps);
  const std::size_t n = ps.n_fluid;
  const std::vector<double> vx(ps.vx.begin(), ps.vx.begin() + n),
      vy(ps.vy.begin(), ps.vy.begin() + n), vz(ps.vz.begin(), ps.vz.begin() + n);
  PlaneSample v =
      sample_plane(s.grid, fluid, sim.domain(), sim.constants().kernel, {&vx, &vy, &vz});
  s.vx = std::move(v.fields[0]), s.vy = std::move(v.fields[1]), s.vz = std::move(v.fields[2]);
  s.ftle.assign(s.grid.size(), kNaN);
  s.ftle_eq11.assign(s.grid.size(), kNaN);
  if (ftle && ftle->has_field()) {
    // The forward FTLE lives at the positions of the window start; volumes from the current state.
    const std::vector<std::uint32_t> slot = fluid_slots(ps);
    sph::Particles start;
    start.x = ftle->field_x(), start.y = ftle->field_y(), start.z = ftle->field_z();
    start.mass.resize(n), start.rho.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      start.mass[slot[i]] = ps.mass[i], start.rho[slot[i]] = ps.rho[i];
    start.n_fluid = n;
    PlaneSample f = sample_plane(s.grid, start, sim.domain(), sim.constants().kernel,
                                 {&ftle->field().sigma, &ftle->field().sigma_eq11});
    // Only where the current state has fluid, so that all pictures share one outline.
    for (std::size_t p = 0; p < s.grid.size(); ++p) {
      if (!std::isnan(s.vz[p])) s.ftle[p] = f.fields[0][p], s.ftle_eq11[p] = f.fields[1][p];
    }
  }
  return s;
}

// Mean and largest of a field over the grid points that hold a value.
struct FieldStats {
  std::size_t points = 0;
  double sum = 0, max = -INFINITY;
  void add(double x) {
    if (std::isnan(x)) return;
    ++points, sum += x, max = std::max(max, x);
  }
  double mean() const { return sum / double(points); }
};

// The axial velocity over the fluid points of a section: mean, mean magnitude, standard
// deviation, and the 1st and 99th percentiles (nearest rank), robust against one odd point.
struct AxialStats {
  double mean = 0, mean_abs = 0, std = 0, p01 = 0, p99 = 0;
};

AxialStats axial_stats(std::vector<double> v) {
  AxialStats a;
  if (v.empty()) return a;
  const double n = double(v.size());
  for (double x : v) a.mean += x, a.mean_abs += std::abs(x);
  a.mean /= n, a.mean_abs /= n;
  for (double x : v) a.std += (x - a.mean) * (x - a.mean);
  a.std = std::sqrt(a.std / n);
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) { return v[std::size_t(std::floor(q * double(v.size() - 1)))]; };
  a.p01 = rank(0.01), a.p99 = rank(0.99);
  return a;
}

std::string section_name(double z_mm) {
  char name[64];
  std::snprintf(name, sizeof name, "section_z%07.2fmm", z_mm);
  return name;
}

void write_csv(const std::string& path, const Section& s, double t_s) {
  std::ofstream out(path);
  out << "# flow section z = " << s.grid.z_m * kMmPerM << " mm, t = " << t_s
      << " s; empty values: outside the fluid\n"
      << "x_mm,y_mm,vx_mm_s,vy_mm_s,vz_mm_s,in_plane_speed_mm_s,ftle_1_s,ftle_eq11_1_s\n";
  auto cell = [&](double v) { return std::isnan(v) ? std::string() : std::to_string(v); };
  for (int j = 0; j < s.grid.ny; ++j) {
    for (int i = 0; i < s.grid.nx; ++i) {
      const std::size_t p = std::size_t(j) * s.grid.nx + i;
      const double speed = std::hypot(s.vx[p], s.vy[p]) * kMmPerM;
      out << s.grid.x(i) * kMmPerM << ',' << s.grid.y(j) * kMmPerM << ',' << cell(s.vx[p] * kMmPerM)
          << ',' << cell(s.vy[p] * kMmPerM) << ',' << cell(s.vz[p] * kMmPerM) << ',' << cell(speed)
          << ',' << cell(s.ftle[p]) << ',' << cell(s.ftle_eq11[p]) << '\n';
    }
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

HeatMap heat_map(const Section& s, std::string title, std::string unit, std::vector<double> values,
                 ColourScale scale) {
  HeatMap m;
  m.title = std::move(title), m.unit = std::move(unit);
  m.nx = s.grid.nx, m.ny = s.grid.ny;
  m.x0_mm = s.grid.x0_m * kMmPerM, m.y0_mm = s.grid.y0_m * kMmPerM;
  m.spacing_mm = s.grid.spacing_m * kMmPerM;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (scale == ColourScale::Diverging) hi = std::max(std::abs(lo), std::abs(hi)), lo = -hi;
  if (hi <= lo) hi = lo + 1;
  m.lo = lo, m.hi = hi, m.scale = scale, m.values = std::move(values);
  m.wall_x_mm = s.wall_x_mm, m.wall_y_mm = s.wall_y_mm;
  return m;
}

}  // namespace

SectionsAnalysis::SectionsAnalysis(const scene::Scene& scene, const sph::Simulation&,
                                   const FtleAnalysis* ftle)
    : z_mm_(scene.analysis.value("sections_z_mm", std::vector<double>{})), ftle_(ftle) {}

void SectionsAnalysis::finish(const sph::Simulation& sim, io::RunResult& result,
                              const std::string& out_dir) {
  nlohmann::json list = nlohmann::json::array();
  if (count_non_finite(sim.particles()) > 0) {
    result.diagnostics["sections"] = {{"skipped", "non-finite fluid particles"}};
    return;
  }
  const std::string dir = out_dir.empty() ? std::string() : out_dir + "/sections";
  if (!dir.empty()) std::filesystem::create_directories(dir);
  for (double z_mm : z_mm_) {
    const Section s = sample_section(sim, z_mm / kMmPerM, ftle_);
    const std::size_t np = s.grid.size();
    std::vector<double> speed(np), axial(np), u(np), v(np), fluid_axial;
    double peak = 0;
    FieldStats ftle_std, ftle_eq11;
    for (std::size_t p = 0; p < np; ++p) {
      u[p] = s.vx[p] * kMmPerM, v[p] = s.vy[p] * kMmPerM;
      speed[p] = std::hypot(u[p], v[p]), axial[p] = s.vz[p] * kMmPerM;
      if (std::isnan(axial[p])) continue;
      fluid_axial.push_back(axial[p]);
      peak = std::max(peak, speed[p]);
      ftle_std.add(s.ftle[p]), ftle_eq11.add(s.ftle_eq11[p]);
    }
    const double cell_mm2 = std::pow(s.grid.spacing_m * kMmPerM, 2);
    const bool any = !fluid_axial.empty();
    auto or_null = [any](double x) { return any ? nlohmann::json(x) : nlohmann::json(); };
    const AxialStats vz = axial_stats(fluid_axial);
    nlohmann::json entry = {
        {"z_mm", s.grid.z_m * kMmPerM},
        {"t_s", sim.time()},
        {"grid",
         {{"nx", s.grid.nx}, {"ny", s.grid.ny}, {"spacing_mm", s.grid.spacing_m * kMmPerM}}},
        {"fluid_area_mm2", double(fluid_axial.size()) * cell_mm2},
        {"peak_in_plane_speed_mm_s", or_null(peak)},
        {"mean_axial_velocity_mm_s", or_null(vz.mean)},
        {"mean_abs_axial_velocity_mm_s", or_null(vz.mean_abs)},
        {"std_axial_velocity_mm_s", or_null(vz.std)},
        {"p01_axial_velocity_mm_s", or_null(vz.p01)},
        {"p99_axial_velocity_mm_s", or_null(vz.p99)}};
    if (ftle_std.points) {
      entry["ftle_mean_1_s"] = ftle_std.mean(), entry["ftle_max_1_s"] = ftle_std.max;
      entry["ftle_window_s"] = {ftle_->field_start_s(), ftle_->field_end_s()};
    }
    if (ftle_eq11.points) {
      entry["ftle_eq11_mean_1_s"] = ftle_eq11.mean(), entry["ftle_eq11_max_1_s"] = ftle_eq11.max;
    }
    if (!dir.empty()) {
      const std::string base = section_name(s.grid.z_m * kMmPerM);
      char where[96];
      std::snprintf(where, sizeof where, "z = %.2f mm, t = %.3g s", s.grid.z_m * kMmPerM,
                    sim.time());
      write_csv(dir + "/" + base + ".csv", s, sim.time());
      HeatMap in_plane = heat_map(s, std::string("in-plane velocity, ") + where,
                                  "in-plane speed (mm/s)", speed, ColourScale::Sequential);
      in_plane.arrow_u = u, in_plane.arrow_v = v;
      write_text(dir + "/" + base + "_in_plane.svg", render_svg(in_plane));
      write_text(dir + "/" + base + "_axial.svg",
                 render_svg(heat_map(s, std::string("axial velocity, ") + where,
                                     "axial velocity v_z (mm/s)", axial, ColourScale::Diverging)));
      nlohmann::json files = {base + ".csv", base + "_in_plane.svg", base + "_axial.svg"};
      if (ftle_std.points) {
        write_text(dir + "/" + base + "_ftle.svg",
                   render_svg(heat_map(s, std::string("FTLE, ") + where, "FTLE (1/s)", s.ftle,
                                       ColourScale::Sequential)));
        files.push_back(base + "_ftle.svg");
      }
      for (auto& f : files) f = "sections/" + f.get<std::string>();
      entry["files"] = files;
    }
    list.push_back(entry);
  }
  result.diagnostics["sections"] = list;
}

}  // namespace twinmix::analysis
