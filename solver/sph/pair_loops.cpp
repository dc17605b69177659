#include "solver/sph/pair_loops.h"

#include <algorithm>
#include <cmath>

// Two clones of each kernel, chosen once at load time by the CPU (GCC and clang function
// multi-versioning): AVX2 (8 floats a vector) and the x86-64 baseline (SSE2, 4 floats), rounding
// alike (compiled with -ffp-contract=off).
#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define TWINMIX_PAIR_KERNEL __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TWINMIX_PAIR_KERNEL
#endif

namespace twinmix::sph {

void PairBatch::resize(std::size_t count) {
  n = count;
  if (dx.size() >= count) return;
  const std::size_t c = std::max<std::size_t>(2 * count, 256);
  for (auto* v : {&dx, &dy, &dz, &r2, &dvx, &dvy, &dvz, &m, &p2, &ir, &p, &rho, &drho, &hs, &vx, &vy, &vz, &tx, &ty, &tz}) v->resize(c);
}

TWINMIX_PAIR_KERNEL
std::size_t scan_candidates(const float* fx, const float* fy, const float* fz,
                            const std::uint32_t* order, std::size_t begin, std::size_t end,
                            float qx, float qy, float qz, float r2max, std::uint32_t self,
                            std::uint32_t* to) {
  constexpr std::size_t kChunk = 64;
  std::size_t n = 0;
  for (std::size_t first = begin; first < end; first += kChunk) {
    const std::size_t count = std::min(kChunk, end - first);
    std::uint32_t hit[kChunk];
    for (std::size_t c = 0; c < count; ++c) {  // vectorised: distances of a chunk
      const std::size_t k = first + c;
      const float dx = qx - fx[k], dy = qy - fy[k], dz = qz - fz[k];
      hit[c] = (dx * dx + dy * dy + dz * dz < r2max) & (order[k] != self);
    }
    for (std::size_t c = 0; c < count; ++c) {  // branch-free compaction: one store a candidate
      to[n] = order[first + c];
      n += hit[c];
    }
  }
  return n;
}

TWINMIX_PAIR_KERNEL
void copy_candidates(const float* fx, const float* fy, const float* fz, const std::uint32_t* order,
                     std::size_t first, std::size_t count, float sx, float sy, float sz,
                     float* __restrict ox, float* __restrict oy, float* __restrict oz,
                     std::uint32_t* __restrict oj) {
  for (std::size_t c = 0; c < count; ++c) {
    ox[c] = fx[first + c] - sx, oy[c] = fy[first + c] - sy, oz[c] = fz[first + c] - sz;
    oj[c] = order[first + c];
  }
}

namespace {
// One axis of r_a - r_b as a minimum image (MinimumImage, inlined), skipped where the axis is not
// periodic.
template <bool kPeriodic>
inline double image_delta(double d, double period, double half) {
  if constexpr (!kPeriodic) return d;
  return d - period * (double(d > half) - double(d < -half));
}

template <bool kPx, bool kPy, bool kPz>
inline void separations(const double* x, const double* y, const double* z, std::size_t a,
                        const std::uint32_t* nb, std::size_t n, const MinimumImage& image,
                        PairBatch& out) {
  const double px = image.period[0], py = image.period[1], pz = image.period[2];
  const double hx = image.half[0], hy = image.half[1], hz = image.half[2];
  float* dx = out.dx.data();
  float* dy = out.dy.data();
  float* dz = out.dz.data();
  float* r2 = out.r2.data();
  const double xa = x[a], ya = y[a], za = z[a];
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t b = nb[s];
    const float ex = float(image_delta<kPx>(xa - x[b], px, hx));
    const float ey = float(image_delta<kPy>(ya - y[b], py, hy));
    const float ez = float(image_delta<kPz>(za - z[b], pz, hz));
    dx[s] = ex, dy[s] = ey, dz[s] = ez;
    r2[s] = ex * ex + ey * ey + ez * ez;
  }
}
}  // namespace

TWINMIX_PAIR_KERNEL
void load_separations(const double* x, const double* y, const double* z, std::size_t a,
                      const std::uint32_t* nb, std::size_t n, const MinimumImage& image, PairBatch& out) {
  out.resize(n);
  const int periodic = (image.period[0] > 0) | (image.period[1] > 0) << 1 | (image.period[2] > 0) << 2;
  switch (periodic) {  // the loop for the box's periodic axes (the extruders: z only)
    case 0: return separations<false, false, false>(x, y, z, a, nb, n, image, out);
    case 1: return separations<true, false, false>(x, y, z, a, nb, n, image, out);
    case 2: return separations<false, true, false>(x, y, z, a, nb, n, image, out);
    case 3: return separations<true, true, false>(x, y, z, a, nb, n, image, out);
    case 4: return separations<false, false, true>(x, y, z, a, nb, n, image, out);
    case 5: return separations<true, false, true>(x, y, z, a, nb, n, image, out);
    case 6: return separations<false, true, true>(x, y, z, a, nb, n, image, out);
    default: return separations<true, true, true>(x, y, z, a, nb, n, image, out);
  }
}

