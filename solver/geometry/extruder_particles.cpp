#include "solver/geometry/extruder_particles.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "solver/geometry/extruder.h"
#include "solver/geometry/fill_level.h"
#include "solver/geometry/packing_cache.h"
#include "solver/geometry/particle_packing.h"
#include "solver/geometry/point_hash.h"
#include "solver/geometry/sweep_distance.h"
#include "solver/geometry/wall_layers.h"
#include "solver/geometry/wall_sampling.h"
#include "solver/sph/constants.h"

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;
// A wall candidate is kept when its exact depth below the surface matches its layer to within
// this (in dp): candidates placed from one piece's own sweep that a neighbouring piece covers or
// exposes (near staggered faces) are dropped there, and the face candidates take over.
constexpr double kLayerTolerance_dp = 0.02;
// Vertex spacing of the polylines that carry the exact arcs, in dp.
constexpr double kCurveVertexSpacing_dp = 0.01;
// Rays that trace a layer's cross-section inside an impeller: 0.08 mm apart at the paper's tips.
constexpr int kLevelCurveRays = 2048;

// The cross-section curves of each layer of the impellers, shared by the pieces of equal twist.
class LayerCurves {
 public:
  LayerCurves(const BooyProfile& profile, double dp) : profile_(profile), dp_(dp) {}
  const ClosedCurve& get(double twist, double depth) {
    const auto key = std::make_pair(twist, depth);
    auto it = curves_.find(key);
    if (it != curves_.end()) return it->second;
    if (depth == 0) {
      return curves_
          .emplace(key, ClosedCurve::from_arcs(profile_.arcs(), kCurveVertexSpacing_dp * dp_))
          .first->second;
    }
    const BooyProfile& p = profile_;
    const auto sd = [&p, twist](const Vec2& q) { return helical_signed_distance(p, q, twist); };
    return curves_
        .emplace(key, inner_level_curve(sd, depth, p.tip_radius_m(), kLevelCurveRays, true))
        .first->second;
  }

 private:
  const BooyProfile& profile_;
  double dp_;
  std::map<std::pair<double, double>, ClosedCurve> curves_;
};

// Keeps the candidates that lie on their layer, no two closer than kMinWallSpacing_dp.
std::vector<WallPoint> settle_layer(const std::vector<WallPoint>& candidates, double depth,
                                    double dp, double L,
                                    const std::function<double(const Eigen::Vector3d&)>& sd) {
  std::vector<char> on_layer(candidates.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    on_layer[i] = std::abs(sd(candidates[i].position) + depth) <= kLayerTolerance_dp * dp;
  }
  PointHash kept(kMinWallSpacing_dp * dp, L);
  std::vector<WallPoint> out;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!on_layer[i] || kept.any_within(candidates[i].position, kMinWallSpacing_dp * dp)) continue;
    kept.insert(candidates[i].position);
    out.push_back(candidates[i]);
  }
  return out;
}

std::vector<WallPoint> barrel_layer(const ExtruderGeometry& g, double depth, double dp) {
  const ClosedCurve curve =
      ClosedCurve::from_arcs(g.barrel().boundary(depth), kCurveVertexSpacing_dp * dp);
  return sample_sweep(curve, Sweep{Vec2::Zero(), 0, g.length_m(), 0, 0}, dp, false);
}

