#include "solver/sph/pair_loops.h"

#include <algorithm>
#include <cmath>

#include "solver/sph/wall_background_pressure.h"

// Three clones of each kernel, chosen once at load time by the CPU (GCC and clang function
// multi-versioning): AVX-512 (x86-64-v4, 16 floats a vector), AVX2 (x86-64-v3, 8 floats) and the
// x86-64 baseline (SSE2, 4 floats), rounding alike (compiled with -ffp-contract=off).
#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define TWINMIX_PAIR_KERNEL __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TWINMIX_PAIR_KERNEL
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define TWINMIX_SCAN_AVX512 1
#include <immintrin.h>
#else
#define TWINMIX_SCAN_AVX512 0
#endif

namespace twinmix::sph {

void PairBatch::resize(std::size_t count) {
  n = count;
  if (dx.size() >= count) return;
  const std::size_t c = std::max<std::size_t>(2 * count, 256);
  for (auto* v : {&dx, &dy, &dz, &r2, &dvx, &dvy, &dvz, &m, &p2, &ir, &p, &vx, &vy, &vz, &tx, &ty, &tz}) v->resize(c);
}

namespace {
TWINMIX_PAIR_KERNEL
std::size_t scan_candidates_portable(const float* fx, const float* fy, const float* fz,
                                     const std::uint32_t* order, std::size_t begin,
                                     std::size_t end, float qx, float qy, float qz, float r2max,
                                     std::uint32_t self, std::uint32_t* to) {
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

#if TWINMIX_SCAN_AVX512
// The same test 16 candidates at a time, the hits left-packed by AVX-512's compress (which GCC's
// vectoriser does not produce): the same floats, the same order, the same list.
__attribute__((target("avx512f")))
std::size_t scan_candidates_avx512(const float* fx, const float* fy, const float* fz,
                                   const std::uint32_t* order, std::size_t begin, std::size_t end,
                                   float qx, float qy, float qz, float r2max, std::uint32_t self,
                                   std::uint32_t* to) {
  const __m512 vqx = _mm512_set1_ps(qx), vqy = _mm512_set1_ps(qy), vqz = _mm512_set1_ps(qz);
  const __m512 vr2 = _mm512_set1_ps(r2max);
  const __m512i vself = _mm512_set1_epi32(static_cast<int>(self));
  std::size_t n = 0, k = begin;
  for (; k + 16 <= end; k += 16) {
    const __m512 dx = _mm512_sub_ps(vqx, _mm512_loadu_ps(fx + k));
    const __m512 dy = _mm512_sub_ps(vqy, _mm512_loadu_ps(fy + k));
    const __m512 dz = _mm512_sub_ps(vqz, _mm512_loadu_ps(fz + k));
    const __m512 r2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                    _mm512_mul_ps(dz, dz));
    const __m512i j = _mm512_loadu_si512(order + k);
    const __mmask16 hit = _mm512_cmp_ps_mask(r2, vr2, _CMP_LT_OQ) & _mm512_cmpneq_epi32_mask(j, vself);
    // 16 stored, popcount kept: `to` has room for end - begin, and n <= k - begin.
    _mm512_storeu_si512(to + n, _mm512_maskz_compress_epi32(hit, j));
    n += static_cast<std::size_t>(__builtin_popcount(hit));
  }
  if (k < end) {  // the tail, masked; stored hit by hit, within the room
    const __mmask16 in = static_cast<__mmask16>((1u << (end - k)) - 1);
    const __m512 dx = _mm512_sub_ps(vqx, _mm512_maskz_loadu_ps(in, fx + k));
    const __m512 dy = _mm512_sub_ps(vqy, _mm512_maskz_loadu_ps(in, fy + k));
    const __m512 dz = _mm512_sub_ps(vqz, _mm512_maskz_loadu_ps(in, fz + k));
    const __m512 r2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                    _mm512_mul_ps(dz, dz));
    const __m512i j = _mm512_maskz_loadu_epi32(in, order + k);
    const __mmask16 hit = in & _mm512_cmp_ps_mask(r2, vr2, _CMP_LT_OQ) & _mm512_cmpneq_epi32_mask(j, vself);
    _mm512_mask_compressstoreu_epi32(to + n, hit, j);
    n += static_cast<std::size_t>(__builtin_popcount(hit));
  }
  return n;
}
#endif
}  // namespace

