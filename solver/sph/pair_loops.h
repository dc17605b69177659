// The pair sums of one particle as plain loops over arrays (no virtual call, no std::function), in
// float over the particle's neighbours, accumulated in double: what the passes of fluid_rates.cpp,
// continuity.cpp and wall_adami2012.cpp call for each particle. Continuity and momentum read the
// neighbours' records (pair_records.h: fixed-point positions, an integer subtraction then a
// cast); the wall extrapolation and the single-layer wall read the state (separations subtracted
// in double, as minimum images, then cast). Each pair's term is that of terms.h. The kernels are compiled for AVX-512 (x86-64-v4), AVX2 (x86-64-v3) and the baseline,
// and the loader picks one at run time (docs/performance.md); all give the same bits (no fused
// multiply-add: solver/CMakeLists.txt).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/pair_records.h"

#include "solver/sph/density_diffusion.h"
#include "solver/sph/kernel_cubic_spline.h"
#include "solver/sph/terms.h"

namespace twinmix::sph {

// The neighbours of one particle, one float array per quantity; its arrays only grow.
struct PairBatch {
  std::vector<float> dx, dy, dz, r2;  // r_a - r_b and its square
  std::vector<float> dvx, dvy, dvz;   // v_a - v_b (momentum: b's viscous velocity)
  std::vector<float> m;               // m_b (a dummy wall particle: its mass at its density)
  std::vector<float> p2, ir;          // P_b / rho_b^2, 1 / rho_b
  std::vector<float> p;               // the wall extrapolation's P_b W
  std::vector<float> vx, vy, vz;      // the wall extrapolation's W v_b
  std::vector<float> tx, ty, tz;      // scratch: each pair's term, summed in double after
  RecordLanes records;                // the fused loops' neighbours' records
  std::size_t n = 0;
  void resize(std::size_t count);
};

// The neighbour scan of one run of cells: appends to `to` the order[k], k in [begin, end), other
// than self whose float position (fx, fy, fz)[k] lies within sqrt(r2max) of (qx, qy, qz), in
// order; returns how many. `to` has room for end - begin.
std::size_t scan_candidates(const float* fx, const float* fy, const float* fz,
                            const std::uint32_t* order, std::size_t begin, std::size_t end,
                            float qx, float qy, float qz, float r2max, std::uint32_t self,
                            std::uint32_t* to);

// Copies count candidates from (fx, fy, fz, order)[first..] to (ox, oy, oz, oj), the positions
// moved by (sx, sy, sz) (to the periodic image a stencil sees).
void copy_candidates(const float* fx, const float* fy, const float* fz, const std::uint32_t* order,
                     std::size_t first, std::size_t count, float sx, float sy, float sz,
                     float* __restrict ox, float* __restrict oy, float* __restrict oz,
                     std::uint32_t* __restrict oj);

// Loaders, over the n neighbours nb[0..n) of particle a.
// r_a - r_b as minimum images, subtracted in double and cast, and its square (in float).
void load_separations(const double* x, const double* y, const double* z, std::size_t a,
                      const std::uint32_t* nb, std::size_t n, const MinimumImage& mi, PairBatch& out);
// out[s] = va - v[nb[s] - offset] per component, subtracted in double and cast.
void load_differences(const double* vx, const double* vy, const double* vz, std::size_t offset,
                      const double va[3], const std::uint32_t* nb, std::size_t n, float* ox,
                      float* oy, float* oz);
// out[s] = field[nb[s] - offset].
void load_field(const float* field, std::size_t offset, const std::uint32_t* nb, std::size_t n, float* out);
void load_field(const double* field, std::size_t offset, const std::uint32_t* nb, std::size_t n, float* out);

// What the fused loops read of each neighbour b: its record (pair_records.h: position, the
// velocity the pass pairs with, two fields), and the mass of the pair terms (a dummy wall
// particle: its mass at its density) unless every neighbour has the same (the fluid of a scene:
// uniform_m holds it and the loops read no mass, one load a pair fewer). hs: (D1)'s s_b, read
// only with a body force.
struct RecordSource {
  const PairRecord* records;
  const float* m;         // m_b at m[b - m_from]
  std::size_t m_from;
  const float* hs;
  float uniform_m = 0;  // > 0: every m[b] equals it
  std::array<float, 3> m_per_unit;  // the records' frame
};
// The constants of the momentum kernel.
struct MomentumPairConstants {
  CubicSplineKernel kernel;
  ViscosityCleary1998 viscosity;
  float visc_pair_factor;  // xi 4 mu_a mu_b / (mu_a + mu_b)
};

// Pressure (if with_pressure) and Cleary viscosity, eq. (6), of a's batch: adds to acc[3].
void momentum_pairs(PairBatch& b, float p_over_rho2_a, float inv_rho_a, bool with_pressure,
                    const MomentumPairConstants& k, double acc[3]);

// Pressure and Cleary viscosity, eq. (6), of a's neighbours nb[0..n) read from src's momentum
// records (s = P / rho^2, 1 / rho), a's own record `ra`: adds to acc[3]. With wall_chi_pa > 0
// (Adami walls' pairs) the wall background pressure of eq. (W1) too. b: scratch.
void momentum_pairs_from(const RecordSource& src, const PairRecord& ra, const std::uint32_t* nb,
                         std::size_t n, const MomentumPairConstants& k, PairBatch& b,
                         double acc[3], float wall_chi_pa = 0);

// The constants of the density diffusion (D1) in the continuity kernel; pair_factor 0 = none.
struct DiffusionPairConstants {
  float pair_factor = 0;               // 2 delta h c
  float hydrostatic[3] = {0, 0, 0};    // rho0 f / c^2
};

// Continuity, eq. (3), with the density diffusion (D1) if diffusion.pair_factor > 0 (hs_a: s_a),
// over a's neighbours nb[0..n) read from src's continuity records (s = 1 / rho, rho - rho0), a's
// own record `ra`, at the mid-step separations r_ab - half_dt v_ab, over the pairs within the
// kernel's support at r_ab (the neighbour list may hold a few just beyond). b: scratch.
double continuity_pairs_from(const RecordSource& src, const PairRecord& ra, const std::uint32_t* nb,
                             std::size_t n, float half_dt, const CubicSplineKernel& kernel,
                             const DiffusionPairConstants& diffusion, float hs_a, PairBatch& b);

// The kernel-weighted sums of the Adami extrapolation of a wall particle (Adami et al. 2012, eq.
// 27 and 22) over its fluid neighbours nb[0..n): sum W, sum P W, sum rho W r_wf, sum W v_f, read
// from the fluid's momentum records in src (rho = 1 / s1, P = s0 rho^2), q_w the wall particle's
// position in the records' frame. b: scratch.
struct WallSums {
  double w = 0, pw = 0, rho_r_w[3] = {0, 0, 0}, v_w[3] = {0, 0, 0};
};
WallSums wall_extrapolation_pairs_from(const RecordSource& src, const std::uint32_t q_w[3],
                                       const std::uint32_t* nb, std::size_t n,
                                       const CubicSplineKernel& kernel, PairBatch& b);

}  // namespace twinmix::sph