TWINMIX_PAIR_KERNEL
void load_differences(const double* vx, const double* vy, const double* vz, std::size_t offset,
                      const double va[3], const std::uint32_t* nb, std::size_t n, float* ox,
                      float* oy, float* oz) {
  const double vxa = va[0], vya = va[1], vza = va[2];
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t b = nb[s] - offset;
    ox[s] = float(vxa - vx[b]), oy[s] = float(vya - vy[b]), oz[s] = float(vza - vz[b]);
  }
}

TWINMIX_PAIR_KERNEL
void load_field(const float* field, std::size_t offset, const std::uint32_t* nb, std::size_t n, float* out) {
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) out[s] = field[nb[s] - offset];
}

TWINMIX_PAIR_KERNEL
void load_field(const double* field, std::size_t offset, const std::uint32_t* nb, std::size_t n, float* out) {
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) out[s] = float(field[nb[s] - offset]);
}

namespace {
// The loaders above, one array at a time: each loop vectorises on its own (fused into one loop
// over all fields, GCC 12 vectorised none of it and the step took twice as long).
template <bool kMomentum>
inline void load_pairs(const PairSource& src, std::size_t a, const double va[3],
                       const std::uint32_t* nb, std::size_t n, const MinimumImage& mi,
                       PairBatch& out) {
  load_separations(src.x, src.y, src.z, a, nb, n, mi, out);
  load_differences(src.vx, src.vy, src.vz, src.v_offset, va, nb, n, out.dvx.data(),
                   out.dvy.data(), out.dvz.data());
  load_field(src.m, 0, nb, n, out.m.data());
  if constexpr (kMomentum) {
    load_field(src.p2, 0, nb, n, out.p2.data());
    load_field(src.ir, 0, nb, n, out.ir.data());
  }
}

inline void load_density_differences(const double* rho, std::size_t a, const std::uint32_t* nb,
                                     std::size_t n, float* out) {
  const double rho_a = rho[a];
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) out[s] = float(rho_a - rho[nb[s]]);
}
}  // namespace

TWINMIX_PAIR_KERNEL
void load_continuity_pairs(const PairSource& src, std::size_t a, const double va[3],
                           const std::uint32_t* nb, std::size_t n, const MinimumImage& mi,
                           bool with_diffusion, PairBatch& out) {
  load_pairs<false>(src, a, va, nb, n, mi, out);
  if (with_diffusion) {
    load_field(src.ir, 0, nb, n, out.ir.data());
    load_field(src.hs, 0, nb, n, out.hs.data());
    load_density_differences(src.rho, a, nb, n, out.drho.data());
  }
}

TWINMIX_PAIR_KERNEL
void load_momentum_pairs(const PairSource& src, std::size_t a, const double va[3],
                         const std::uint32_t* nb, std::size_t n, const MinimumImage& mi,
                         PairBatch& out) {
  load_pairs<true>(src, a, va, nb, n, mi, out);
}

// The sum of v[0..n) in double, in an order fixed by n alone: kLanes interleaved partial sums
// (which vectorise without reassociating anything), then the tail, then the lanes in order.
constexpr std::size_t kLanes = 8;
inline double lane_sum(const float* v, std::size_t n) {
  double lane[kLanes] = {};
  std::size_t s = 0;
  for (; s + kLanes <= n; s += kLanes) {
    for (std::size_t l = 0; l < kLanes; ++l) lane[l] += double(v[s + l]);
  }
  double tail = 0;
  for (; s < n; ++s) tail += double(v[s]);
  double sum = 0;
  for (std::size_t l = 0; l < kLanes; ++l) sum += lane[l];
  return sum + tail;
}

TWINMIX_PAIR_KERNEL
void momentum_pairs(PairBatch& b, float p_over_rho2_a, float inv_rho_a, bool with_pressure,
                    const MomentumPairConstants& k, double acc[3]) {
  const std::size_t n = b.n;
  const float* dx = b.dx.data();
  const float* dy = b.dy.data();
  const float* dz = b.dz.data();
  const float* r2 = b.r2.data();
  const float* dvx = b.dvx.data();
  const float* dvy = b.dvy.data();
  const float* dvz = b.dvz.data();
  const float* m = b.m.data();
  const float* p2 = b.p2.data();
  const float* ir = b.ir.data();
  float* tx = b.tx.data();
  float* ty = b.ty.data();
  float* tz = b.tz.data();
  const float pressure_on = with_pressure ? 1.0f : 0.0f;
  const float h = float(k.kernel.h()), scale = float(k.kernel.gradient_scale());
  const float eta2 = float(k.viscosity.eta2_m2), visc_pair_factor = k.visc_pair_factor;
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float F = cubic_spline_gradient_factor(std::sqrt(r2[s]), h, scale);
    const float v_dot_r = dvx[s] * dx[s] + dvy[s] * dy[s] + dvz[s] * dz[s];
    const float visc = ViscosityCleary1998::coefficient(visc_pair_factor, inv_rho_a * ir[s], v_dot_r, r2[s], eta2);
    const float pres = pressure_on * pressure_coefficient<float>(p_over_rho2_a, p2[s]);
    const float coef = m[s] * F * (visc + pres);
    tx[s] = coef * dx[s], ty[s] = coef * dy[s], tz[s] = coef * dz[s];
  }
  acc[0] += lane_sum(tx, n), acc[1] += lane_sum(ty, n), acc[2] += lane_sum(tz, n);
}

