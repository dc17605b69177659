// What the pair loops read of a neighbour, as one 32-byte record per particle, prepared once per
// pass: its position in 32-bit fixed point and three velocity components and two pass-specific
// fields in float. A loop loads a neighbour's record whole (one load, then a transpose, in place
// of eight element loads and three double subtractions: docs/performance.md, "Records").
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"

namespace twinmix::sph {

// Positions as unsigned 32-bit fixed point per axis, so that a pair's separation is an integer
// subtraction, exact, then one conversion to float: no accuracy is lost on a large domain (the
// issue's rule; a float position 270 mm from its origin would lose 1e-5 of a spacing).
//  - A periodic axis of length L maps [lo, lo + L) onto the full 2^32 units: the wrap of the
//    unsigned subtraction is the minimum image, for free. A unit is L / 2^32 (6e-11 m for
//    L = 270 mm).
//  - An open axis has units of 2^-33 m (1.2e-10 m, the float spacing of a separation near 1 mm)
//    around the domain's lo, which covers lo +- 0.25 m; a position beyond it throws
//    ParticlesSpreadTooFar (an escaped particle, reported as unstable).
// The frame depends on the domain only, so that a run resumed from a checkpoint gets the same bits.
struct FixedPointFrame {
  static constexpr double kOpenUnit_m = 1.0 / double(1ull << 33);
  static constexpr double kUnits = double(1ull << 32);
  std::array<double, 3> origin_m{}, units_per_m{};
  std::array<float, 3> m_per_unit{};
  std::array<bool, 3> periodic{};

  explicit FixedPointFrame(const Domain& d);
  // The position's units on the three axes; false where one on an open axis is out of range.
  bool place(double x_m, double y_m, double z_m, std::uint32_t q[3]) const {
    const double r[3] = {x_m, y_m, z_m};
    bool in = true;
    for (int a = 0; a < 3; ++a) {
      const double u = std::floor((r[a] - origin_m[a]) * units_per_m[a] + 0.5);
      if (periodic[a]) {  // the position's image in [lo, lo + L), as units modulo 2^32
        q[a] = std::uint32_t(std::uint64_t(std::int64_t(u - kUnits * std::floor(u / kUnits))));
      } else {
        in = in && u >= 0 && u < kUnits;
        q[a] = in ? std::uint32_t(u) : 0;
      }
    }
    return in;
  }
  // r_a - r_b along an axis, in metres, from the two positions' units.
  static float delta(std::uint32_t qa, std::uint32_t qb, float m_per_unit) {
    return float(std::int32_t(qa - qb)) * m_per_unit;  // modular: the minimum image on a periodic axis
  }
};

// One particle's record. `v` is the velocity the pass pairs with (the viscous term: a wall's
// ghost velocity); `s` holds the pass's two fields (momentum: P / rho^2 and 1 / rho; continuity:
// 1 / rho and rho - rho0).
struct alignas(32) PairRecord {
  std::uint32_t q[3];
  float v[3];
  float s[2];
};
static_assert(sizeof(PairRecord) == 32, "a record is one 32-byte load");

// The records of n neighbours nb[0..n), transposed into one array per word: what the pair
// kernels read. Its arrays only grow; each holds n rounded up to 8.
struct RecordLanes {
  std::vector<std::uint32_t> qx, qy, qz;
  std::vector<float> vx, vy, vz, s0, s1;
  void resize(std::size_t n);
};
void load_records(const PairRecord* records, const std::uint32_t* nb, std::size_t n, RecordLanes& out);

// The message a pass throws (as ParticlesSpreadTooFar) when FixedPointFrame::place failed.
[[noreturn]] void throw_beyond_frame();

}  // namespace twinmix::sph