std::size_t scan_candidates(const float* fx, const float* fy, const float* fz,
                            const std::uint32_t* order, std::size_t begin, std::size_t end,
                            float qx, float qy, float qz, float r2max, std::uint32_t self,
                            std::uint32_t* to) {
#if TWINMIX_SCAN_AVX512
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512) return scan_candidates_avx512(fx, fy, fz, order, begin, end, qx, qy, qz, r2max, self, to);
#endif
  return scan_candidates_portable(fx, fy, fz, order, begin, end, qx, qy, qz, r2max, self, to);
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

// r_a - r_b of the minimum image on the periodic axes, subtracted in double and cast: the one
// definition of a pair's separation in the loops below.
template <bool kPx, bool kPy, bool kPz>
inline void pair_separation(double xa, double ya, double za, double xb, double yb, double zb,
                            const double period[3], const double half[3], float& ex, float& ey,
                            float& ez) {
  ex = float(image_delta<kPx>(xa - xb, period[0], half[0]));
  ey = float(image_delta<kPy>(ya - yb, period[1], half[1]));
  ez = float(image_delta<kPz>(za - zb, period[2], half[2]));
}

template <bool kPx, bool kPy, bool kPz>
inline void separations(const double* x, const double* y, const double* z, std::size_t a,
                        const std::uint32_t* nb, std::size_t n, const MinimumImage& image,
                        PairBatch& out) {
  const double period[3] = {image.period[0], image.period[1], image.period[2]};
  const double half[3] = {image.half[0], image.half[1], image.half[2]};
  float* dx = out.dx.data();
  float* dy = out.dy.data();
  float* dz = out.dz.data();
  float* r2 = out.r2.data();
  const double xa = x[a], ya = y[a], za = z[a];
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t b = nb[s];
    float ex, ey, ez;
    pair_separation<kPx, kPy, kPz>(xa, ya, za, x[b], y[b], z[b], period, half, ex, ey, ez);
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

// One pair's momentum coefficient, eq. (6): m_b F (viscosity + pressure), its term that times
// r_ab; pres is the pressure coefficient (or 0). Plain numbers in, for the vectoriser.
inline float momentum_pair_coefficient(float r2, float v_dot_r, float m_b, float ir_b, float pres,
                                       float h, float scale, float visc_pair_factor,
                                       float inv_rho_a, float eta2) {
  const float F = cubic_spline_gradient_factor(std::sqrt(r2), h, scale);
  const float visc = ViscosityCleary1998::coefficient(visc_pair_factor, inv_rho_a * ir_b, v_dot_r, r2, eta2);
  return m_b * F * (visc + pres);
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
    const float v_dot_r = dvx[s] * dx[s] + dvy[s] * dy[s] + dvz[s] * dz[s];
    const float pres = pressure_on * pressure_coefficient<float>(p_over_rho2_a, p2[s]);
    const float coef = momentum_pair_coefficient(r2[s], v_dot_r, m[s], ir[s], pres, h, scale,
                                                 visc_pair_factor, inv_rho_a, eta2);
    tx[s] = coef * dx[s], ty[s] = coef * dy[s], tz[s] = coef * dz[s];
  }
  acc[0] += lane_sum(tx, n), acc[1] += lane_sum(ty, n), acc[2] += lane_sum(tz, n);
}