// A particle on a join where the surface has an edge belongs to two surfaces; its normal is the
// bisector of theirs. On the rim of a staggered face the second surface is the face: at the top
// end of a piece its own top (+z) where the next piece does not cover the point, else the next
// piece's bottom (-z), and the other way round at the bottom end. Where a screw meets a disc the
// second surface is the neighbour's side, whose normal (nu, k' t.c) differs only in the twist k'.
void tilt_edge_normals(const Impeller& imp, const AxialPiece& piece, const AxialPiece& before,
                       const AxialPiece& after, bool step_at_start, bool step_at_end,
                       std::vector<WallPoint>& rows) {
  const double offset = imp.phase_offset_rad();
  const double tolerance = 1e-9 * (piece.z1_m - piece.z0_m);
  for (WallPoint& w : rows) {
    const bool at_start = std::abs(w.position.z() - piece.z0_m) < tolerance;
    const bool at_end = std::abs(w.position.z() - piece.z1_m) < tolerance;
    if (!at_start && !at_end) continue;
    const AxialPiece& other = at_end ? after : before;
    const double other_phase = (at_end ? other.phase0_rad : other.end_phase()) + offset;
    const Vec2 q = Vec2(w.position.x(), w.position.y()) - imp.axis();
    if (at_end ? step_at_end : step_at_start) {
      const bool covered = imp.profile().contains(rotate(q, -other_phase));
      const double face_z = (at_end ? 1.0 : -1.0) * (covered ? -1.0 : 1.0);
      w.normal = (w.normal + Eigen::Vector3d(0, 0, face_z)).normalized();
      continue;
    }
    if (other.twist_rad_m == piece.twist_rad_m) continue;
    const Vec2 nu = Vec2(w.normal.x(), w.normal.y()).normalized();
    const Vec2 tangent(-nu.y(), nu.x());  // of the counter-clockwise curve, in the plane
    const Eigen::Vector3d neighbour(nu.x(), nu.y(), other.twist_rad_m * tangent.dot(q));
    w.normal = (w.normal + neighbour.normalized()).normalized();
  }
}

// One layer of an impeller: rows along each piece's sweep, then the faces between staggered
// pieces (whose rims the rows of both pieces carry), kept where they lie at the layer's depth and
// thinned to kMinWallSpacing_dp in that order.
std::vector<WallPoint> impeller_layer(const Impeller& imp, LayerCurves& curves, double depth,
                                      double dp) {
  const AxialLayout& layout = imp.layout();
  const auto& pieces = layout.pieces();
  const double L = layout.length_m(), offset = imp.phase_offset_rad();
  const auto step_before = [&](std::size_t k) {
    return std::abs(layout.step_before_piece_rad(k % pieces.size())) > kPhaseStepTolerance_rad;
  };
  // Rows end on a join where the sweep changes (a step, or a screw meeting a disc): the rows of
  // both pieces then meet along the join's curve instead of being cut off obliquely.
  const auto edge_before = [&](std::size_t k) {
    const AxialPiece& here = pieces[k % pieces.size()];
    const AxialPiece& before = pieces[(k + pieces.size() - 1) % pieces.size()];
    return step_before(k) || here.twist_rad_m != before.twist_rad_m;
  };
  std::vector<WallPoint> candidates;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const AxialPiece& piece = pieces[k];
    Sweep sweep{imp.axis(), piece.z0_m, piece.z1_m, piece.phase0_rad + offset, piece.twist_rad_m};
    sweep.edge_at_start = edge_before(k);
    sweep.edge_at_end = edge_before(k + 1);
    // A row ending on the rim of an exposed face (the neighbour does not cover it) stops on the
    // corner line of its layer, `depth` short of the face: the face's layer continues it there.
    const AxialPiece& before = pieces[(k + pieces.size() - 1) % pieces.size()];
    const AxialPiece& after = pieces[(k + 1) % pieces.size()];
    const bool step_start = step_before(k), step_end = step_before(k + 1);
    sweep.edge_inset_m = [&imp, &before, &after, step_start, step_end, offset,
                          depth](const Vec2& q, bool at_end) {
      if (!(at_end ? step_end : step_start)) return 0.0;
      const double other_phase = (at_end ? after.phase0_rad : before.end_phase()) + offset;
      return imp.profile().contains(rotate(q, -other_phase)) ? 0.0 : depth;
    };
    auto rows = sample_sweep(curves.get(piece.twist_rad_m, depth), sweep, dp, true);
    tilt_edge_normals(imp, piece, before, after, step_start, step_end, rows);
    candidates.insert(candidates.end(), rows.begin(), rows.end());
  }
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (!step_before(k)) continue;
    const AxialPiece& before = pieces[k == 0 ? pieces.size() - 1 : k - 1];
    const auto face =
        step_face_candidates(imp.profile(), imp.axis(), pieces[k].z0_m, before.end_phase() + offset,
                             pieces[k].phase0_rad + offset, depth, dp);
    candidates.insert(candidates.end(), face.begin(), face.end());
  }
  for (WallPoint& w : candidates) w.position.z() = layout.wrap_z(w.position.z());
  const auto sd = [&](const Eigen::Vector3d& p) { return imp.signed_distance(p, 0, depth + dp); };
  return settle_layer(candidates, depth, dp, L, sd);
}

