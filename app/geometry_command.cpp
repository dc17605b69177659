// twinmix geometry: the extruder of a scene checked against its closed forms, pictured and
// exported.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"
#include "solver/geometry/cross_section_svg.h"
#include "solver/geometry/extruder.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/io/snapshot.h"

namespace twinmix::app {
namespace {

constexpr const char* kUsage =
    "usage: twinmix geometry SCENE.json [--json] [--svg FILE] [--z-mm Z] [--angle-deg A] "
    "[--export FILE.xdmf]\n"
    "  --json        the geometry report as JSON (docs/geometry.md lists the keys)\n"
    "  --svg FILE    the cross-section at z = Z mm (default: mid-length) with both impellers\n"
    "                turned A deg (default 0; particles are drawn at 0)\n"
    "  --export FILE all particles at t = 0 as HDF5 + XDMF (FILE.xdmf, FILE_00000.h5)\n";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Particles at t = 0 with the body (-1 for fluid), the wall layer (-1 for fluid) and the wall
// normal of each.
void export_particles(const geometry::ExtruderParticles& ep, const std::string& xdmf_path) {
  const std::filesystem::path path(xdmf_path);
  const std::string dir = path.has_parent_path() ? path.parent_path().string() : ".";
  io::SnapshotSeries series(dir, path.stem().string());
  const sph::Particles& ps = ep.setup.particles;
  io::Field body{"body", 1, std::vector<double>(ps.size(), -1)};
  io::Field layer{"layer", 1, std::vector<double>(ps.size(), -1)};
  io::Field normal{"normal", 3, std::vector<double>(3 * ps.size(), 0)};
  for (std::size_t w = 0; w < ps.n_wall(); ++w) {
    const std::size_t i = ps.n_fluid + w;
    body.values[i] = ps.body[w];
    layer.values[i] = ep.wall_layer[w];
    normal.values[3 * i] = ps.nx0[w], normal.values[3 * i + 1] = ps.ny0[w],
                      normal.values[3 * i + 2] = ps.nz0[w];
  }
  const std::string h5 = series.add(0, ps, {body, layer, normal});
  std::cerr << "wrote " << series.xdmf_path() << " and " << h5 << "\n";
}

void print_summary(const nlohmann::json& r) {
  const auto f = [&](const char* key) { return r[key].get<double>(); };
  std::printf("element               %s\n", r["element"].get<std::string>().c_str());
  std::printf("tip angle             %.4f deg (flank half-angle psi %.4f deg)\n",
              f("tip_angle_deg"), f("flank_half_angle_deg"));
  std::printf("C0, C, g              %.4f mm, %.4f mm, %.4f mm\n", f("wiping_distance_C0_mm"),
              f("centre_distance_C_mm"), f("gap_g_mm"));
  std::printf("gap over a turn       %.6f .. %.6f mm\n", f("gap_min_over_turn_mm"),
              f("gap_max_over_turn_mm"));
  std::printf("tip-barrel clearance  %.6f mm\n", f("tip_barrel_clearance_mm"));
  std::printf("profile area          %.4f mm^2\n", f("profile_area_mm2"));
  std::printf("free area, volume     %.4f mm^2, %.1f mm^3\n", f("free_area_mm2"),
              f("free_volume_mm3"));
  std::printf("periodic length       %.4f mm (twist %.3f deg, seam %.3f deg)\n",
              f("periodic_length_mm"), f("twist_deg"), f("seam_deg"));
  std::printf("particles             %zu fluid, %zu wall (%s, %zu layers), dp %.4g mm\n",
              r["fluid_particles"].get<std::size_t>(), r["wall_particles"].get<std::size_t>(),
              r["wall_model"].get<std::string>().c_str(), r["wall_layers"].get<std::size_t>(),
              f("dp_mm"));
  std::printf("fill fraction         %.4f requested, %.4f achieved\n", f("fill_fraction_requested"),
              f("fill_fraction_achieved"));
  std::printf("wall spacing          min %.4f dp, mean %.4f dp\n", f("wall_spacing_min_dp"),
              f("wall_spacing_mean_dp"));
  for (const auto& w : r["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
}

}  // namespace

int geometry_command(const Args& args) {
  if (args.empty() || args[0].rfind("--", 0) == 0) {
    std::cerr << kUsage;
    return 2;
  }
  refuse_unknown_options(args, "twinmix geometry",
                         {{"--svg", "--export", "--z-mm", "--angle-deg"}, {"--json"}});
  const scene::Resolution r = scene::resolve_text(read_file(args[0]));
  if (!r.ok()) {
    std::cerr << scene::format_errors(r.errors);
    return 1;
  }
  const scene::Scene& s = r.scene;
  const auto errors = geometry::check_extruder(s);
  if (!errors.empty()) {
    std::cerr << scene::format_errors(errors);
    return 1;
  }
  const std::string svg_path = flag_value(args, "--svg", "");
  const std::string export_path = flag_value(args, "--export", "");
  const geometry::ExtruderParticles ep = geometry::build_extruder_particles(s);
  if (!svg_path.empty()) {
    const geometry::ExtruderGeometry g(s);
    const double z_m = has_flag(args, "--z-mm") ? std::stod(flag_value(args, "--z-mm", "")) * 1e-3
                                                : g.length_m() / 2;
    const double angle_rad = std::stod(flag_value(args, "--angle-deg", "0")) * M_PI / 180;
    std::ofstream out(svg_path, std::ios::trunc);
    out << geometry::cross_section_svg(g, z_m, angle_rad, ep.fill_level_m, &ep);
    if (!out) throw std::runtime_error("cannot write " + svg_path);
    std::cerr << "wrote " << svg_path << "\n";
  }
  if (!export_path.empty()) export_particles(ep, export_path);
  const nlohmann::json report = geometry::geometry_report(s, ep);
  if (has_flag(args, "--json")) {
    std::cout << report.dump(2) << "\n";
  } else {
    print_summary(report);
  }
  return 0;
}

}  // namespace twinmix::app