namespace {
// Records and momentum kernel in one loop: each pair's term as momentum_pairs computes it, the
// separation from the fixed-point positions. The kernels below take their lanes as __restrict
// locals, each its own: the same pointers gathered in one shared struct, with the separation in
// a shared helper, made the step 10 % slower (GCC 12 vectorised less of the loops).
template <bool kUniformMass, bool kWallBackground>
__attribute__((always_inline)) inline void fused_momentum(const RecordSource& src, const PairRecord& ra,
                                                          const std::uint32_t* __restrict nb, std::size_t n,
                                                          const MomentumPairConstants& k, PairBatch& b,
                                                          double acc[3], float chi) {
  b.resize(n);
  load_records(src.records, nb, n, b.records);
  const std::uint32_t* __restrict qx = b.records.qx.data();
  const std::uint32_t* __restrict qy = b.records.qy.data();
  const std::uint32_t* __restrict qz = b.records.qz.data();
  const float* __restrict vx = b.records.vx.data();
  const float* __restrict vy = b.records.vy.data();
  const float* __restrict vz = b.records.vz.data();
  const float* __restrict p2 = b.records.s0.data();
  const float* __restrict ir = b.records.s1.data();
  const float* __restrict m = src.m;
  float* __restrict tx = b.tx.data();
  float* __restrict ty = b.ty.data();
  float* __restrict tz = b.tz.data();
  const float ux = src.m_per_unit[0], uy = src.m_per_unit[1], uz = src.m_per_unit[2];
  const std::uint32_t qxa = ra.q[0], qya = ra.q[1], qza = ra.q[2];
  const float vxa = ra.v[0], vya = ra.v[1], vza = ra.v[2];
  const float p_over_rho2_a = ra.s[0], inv_rho_a = ra.s[1];
  const float h = float(k.kernel.h()), scale = float(k.kernel.gradient_scale());
  const float eta2 = float(k.viscosity.eta2_m2), visc_pair_factor = k.visc_pair_factor;
  const float uniform_m = src.uniform_m;
  const std::size_t m_from = src.m_from;
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float ex = FixedPointFrame::delta(qxa, qx[s], ux);
    const float ey = FixedPointFrame::delta(qya, qy[s], uy);
    const float ez = FixedPointFrame::delta(qza, qz[s], uz);
    const float r2 = ex * ex + ey * ey + ez * ez;
    const float dvx = vxa - vx[s], dvy = vya - vy[s], dvz = vza - vz[s];
    const float v_dot_r = dvx * ex + dvy * ey + dvz * ez;
    float pres = pressure_coefficient<float>(p_over_rho2_a, p2[s]);
    if constexpr (kWallBackground) pres += WallBackgroundPressure::coefficient<float>(chi, inv_rho_a, ir[s]);
    const float m_j = kUniformMass ? uniform_m : m[nb[s] - m_from];
    const float coef = momentum_pair_coefficient(r2, v_dot_r, m_j, ir[s], pres, h, scale,
                                                 visc_pair_factor, inv_rho_a, eta2);
    tx[s] = coef * ex, ty[s] = coef * ey, tz[s] = coef * ez;
  }
  acc[0] += lane_sum(tx, n), acc[1] += lane_sum(ty, n), acc[2] += lane_sum(tz, n);
}
}  // namespace

TWINMIX_PAIR_KERNEL
void momentum_pairs_from(const RecordSource& src, const PairRecord& ra, const std::uint32_t* nb,
                         std::size_t n, const MomentumPairConstants& k, PairBatch& b,
                         double acc[3], float wall_chi_pa) {
  if (wall_chi_pa > 0) return fused_momentum<false, true>(src, ra, nb, n, k, b, acc, wall_chi_pa);
  if (src.uniform_m > 0) return fused_momentum<true, false>(src, ra, nb, n, k, b, acc, 0.0f);
  return fused_momentum<false, false>(src, ra, nb, n, k, b, acc, 0.0f);
}