// Lattice sites (spacing dp across, L / round(L / dp) along z) in the free space, at least
// `clearance` from every wall at t = 0 (and strictly inside it for 0).
std::vector<Eigen::Vector3d> fluid_lattice(const ExtruderGeometry& g, double dp, double dz,
                                           double clearance) {
  const double L = g.length_m(), R = g.barrel().bore_radius_m(), half_c = g.centre_distance_m() / 2;
  const int nz = static_cast<int>(std::lround(L / dz));
  const long i0 = static_cast<long>(std::floor((-half_c - R) / dp));
  const long i1 = static_cast<long>(std::ceil((half_c + R) / dp));
  const long j0 = static_cast<long>(std::floor(-R / dp)), j1 = static_cast<long>(std::ceil(R / dp));
  const long columns = (i1 - i0 + 1) * (j1 - j0 + 1);
  std::vector<std::vector<Eigen::Vector3d>> per_column(columns);
  const auto clear = [clearance](double sd) { return clearance > 0 ? sd >= clearance : sd > 0; };
  const double cap = std::max(clearance, dp);
#pragma omp parallel for schedule(dynamic, 8)
  for (long c = 0; c < columns; ++c) {
    const double x = (i0 + c / (j1 - j0 + 1) + 0.5) * dp, y = (j0 + c % (j1 - j0 + 1) + 0.5) * dp;
    if (!clear(g.barrel().signed_distance(Vec2(x, y)))) continue;
    for (int k = 0; k < nz; ++k) {
      const Eigen::Vector3d p(x, y, (k + 0.5) * dz);
      bool free = true;
      for (int b = 0; b < 2 && free; ++b) free = clear(g.impeller(b).signed_distance(p, 0, cap));
      if (free) per_column[c].push_back(p);
    }
  }
  std::vector<Eigen::Vector3d> sites;
  for (const auto& col : per_column) sites.insert(sites.end(), col.begin(), col.end());
  return sites;
}

