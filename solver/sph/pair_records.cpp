#include "solver/sph/pair_records.h"

#include <algorithm>
#include <cstring>

#include "solver/sph/neighbour_grid.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define TWINMIX_RECORDS_AVX2 1
#include <immintrin.h>
#else
#define TWINMIX_RECORDS_AVX2 0
#endif

namespace twinmix::sph {

FixedPointFrame::FixedPointFrame(const Domain& d) {
  for (int a = 0; a < 3; ++a) {
    periodic[a] = d.periodic[a];
    if (periodic[a]) {
      origin_m[a] = d.lo[a];
      units_per_m[a] = kUnits / d.length(a);
      m_per_unit[a] = float(d.length(a) / kUnits);
    } else {  // lo - 2^31 units: lo sits in the middle of the range
      origin_m[a] = d.lo[a] - kUnits / 2 * kOpenUnit_m;
      units_per_m[a] = 1 / kOpenUnit_m;
      m_per_unit[a] = float(kOpenUnit_m);
    }
  }
}

void throw_beyond_frame() {
  throw ParticlesSpreadTooFar(
      "a particle lies more than 0.25 m from the domain's origin along an open axis (an escaped "
      "or non-finite position): beyond the pair loops' fixed-point frame");
}

void RecordLanes::resize(std::size_t n) {
  const std::size_t need = (n + 7) / 8 * 8;
  if (qx.size() >= need) return;
  const std::size_t c = std::max<std::size_t>(2 * need, 256);
  for (auto* v : {&qx, &qy, &qz}) v->resize(c);
  for (auto* v : {&vx, &vy, &vz, &s0, &s1}) v->resize(c);
}

namespace {
void load_records_portable(const PairRecord* records, const std::uint32_t* nb, std::size_t n,
                           RecordLanes& out) {
  for (std::size_t s = 0; s < n; ++s) {
    const PairRecord& r = records[nb[s]];
    out.qx[s] = r.q[0], out.qy[s] = r.q[1], out.qz[s] = r.q[2];
    out.vx[s] = r.v[0], out.vy[s] = r.v[1], out.vz[s] = r.v[2];
    out.s0[s] = r.s[0], out.s1[s] = r.s[1];
  }
}

#if TWINMIX_RECORDS_AVX2
// Eight records at a time: eight aligned 32-byte loads, an 8 x 8 transpose in registers (unpack,
// shuffle, permute), eight stores, one per word. A tail repeats the last record (its lanes lie
// beyond n, which no kernel reads). (Loading half records with an insert from memory in place of
// the permutes measured 4.7 % slower a step on this machine's AMD EPYC.)
__attribute__((target("avx2"))) void load_records_avx2(const PairRecord* records,
                                                       const std::uint32_t* nb, std::size_t n,
                                                       RecordLanes& out) {
  float* lane[8] = {reinterpret_cast<float*>(out.qx.data()), reinterpret_cast<float*>(out.qy.data()),
                    reinterpret_cast<float*>(out.qz.data()), out.vx.data(), out.vy.data(),
                    out.vz.data(), out.s0.data(), out.s1.data()};
  for (std::size_t s = 0; s < n; s += 8) {
    __m256 t[8];
    for (std::size_t l = 0; l < 8; ++l) {
      const PairRecord* r = &records[nb[std::min(s + l, n - 1)]];
      t[l] = _mm256_load_ps(reinterpret_cast<const float*>(r));
    }
    const __m256 u0 = _mm256_unpacklo_ps(t[0], t[1]), u1 = _mm256_unpackhi_ps(t[0], t[1]);
    const __m256 u2 = _mm256_unpacklo_ps(t[2], t[3]), u3 = _mm256_unpackhi_ps(t[2], t[3]);
    const __m256 u4 = _mm256_unpacklo_ps(t[4], t[5]), u5 = _mm256_unpackhi_ps(t[4], t[5]);
    const __m256 u6 = _mm256_unpacklo_ps(t[6], t[7]), u7 = _mm256_unpackhi_ps(t[6], t[7]);
    const __m256 w0 = _mm256_shuffle_ps(u0, u2, 0x44), w1 = _mm256_shuffle_ps(u0, u2, 0xEE);
    const __m256 w2 = _mm256_shuffle_ps(u1, u3, 0x44), w3 = _mm256_shuffle_ps(u1, u3, 0xEE);
    const __m256 w4 = _mm256_shuffle_ps(u4, u6, 0x44), w5 = _mm256_shuffle_ps(u4, u6, 0xEE);
    const __m256 w6 = _mm256_shuffle_ps(u5, u7, 0x44), w7 = _mm256_shuffle_ps(u5, u7, 0xEE);
    _mm256_storeu_ps(lane[0] + s, _mm256_permute2f128_ps(w0, w4, 0x20));
    _mm256_storeu_ps(lane[1] + s, _mm256_permute2f128_ps(w1, w5, 0x20));
    _mm256_storeu_ps(lane[2] + s, _mm256_permute2f128_ps(w2, w6, 0x20));
    _mm256_storeu_ps(lane[3] + s, _mm256_permute2f128_ps(w3, w7, 0x20));
    _mm256_storeu_ps(lane[4] + s, _mm256_permute2f128_ps(w0, w4, 0x31));
    _mm256_storeu_ps(lane[5] + s, _mm256_permute2f128_ps(w1, w5, 0x31));
    _mm256_storeu_ps(lane[6] + s, _mm256_permute2f128_ps(w2, w6, 0x31));
    _mm256_storeu_ps(lane[7] + s, _mm256_permute2f128_ps(w3, w7, 0x31));
  }
}
#endif
}  // namespace

void load_records(const PairRecord* records, const std::uint32_t* nb, std::size_t n, RecordLanes& out) {
  out.resize(n);
  if (n == 0) return;
#if TWINMIX_RECORDS_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return load_records_avx2(records, nb, n, out);
#endif
  load_records_portable(records, nb, n, out);
}

}  // namespace twinmix::sph
