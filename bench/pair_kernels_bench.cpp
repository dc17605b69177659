// The momentum pair kernel (eq. 6) alone, on one particle's batch of 100 neighbours held in L1:
// the scalar double loop of the former solver against the float kernel of pair_loops.h as the
// CPU's clone runs it (AVX2 + FMA here). Items are pairs: the rate is pairs per second per core
// of the arithmetic, without the loads (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/sph/kernel_cubic_spline.h"
#include "solver/sph/pair_loops.h"

namespace {

using namespace twinmix;

constexpr std::size_t kPairs = 100;
constexpr double kH = 0.9e-3;

struct Batch {
  sph::PairBatch f;
  std::vector<double> dx, dy, dz, r2, dvx, dvy, dvz, m, p2, ir;
};

Batch make_batch() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Batch b;
  b.f.resize(kPairs);
  for (auto* v : {&b.dx, &b.dy, &b.dz, &b.r2, &b.dvx, &b.dvy, &b.dvz, &b.m, &b.p2, &b.ir}) v->resize(kPairs);
  for (std::size_t s = 0; s < kPairs; ++s) {
    double x, y, z;
    do { x = 2 * kH * u(rng), y = 2 * kH * u(rng), z = 2 * kH * u(rng); } while (x * x + y * y + z * z >= 4 * kH * kH);
    b.dx[s] = x, b.dy[s] = y, b.dz[s] = z, b.r2[s] = x * x + y * y + z * z;
    b.dvx[s] = 0.01 * u(rng), b.dvy[s] = 0.01 * u(rng), b.dvz[s] = 0.01 * u(rng);
    b.m[s] = 4.2e-7, b.p2[s] = 1e-3 * (1 + 0.1 * u(rng)), b.ir[s] = 1e-3;
    b.f.dx[s] = float(x), b.f.dy[s] = float(y), b.f.dz[s] = float(z), b.f.r2[s] = float(b.r2[s]);
    b.f.dvx[s] = float(b.dvx[s]), b.f.dvy[s] = float(b.dvy[s]), b.f.dvz[s] = float(b.dvz[s]);
    b.f.m[s] = float(b.m[s]), b.f.p2[s] = float(b.p2[s]), b.f.ir[s] = float(b.ir[s]);
  }
  return b;
}

const sph::CubicSplineKernel kKernel(kH);
const sph::ViscosityCleary1998 kViscosity{5.0, 0.01 * kH * kH};

void BM_MomentumPairsScalarDouble(benchmark::State& state) {
  const Batch b = make_batch();
  const double visc = kViscosity.xi * 2 * 8.9e-4 * 1e-3, eta2 = kViscosity.eta2_m2, pa = 1e-3;
  for (auto _ : state) {
    double ax = 0, ay = 0, az = 0;
    for (std::size_t s = 0; s < kPairs; ++s) {  // the former solver's fluid_fluid loop
      const double F = kKernel.gradient_factor(std::sqrt(b.r2[s]));
      const double v_dot_r = b.dvx[s] * b.dx[s] + b.dvy[s] * b.dy[s] + b.dvz[s] * b.dz[s];
      const double coef = b.m[s] * F * (visc * b.ir[s] * v_dot_r / (b.r2[s] + eta2) - (pa + b.p2[s]));
      ax += coef * b.dx[s], ay += coef * b.dy[s], az += coef * b.dz[s];
    }
    benchmark::DoNotOptimize(ax), benchmark::DoNotOptimize(ay), benchmark::DoNotOptimize(az);
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
}

void BM_MomentumPairsFloat(benchmark::State& state) {
  Batch b = make_batch();
  const sph::MomentumPairConstants k{kKernel, kViscosity, float(kViscosity.xi * 2 * 8.9e-4)};
  for (auto _ : state) {
    double acc[3] = {0, 0, 0};
    sph::momentum_pairs(b.f, 1e-3f, 1e-3f, true, k, acc);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
}

}  // namespace

BENCHMARK(BM_MomentumPairsScalarDouble);
BENCHMARK(BM_MomentumPairsFloat);