// The packings this process computed or read, by key.
class PackingMemo {
 public:
  std::optional<std::vector<Eigen::Vector3d>> find(const std::string& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = packings_.find(key);
    if (it == packings_.end()) return std::nullopt;
    return it->second;
  }
  void keep(const std::string& key, const std::vector<Eigen::Vector3d>& positions) {
    const std::lock_guard<std::mutex> lock(mutex_);
    packings_.emplace(key, positions);
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::vector<Eigen::Vector3d>> packings_;
};
PackingMemo& packing_memo() {
  static PackingMemo memo;
  return memo;
}

// The packed start: every lattice site inside the free space (so that the particles hold its
// whole volume), relaxed against the walls at t = 0 (particle_packing.h), or a cached result.
std::vector<Eigen::Vector3d> packed_sites(const scene::Scene& scene, const ExtruderGeometry& g,
                                          const sph::Setup& s, const std::vector<WallPoint>& walls,
                                          double dp, double dz, const StartOptions& start,
                                          ExtruderParticles& out) {
  if (!start.relax) return fluid_lattice(g, dp, dz, 0);
  const std::string key = packing_key(scene);
  auto cached = packing_memo().find(key);
  if (!cached) cached = load_packing(start.packing_cache_dir, key);
  if (cached) {
    out.packing_from_cache = true;
    packing_memo().keep(key, *cached);
    store_packing(start.packing_cache_dir, key, *cached);  // where only this process had it
    return std::move(*cached);
  }
  const std::vector<Eigen::Vector3d> sites = fluid_lattice(g, dp, dz, 0);
  sph::Particles ps;
  for (const Eigen::Vector3d& p : sites) ps.add_fluid(p.x(), p.y(), p.z(), 0, 1);
  for (const WallPoint& w : walls) {
    ps.add_wall(w.position.x(), w.position.y(), w.position.z(), w.normal.x(), w.normal.y(),
                w.normal.z(), 0, 1, 0, 0);
  }
  ps.finalise();
  const auto sd = [&g, dp](const Eigen::Vector3d& p) { return g.signed_distance(p, 0, 2 * dp); };
  out.packing = pack_fluid(ps, s.domain, scene.resolution.h_over_dp * dp, dp, dp * dp * dz,
                           dp * dp * dp, sd);
  // A particle the relaxation could not bring to dp/2 from the walls sits in a clearance narrower
  // than dp (or a sliver of free space beside it): as on the lattice, no particle is kept there.
  // Kept, the 50 % screw fill at dp 3 mm lost a particle into a solid through the clearance's
  // unresolved wall by 0.17 s (docs/physics.md, "The packed start").
  std::vector<char> keep(ps.n_fluid);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    keep[a] = sd({ps.x[a], ps.y[a], ps.z[a]}) >= (0.5 - kPackingToleranceDp) * dp;
  }
  std::vector<Eigen::Vector3d> packed;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    if (keep[a]) packed.push_back({ps.x[a], ps.y[a], ps.z[a]});
  }
  packing_memo().keep(key, packed);
  store_packing(start.packing_cache_dir, key, packed);
  return packed;
}

void add_warnings(const scene::Scene& scene, const ExtruderGeometry& g, sph::Setup& setup) {
  const double dp = scene.resolution.dp_mm * kMm;
  const auto mm = [](double m) { return std::to_string(m / kMm).substr(0, 6) + " mm"; };
  // A clearance equal to dp (the paper's tips at dp = 1.5 mm) holds one particle.
  const double below_dp = dp * (1 - 1e-9);
  if (g.gap_m() < below_dp) {
    setup.warnings.push_back("geometry.gap_mm: the gap between the impellers (" + mm(g.gap_m()) +
                             ") is below dp (" + mm(dp) +
                             "): no fluid particle fits in it and the wall particles close it");
  }
  if (g.tip_clearance_m() < below_dp) {
    setup.warnings.push_back("geometry.barrel_radius_mm: the tip clearance R_b - R_t (" +
                             mm(g.tip_clearance_m()) + ") is below dp (" + mm(dp) +
                             "): no fluid particle fits between the tips and the barrel");
  }
  const double seam = g.layout().seam_mismatch_rad();
  if (std::abs(seam) > kPhaseStepTolerance_rad && scene.geometry.accept_seam) {
    setup.warnings.push_back("geometry.accept_seam: the impellers step by " +
                             std::to_string(seam * 180 / M_PI) +
                             " deg across the periodic boundary");
  }
}

