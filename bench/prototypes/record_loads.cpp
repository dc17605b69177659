// A prototype, not built by CMake (docs/performance.md, "The loads of a pair: a prototype"): the
// loads of a neighbour's data in a momentum-like pair loop, three ways, on 16 384 particles with
// 100 neighbours each from an index window of +-600 (the data in L2, as in cell order).
//   A: element loads from the state's arrays, as solver/sph/pair_loops.cpp does today (x, y, z and
//      v in double, subtracted in double and cast; P/rho^2 and 1/rho in float);
//   B: the positions as in A, the velocities and fields from one 32-byte float record per
//      particle, eight records loaded whole and transposed (AVX2) into a batch;
//   C: all eight fields (positions as floats too) from the record.
// Build and run (x86-64 with AVX2):
//   g++ -O3 -march=native -fno-math-errno -fno-trapping-math -ffp-contract=off -fopenmp-simd \
//       bench/prototypes/record_loads.cpp -o /tmp/record_loads && /tmp/record_loads
#include <immintrin.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <random>
#include <vector>
#include <algorithm>
constexpr int N = 16384, K = 100;
struct alignas(32) Rec { float a[8]; };
std::vector<double> x(N), y(N), z(N), vx(N), vy(N), vz(N);
std::vector<float> p2(N), ir(N);
std::vector<Rec> rv(N), rc(N);
std::vector<uint32_t> nb(size_t(N) * K);
static inline float kern(float r2, float h) {
  const float q = std::sqrt(r2) / h;
  return q < 1.f ? (-3.f + 2.25f * q) : (q < 2.f ? -0.75f * (2.f - q) * (2.f - q) / q : 0.f);
}
__attribute__((noinline)) void pair_A(int a, const uint32_t* __restrict j, double acc[3]) {
  float tx[K], ty[K], tz[K];
  const double xa = x[a], ya = y[a], za = z[a], vxa = vx[a], vya = vy[a], vza = vz[a];
  const float pa = p2[a], ia = ir[a];
#pragma omp simd
  for (int s = 0; s < K; ++s) {
    const uint32_t b = j[s];
    const float ex = float(xa - x[b]), ey = float(ya - y[b]), ez = float(za - z[b]);
    const float r2 = ex * ex + ey * ey + ez * ez;
    const float dvx = float(vxa - vx[b]), dvy = float(vya - vy[b]), dvz = float(vza - vz[b]);
    const float vr = dvx * ex + dvy * ey + dvz * ez;
    const float c = kern(r2, 0.0015f) * (-(pa + p2[b]) + 1e-3f * ia * ir[b] * vr / (r2 + 1e-9f));
    tx[s] = c * ex, ty[s] = c * ey, tz[s] = c * ez;
  }
  double sx = 0, sy = 0, sz = 0;
  for (int s = 0; s < K; ++s) sx += tx[s], sy += ty[s], sz += tz[s];
  acc[0] += sx, acc[1] += sy, acc[2] += sz;
}
// 8 records -> 8 field vectors of 8 lanes
static inline void transpose8(const Rec* const* r, __m256 out[8]) {
  __m256 t0 = _mm256_load_ps(r[0]->a), t1 = _mm256_load_ps(r[1]->a), t2 = _mm256_load_ps(r[2]->a), t3 = _mm256_load_ps(r[3]->a);
  __m256 t4 = _mm256_load_ps(r[4]->a), t5 = _mm256_load_ps(r[5]->a), t6 = _mm256_load_ps(r[6]->a), t7 = _mm256_load_ps(r[7]->a);
  __m256 u0 = _mm256_unpacklo_ps(t0, t1), u1 = _mm256_unpackhi_ps(t0, t1), u2 = _mm256_unpacklo_ps(t2, t3), u3 = _mm256_unpackhi_ps(t2, t3);
  __m256 u4 = _mm256_unpacklo_ps(t4, t5), u5 = _mm256_unpackhi_ps(t4, t5), u6 = _mm256_unpacklo_ps(t6, t7), u7 = _mm256_unpackhi_ps(t6, t7);
  __m256 s0 = _mm256_shuffle_ps(u0, u2, 0x44), s1 = _mm256_shuffle_ps(u0, u2, 0xEE), s2 = _mm256_shuffle_ps(u1, u3, 0x44), s3 = _mm256_shuffle_ps(u1, u3, 0xEE);
  __m256 s4 = _mm256_shuffle_ps(u4, u6, 0x44), s5 = _mm256_shuffle_ps(u4, u6, 0xEE), s6 = _mm256_shuffle_ps(u5, u7, 0x44), s7 = _mm256_shuffle_ps(u5, u7, 0xEE);
  out[0] = _mm256_permute2f128_ps(s0, s4, 0x20); out[1] = _mm256_permute2f128_ps(s1, s5, 0x20);
  out[2] = _mm256_permute2f128_ps(s2, s6, 0x20); out[3] = _mm256_permute2f128_ps(s3, s7, 0x20);
  out[4] = _mm256_permute2f128_ps(s0, s4, 0x31); out[5] = _mm256_permute2f128_ps(s1, s5, 0x31);
  out[6] = _mm256_permute2f128_ps(s2, s6, 0x31); out[7] = _mm256_permute2f128_ps(s3, s7, 0x31);
}
alignas(64) float bt[8][K + 8];
static inline void load_records(const std::vector<Rec>& R, const uint32_t* j) {
  for (int s = 0; s < K; s += 8) {
    const Rec* r[8];
    for (int l = 0; l < 8; ++l) r[l] = &R[j[std::min(s + l, K - 1)]];
    __m256 f[8];
    transpose8(r, f);
    for (int k = 0; k < 8; ++k) _mm256_storeu_ps(&bt[k][s], f[k]);
  }
}
__attribute__((noinline)) void pair_B(int a, const uint32_t* __restrict j, double acc[3]) {
  load_records(rv, j);  // vx vy vz p2 ir
  float tx[K], ty[K], tz[K];
  const double xa = x[a], ya = y[a], za = z[a];
  const float vxa = float(vx[a]), vya = float(vy[a]), vza = float(vz[a]), pa = p2[a], ia = ir[a];
#pragma omp simd
  for (int s = 0; s < K; ++s) {
    const uint32_t b = j[s];
    const float ex = float(xa - x[b]), ey = float(ya - y[b]), ez = float(za - z[b]);
    const float r2 = ex * ex + ey * ey + ez * ez;
    const float dvx = vxa - bt[0][s], dvy = vya - bt[1][s], dvz = vza - bt[2][s];
    const float vr = dvx * ex + dvy * ey + dvz * ez;
    const float c = kern(r2, 0.0015f) * (-(pa + bt[3][s]) + 1e-3f * ia * bt[4][s] * vr / (r2 + 1e-9f));
    tx[s] = c * ex, ty[s] = c * ey, tz[s] = c * ez;
  }
  double sx = 0, sy = 0, sz = 0;
  for (int s = 0; s < K; ++s) sx += tx[s], sy += ty[s], sz += tz[s];
  acc[0] += sx, acc[1] += sy, acc[2] += sz;
}
__attribute__((noinline)) void pair_C(int a, const uint32_t* __restrict j, double acc[3]) {
  load_records(rc, j);  // x y z vx vy vz p2 ir, positions as float
  float tx[K], ty[K], tz[K];
  const Rec& A = rc[a];
  const float xa = A.a[0], ya = A.a[1], za = A.a[2], vxa = A.a[3], vya = A.a[4], vza = A.a[5], pa = A.a[6], ia = A.a[7];
#pragma omp simd
  for (int s = 0; s < K; ++s) {
    const float ex = xa - bt[0][s], ey = ya - bt[1][s], ez = za - bt[2][s];
    const float r2 = ex * ex + ey * ey + ez * ez;
    const float dvx = vxa - bt[3][s], dvy = vya - bt[4][s], dvz = vza - bt[5][s];
    const float vr = dvx * ex + dvy * ey + dvz * ez;
    const float c = kern(r2, 0.0015f) * (-(pa + bt[6][s]) + 1e-3f * ia * bt[7][s] * vr / (r2 + 1e-9f));
    tx[s] = c * ex, ty[s] = c * ey, tz[s] = c * ez;
  }
  double sx = 0, sy = 0, sz = 0;
  for (int s = 0; s < K; ++s) sx += tx[s], sy += ty[s], sz += tz[s];
  acc[0] += sx, acc[1] += sy, acc[2] += sz;
}
int main() {
  std::mt19937 g(1);
  std::uniform_real_distribution<double> u(0, 0.003), w(-0.05, 0.05);
  for (int i = 0; i < N; ++i) {
    x[i] = 0.1 + u(g) + 1e-6 * i; y[i] = u(g); z[i] = u(g); vx[i] = w(g); vy[i] = w(g); vz[i] = w(g);
    p2[i] = 1e-3f * float(w(g)); ir[i] = 1e-3f;
    rv[i] = Rec{{float(vx[i]), float(vy[i]), float(vz[i]), p2[i], ir[i], 0, 0, 0}};
    rc[i] = Rec{{float(x[i]), float(y[i]), float(z[i]), float(vx[i]), float(vy[i]), float(vz[i]), p2[i], ir[i]}};
  }
  for (int i = 0; i < N; ++i) {
    std::uniform_int_distribution<int> d(std::max(0, i - 600), std::min(N - 1, i + 600));
    for (int s = 0; s < K; ++s) nb[size_t(i) * K + s] = d(g);
    std::sort(&nb[size_t(i) * K], &nb[size_t(i) * K + K]);
  }
  for (int v = 0; v < 3; ++v) {
    for (int rep = 0; rep < 3; ++rep) {
      double acc[3] = {0, 0, 0};
      auto t0 = std::chrono::steady_clock::now();
      for (int it = 0; it < 20; ++it)
        for (int a = 0; a < N; ++a) (v == 0 ? pair_A : v == 1 ? pair_B : pair_C)(a, &nb[size_t(a) * K], acc);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      printf("%c  %.2f ns/pair  (%g)\n", "ABC"[v], s / (20.0 * N * K) * 1e9, acc[0]);
    }
  }
}