namespace {
// Records and continuity kernel in one loop, as fused_momentum.
template <bool kDiffusion, bool kHydrostatic, bool kUniformMass>
__attribute__((always_inline)) inline double fused_continuity(
    const RecordSource& src, const PairRecord& ra, const std::uint32_t* __restrict nb,
    std::size_t n, float half_dt, const CubicSplineKernel& kernel,
    const DiffusionPairConstants& d, float hs_a, PairBatch& b) {
  b.resize(n);
  load_records(src.records, nb, n, b.records);
  const std::uint32_t* __restrict qx = b.records.qx.data();
  const std::uint32_t* __restrict qy = b.records.qy.data();
  const std::uint32_t* __restrict qz = b.records.qz.data();
  const float* __restrict vx = b.records.vx.data();
  const float* __restrict vy = b.records.vy.data();
  const float* __restrict vz = b.records.vz.data();
  const float* __restrict ir = b.records.s0.data();
  const float* __restrict drho = b.records.s1.data();
  const float* __restrict m = src.m;
  const float* __restrict hs = src.hs;
  float* __restrict t = b.tx.data();
  const float ux = src.m_per_unit[0], uy = src.m_per_unit[1], uz = src.m_per_unit[2];
  const std::uint32_t qxa = ra.q[0], qya = ra.q[1], qza = ra.q[2];
  const float vxa = ra.v[0], vya = ra.v[1], vza = ra.v[2];
  const float drho_a = ra.s[1];
  const float h = float(kernel.h()), scale = float(kernel.gradient_scale());
  const float support2 = float(kernel.support() * kernel.support());
  const float gx = d.hydrostatic[0], gy = d.hydrostatic[1], gz = d.hydrostatic[2];
  const float pair_factor = d.pair_factor;  // locals: read through d, GCC 12 left the loop scalar
  const float uniform_m = src.uniform_m;
  const std::size_t m_from = src.m_from;
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float ex = FixedPointFrame::delta(qxa, qx[s], ux);
    const float ey = FixedPointFrame::delta(qya, qy[s], uy);
    const float ez = FixedPointFrame::delta(qza, qz[s], uz);
    const float r2 = ex * ex + ey * ey + ez * ez;
    const float dvx = vxa - vx[s], dvy = vya - vy[s], dvz = vza - vz[s];
    const float rx = ex - half_dt * dvx, ry = ey - half_dt * dvy, rz = ez - half_dt * dvz;
    const float F = cubic_spline_gradient_factor(std::sqrt(rx * rx + ry * ry + rz * rz), h, scale);
    const float m_j = kUniformMass ? uniform_m : m[nb[s] - m_from];
    float rate = continuity_rate<float>(m_j, F, dvx * rx + dvy * ry + dvz * rz);
    if constexpr (kDiffusion) {
      // Without a body force rho^H is 0 (the same bits as 0 times s): no load of s.
      const float rho_h = kHydrostatic ? (gx * rx + gy * ry + gz * rz) * (0.5f * (hs_a + hs[nb[s]])) : 0.0f;
      rate += DensityDiffusionMolteni2009::rate<float>(pair_factor, m_j * ir[s], drho_a - drho[s], rho_h, F);
    }
    t[s] = r2 < support2 ? rate : 0.0f;  // the pairs within the support now, as the list's
  }
  return lane_sum(t, n);
}

template <bool kDiffusion>
__attribute__((always_inline)) inline double continuity_with(const RecordSource& src, const PairRecord& ra,
                                                             const std::uint32_t* nb, std::size_t n,
                                                             float half_dt, const CubicSplineKernel& kernel,
                                                             const DiffusionPairConstants& d, float hs_a,
                                                             PairBatch& b) {
  const bool hydrostatic = d.hydrostatic[0] != 0 || d.hydrostatic[1] != 0 || d.hydrostatic[2] != 0;
  const bool uniform = src.uniform_m > 0;  // the fluid neighbours, where their mass is one
  if (hydrostatic && uniform) return fused_continuity<kDiffusion, true, true>(src, ra, nb, n, half_dt, kernel, d, hs_a, b);
  if (hydrostatic) return fused_continuity<kDiffusion, true, false>(src, ra, nb, n, half_dt, kernel, d, hs_a, b);
  if (uniform) return fused_continuity<kDiffusion, false, true>(src, ra, nb, n, half_dt, kernel, d, hs_a, b);
  return fused_continuity<kDiffusion, false, false>(src, ra, nb, n, half_dt, kernel, d, hs_a, b);
}
}  // namespace