// The hydrostatic and the dynamic pressure of the fluid, rho0 g H and rho0 V^2 / 2, compress it
// by (g H + V^2 / 2) / c^2 (the Cole EOS linearised, dp/drho = c^2). With c = 10 V and
// V^2 >= 2 g H that is at most 1 %; a scene that sets c or V below that is warned.
void add_compression_warning(const sph::Constants& k, sph::Setup& s, double g_depth_m2_s2) {
  const double compression =
      (g_depth_m2_s2 + 0.5 * k.max_speed_m_s * k.max_speed_m_s) / (k.c_m_s * k.c_m_s);
  if (compression <= kPromisedCompression * (1 + 1e-9)) return;
  const double c_needed = std::sqrt((g_depth_m2_s2 + 0.5 * k.max_speed_m_s * k.max_speed_m_s) /
                                    kPromisedCompression);
  s.warnings.push_back("fluid.sound_speed_m_s: c = " + std::to_string(k.c_m_s) +
                       " m/s compresses the fluid by about " +
                       std::to_string(100 * compression).substr(0, 5) +
                       " % (hydrostatic g H plus dynamic V^2 / 2 over c^2), beyond the 1 % of "
                       "weak compressibility; c >= " + std::to_string(c_needed).substr(0, 5) +
                       " m/s keeps it (docs/physics.md)");
}

// A c set below the viscous bound of the narrowest clearance (clearance_sound_speed_m_s, which
// the default never is) lets the lubrication pressure there compress the fluid beyond 1 %.
void add_clearance_sound_speed_warning(const sph::Constants& k, sph::Setup& s) {
  const double c_m_s = k.c_m_s;
  if (s.clearance_sound_speed_m_s <= c_m_s * (1 + 1e-9)) return;
  s.warnings.push_back("fluid.sound_speed_m_s: c = " + std::to_string(c_m_s) +
                       " m/s is below the " + std::to_string(s.clearance_sound_speed_m_s).substr(0, 5) +
                       " m/s that keeps the viscous pressure mu U l / g^2 of the narrowest clearance "
                       "within 1 % of rho0 c^2; the density may stray beyond 1 % there "
                       "(docs/physics.md, \"The speed of sound of viscous flows\")");
}

}  // namespace

double free_fall_speed_m_s(double gravity_m_s2, double depth_m) {
  return std::sqrt(2 * gravity_m_s2 * std::max(0.0, depth_m));
}

double extruder_flow_speed_m_s(const scene::Scene& scene, const ExtruderGeometry& g) {
  const double speed = std::abs(g.omega_rad_s()) * g.profile().tip_radius_m();
  if (scene.fluid.fill_fraction >= 1) return speed;
  const double pool_depth_m = fill_level_m(g, scene.fluid.fill_fraction) + g.barrel().bore_radius_m();
  return std::max({speed, kGravityWaveSpeed_m_s,
                   free_fall_speed_m_s(scene.fluid.gravity_m_s2, pool_depth_m)});
}

double clearance_sound_speed_m_s(const scene::Scene& scene, const ExtruderGeometry& g) {
  const BooyProfile& profile = g.profile();
  double narrowest_m = 0;
  for (double clearance_m : {g.tip_clearance_m(), g.gap_m()}) {
    if (clearance_m > 0) narrowest_m = narrowest_m > 0 ? std::min(narrowest_m, clearance_m) : clearance_m;
  }
  if (narrowest_m <= 0) return 0;
  const double land_m = profile.tip_radius_m() * profile.tip_angle_rad();
  const double wall_speed_m_s = std::abs(g.omega_rad_s()) * profile.tip_radius_m();
  const double pressure_pa =
      scene.fluid.viscosity_pa_s * wall_speed_m_s * land_m / (narrowest_m * narrowest_m);
  return std::sqrt(pressure_pa / (scene.fluid.density_kg_m3 * kPromisedCompression));
}

