// A prototype, not built by CMake (docs/performance.md, "What the list's build waits on"): does
// writing the neighbour list's 170 MB a step slow down when two threads write at once? Writes
// the same total (ordinary stores, and non-temporal streaming stores that skip the read for
// ownership) from 1 thread, then split over 2, and a read-only pass for comparison; GB/s, medians
// of 5.
// Build and run:
//   g++ -O3 -march=native -fopenmp bench/prototypes/write_bandwidth.cpp -o /tmp/write_bw && /tmp/write_bw
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

constexpr std::size_t kBytes = 170u << 20;
constexpr std::size_t kWords = kBytes / 4;

template <class F>
double median_gb_s(F&& pass) {
  std::vector<double> r;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    pass();
    r.push_back(kBytes / 1e9 / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(r.begin(), r.end());
  return r[2];
}

int main() {
  auto* a = static_cast<std::uint32_t*>(std::aligned_alloc(64, kBytes));
  for (std::size_t i = 0; i < kWords; ++i) a[i] = std::uint32_t(i);  // touched: no page faults below
  volatile std::uint64_t sink = 0;
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    const double store = median_gb_s([&] {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < kWords; i += 16) {
        const __m512i v = _mm512_set1_epi32(int(i));
        _mm512_storeu_si512(a + i, v);
      }
    });
    const double stream = median_gb_s([&] {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < kWords; i += 16) _mm512_stream_si512(reinterpret_cast<__m512i*>(a + i), _mm512_set1_epi32(int(i)));
      _mm_sfence();
    });
    const double read = median_gb_s([&] {
      std::uint64_t s = 0;
#pragma omp parallel for schedule(static) reduction(+ : s)
      for (std::size_t i = 0; i < kWords; ++i) s += a[i];
      sink = sink + s;
    });
    std::printf("%d thread(s): store %.1f GB/s, streaming store %.1f GB/s, read %.1f GB/s\n", threads, store, stream, read);
  }
  std::free(a);
}