TWINMIX_PAIR_KERNEL
double continuity_pairs_from(const RecordSource& src, const PairRecord& ra, const std::uint32_t* nb,
                             std::size_t n, float half_dt, const CubicSplineKernel& kernel,
                             const DiffusionPairConstants& diffusion, float hs_a, PairBatch& b) {
  if (diffusion.pair_factor > 0) {
    return continuity_with<true>(src, ra, nb, n, half_dt, kernel, diffusion, hs_a, b);
  }
  return continuity_with<false>(src, ra, nb, n, half_dt, kernel, diffusion, hs_a, b);
}

TWINMIX_PAIR_KERNEL
WallSums wall_extrapolation_pairs_from(const RecordSource& src, const std::uint32_t q_w[3],
                                       const std::uint32_t* nb, std::size_t n,
                                       const CubicSplineKernel& kernel, PairBatch& b) {
  b.resize(n);
  load_records(src.records, nb, n, b.records);
  const std::uint32_t* __restrict qx = b.records.qx.data();
  const std::uint32_t* __restrict qy = b.records.qy.data();
  const std::uint32_t* __restrict qz = b.records.qz.data();
  const float* __restrict vx = b.records.vx.data();
  const float* __restrict vy = b.records.vy.data();
  const float* __restrict vz = b.records.vz.data();
  const float* __restrict p2 = b.records.s0.data();
  const float* __restrict ir = b.records.s1.data();
  float* __restrict W = b.m.data();
  float* __restrict pw = b.p.data();
  float* __restrict tx = b.tx.data();
  float* __restrict ty = b.ty.data();
  float* __restrict tz = b.tz.data();
  float* __restrict wvx = b.vx.data();
  float* __restrict wvy = b.vy.data();
  float* __restrict wvz = b.vz.data();
  const float ux = src.m_per_unit[0], uy = src.m_per_unit[1], uz = src.m_per_unit[2];
  const std::uint32_t qxa = q_w[0], qya = q_w[1], qza = q_w[2];
  const float h = float(kernel.h()), sigma = float(kernel.sigma());
#pragma omp simd
  for (std::size_t s = 0; s < n; ++s) {
    const float ex = FixedPointFrame::delta(qxa, qx[s], ux);
    const float ey = FixedPointFrame::delta(qya, qy[s], uy);
    const float ez = FixedPointFrame::delta(qza, qz[s], uz);
    const float wk = cubic_spline_value(std::sqrt(ex * ex + ey * ey + ez * ez), h, sigma);
    const float rho = 1.0f / ir[s];
    const float rho_w = rho * wk;
    W[s] = wk, pw[s] = p2[s] * rho * rho * wk;
    tx[s] = rho_w * ex, ty[s] = rho_w * ey, tz[s] = rho_w * ez;
    wvx[s] = vx[s] * wk, wvy[s] = vy[s] * wk, wvz[s] = vz[s] * wk;
  }
  WallSums out;
  out.w = lane_sum(W, n), out.pw = lane_sum(pw, n);
  out.rho_r_w[0] = lane_sum(tx, n), out.rho_r_w[1] = lane_sum(ty, n), out.rho_r_w[2] = lane_sum(tz, n);
  out.v_w[0] = lane_sum(wvx, n), out.v_w[1] = lane_sum(wvy, n), out.v_w[2] = lane_sum(wvz, n);
  return out;
}

}  // namespace twinmix::sph