ExtruderParticles build_extruder_particles(const scene::Scene& scene, const StartOptions& start) {
  const auto errors = check_extruder(scene);
  if (!errors.empty()) throw std::invalid_argument(scene::format_errors(errors));
  const ExtruderGeometry g(scene);
  const double dp = scene.resolution.dp_mm * kMm, L = g.length_m();
  const double rho0 = scene.fluid.density_kg_m3;
  const bool partial = scene.fluid.fill_fraction < 1;

  ExtruderParticles out;
  out.dp_m = dp;
  sph::Setup& s = out.setup;
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {0, 0, L};
  s.domain.periodic = {false, false, true};
  s.bodies.resize(kBodyCount);
  for (int i = 0; i < 2; ++i) s.bodies[kLeftImpellerBody + i] = g.impeller(i).motion();
  const double gravity = scene.fluid.gravity_m_s2;
  s.body_force_m_s2 = partial ? Eigen::Vector3d(0, -gravity, 0) : Eigen::Vector3d::Zero();
  out.fill_level_m = fill_level_m(g, scene.fluid.fill_fraction);
  const double pool_depth_m = partial ? out.fill_level_m + g.barrel().bore_radius_m() : 0;
  s.max_speed_m_s = extruder_flow_speed_m_s(scene, g);
  s.clearance_sound_speed_m_s = clearance_sound_speed_m_s(scene, g);
  s.free_surface = partial;
  add_warnings(scene, g, s);
  const sph::Constants constants = sph::derive_constants(scene, s);
  add_compression_warning(constants, s, gravity * pool_depth_m);
  add_clearance_sound_speed_warning(constants, s);

  // Walls, body by body and layer by layer (added after the fluid below).
  struct Layered {
    std::vector<WallPoint> points;
    int body, layer;
  };
  std::vector<Layered> walls;
  out.wall_layer_depth_m = wall_layer_depths_m(scene);
  LayerCurves curves(g.profile(), dp);
  for (std::size_t l = 0; l < out.wall_layer_depth_m.size(); ++l) {
    walls.push_back({barrel_layer(g, out.wall_layer_depth_m[l], dp), kBarrelBody, int(l)});
  }
  for (int i = 0; i < 2; ++i) {
    for (std::size_t l = 0; l < out.wall_layer_depth_m.size(); ++l) {
      walls.push_back({impeller_layer(g.impeller(i), curves, out.wall_layer_depth_m[l], dp),
                       kLeftImpellerBody + i, int(l)});
    }
  }

  const double dz = L / std::max(1L, std::lround(L / dp));
  out.dz_m = dz;
  std::vector<WallPoint> all_walls;
  for (const Layered& layer : walls) all_walls.insert(all_walls.end(), layer.points.begin(), layer.points.end());
  const std::vector<Eigen::Vector3d> sites =
      scene.resolution.packed_start ? packed_sites(scene, g, s, all_walls, dp, dz, start, out)
                                    : fluid_lattice(g, dp, dz, dp / 2);
  out.full_lattice_count = sites.size();
  const sph::EquationOfStateCole eos = sph::derive_constants(scene, s).eos;
  for (const Eigen::Vector3d& p : sites) {
    if (!(p.y() < out.fill_level_m)) continue;
    // Full: the paper's initial over-density; partial: at rest under gravity (hydrostatic).
    const double rho = partial ? eos.hydrostatic_density(gravity * (out.fill_level_m - p.y()))
                               : rho0 * (1 + scene.fluid.initial_overdensity);
    s.particles.add_fluid(p.x(), p.y(), p.z(), rho * dp * dp * dz, rho);
  }
  out.fill_fraction_achieved =
      sites.empty() ? 0 : double(s.particles.n_fluid) / double(out.full_lattice_count);
  // A wall particle stands for a cell of dp^3: dp^2 of surface, dp of depth.
  const double wall_mass = rho0 * dp * dp * dp;
  for (const Layered& layer : walls) {
    for (const WallPoint& w : layer.points) {
      s.particles.add_wall(w.position.x(), w.position.y(), w.position.z(), w.normal.x(),
                           w.normal.y(), w.normal.z(), wall_mass, rho0,
                           static_cast<std::uint16_t>(layer.body),
                           out.wall_layer_depth_m[layer.layer]);
      out.wall_layer.push_back(layer.layer);
    }
  }
  return out;
}

sph::Setup build_extruder(const scene::Scene& scene, const StartOptions& start) {
  return std::move(build_extruder_particles(scene, start).setup);
}

}  // namespace twinmix::geometry