namespace {
template <bool kDiffusion>
inline double continuity_loop(PairBatch& b, float half_dt, const CubicSplineKernel& kernel,
                              const DiffusionPairConstants& d, float hs_a) {
  const std::size_t n = b.n;
  const float* dx = b.dx.data();
  const float* dy = b.dy.data();
  const float* dz = b.dz.data();
  const float* dvx = b.dvx.data();
  const float* dvy = b.dvy.data();
  const float* dvz = b.dvz.data();
  const float* m = b.m.data();
  const float* r2 = b.r2.data();
  const float* ir = b.ir.data();
  const float* drho = b.drho.data();
  const float* hs = b.hs.data();
  float* t = b.tx.data();
  const float h = float(kernel.h()), scale = float(kernel.gradient_scale());
  const float support2 = float(kernel.support() * kernel.support());
  const float gx = d.hydrostatic[0], gy = d.hydrostatic[1], gz = d.hydrostatic[2];
  // A local copy: read through d in the loop, GCC 12 left the loop with the diffusion scalar
  // ("control flow in loop"; it was a fifth of the step).
  const float pair_factor = d.pair_factor;
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float rx = dx[s] - half_dt * dvx[s], ry = dy[s] - half_dt * dvy[s], rz = dz[s] - half_dt * dvz[s];
    const float F = cubic_spline_gradient_factor(std::sqrt(rx * rx + ry * ry + rz * rz), h, scale);
    float rate = continuity_rate<float>(m[s], F, dvx[s] * rx + dvy[s] * ry + dvz[s] * rz);
    if constexpr (kDiffusion) {
      const float rho_h = (gx * rx + gy * ry + gz * rz) * (0.5f * (hs_a + hs[s]));
      rate += DensityDiffusionMolteni2009::rate<float>(pair_factor, m[s] * ir[s], drho[s], rho_h, F);
    }
    t[s] = r2[s] < support2 ? rate : 0.0f;  // the pairs within the support now, as the list's
  }
  return lane_sum(t, n);
}
}  // namespace

TWINMIX_PAIR_KERNEL
double continuity_pairs(PairBatch& b, float half_dt, const CubicSplineKernel& kernel,
                        const DiffusionPairConstants& diffusion, float hs_a) {
  if (diffusion.pair_factor > 0) return continuity_loop<true>(b, half_dt, kernel, diffusion, hs_a);
  return continuity_loop<false>(b, half_dt, kernel, diffusion, hs_a);
}

TWINMIX_PAIR_KERNEL
WallSums wall_extrapolation_pairs(PairBatch& b, const CubicSplineKernel& kernel) {
  const std::size_t n = b.n;
  const float* dx = b.dx.data();
  const float* dy = b.dy.data();
  const float* dz = b.dz.data();
  const float* r2 = b.r2.data();
  const float* rho = b.rho.data();
  float* p = b.p.data();  // overwritten with P W
  float* vx = b.vx.data();  // overwritten with W v
  float* vy = b.vy.data();
  float* vz = b.vz.data();
  float* W = b.m.data();
  float* tx = b.tx.data();
  float* ty = b.ty.data();
  float* tz = b.tz.data();
  const float h = float(kernel.h()), sigma = float(kernel.sigma());
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float w = cubic_spline_value(std::sqrt(r2[s]), h, sigma);
    const float rho_w = rho[s] * w;
    W[s] = w, p[s] *= w;
    tx[s] = rho_w * dx[s], ty[s] = rho_w * dy[s], tz[s] = rho_w * dz[s];
    vx[s] *= w, vy[s] *= w, vz[s] *= w;
  }
  WallSums out;
  out.w = lane_sum(W, n), out.pw = lane_sum(p, n);
  out.rho_r_w[0] = lane_sum(tx, n), out.rho_r_w[1] = lane_sum(ty, n), out.rho_r_w[2] = lane_sum(tz, n);
  out.v_w[0] = lane_sum(vx, n), out.v_w[1] = lane_sum(vy, n), out.v_w[2] = lane_sum(vz, n);
  return out;
}

}  // namespace twinmix::sph
