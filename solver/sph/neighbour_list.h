// One neighbour list per step, shared by every pass that sums over pairs (continuity, the density
// filter, the Adami wall extrapolation, momentum, push-out): built once from the cell grid, in its
// visiting order, so that each particle's sums run in one fixed order whatever the number of
// threads. Only indices are stored (4 bytes a pair); each pass takes the separations from the
// positions it sees.
//
// The lists are built in the grid's cell order (fluid, then walls), so that the particles of a cell
// share one gathering of their stencil's candidates, and stored in fixed blocks of kBlock
// particles of that order (the fluid's blocks, then the walls', none holding both), each with its
// own storage: the blocks are built in parallel and the layout does not depend on the number of
// threads. For a fluid particle the list holds its fluid
// neighbours, then its wall neighbours; for a wall particle (built only when the wall model asks
// for it) its fluid neighbours.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/particles.h"

namespace twinmix::sph {

struct IndexSpan {
  const std::uint32_t* first = nullptr;
  std::size_t n = 0;
  const std::uint32_t* begin() const { return first; }
  const std::uint32_t* end() const { return first + n; }
  std::size_t size() const { return n; }
  std::uint32_t operator[](std::size_t s) const { return first[s]; }
};

class NeighbourList {
 public:
  static constexpr std::size_t kBlock = 512;

  // The neighbours within the grid's radius of every fluid particle and, when with_walls, the
  // fluid neighbours of every wall particle.
  void build(const Particles& ps, const NeighbourGrid& grid, bool with_walls);

  // Fluid neighbours of particle i (fluid, or a wall particle if the walls were built).
  IndexSpan fluid_of(std::size_t i) const { return span(i, 0); }
  // Wall neighbours of fluid particle i.
  IndexSpan walls_of(std::size_t i) const { return span(i, 1); }

  const Domain& domain() const { return domain_; }
  std::size_t pairs() const;  // stored pairs, all particles
  std::size_t bytes() const;  // storage resident (an upper bound: the pages written)

 private:
  // Particle k of the block: fluid neighbours j[offset[2k] .. offset[2k + 1]), wall neighbours
  // j[offset[2k + 1] .. offset[2k + 2]).
  // A cache line of its own: the two threads build neighbouring blocks at once, and the count
  // each writes as it appends (j.n) shared a line with the next block's (docs/performance.md,
  // "False sharing in the list's build").
  struct alignas(64) Block {
    IndexBuffer j;
    std::vector<std::uint32_t> offset;
  };
  IndexSpan span(std::size_t i, int part) const {
    const std::size_t r = rank_[i];
    const Block& b = blocks_[r / kBlock];
    const std::size_t k = 2 * (r % kBlock) + part;
    return {b.j.data() + b.offset[k], b.offset[k + 1] - b.offset[k]};
  }

  Domain domain_;
  std::vector<Block> blocks_;  // storage kept from build to build
  std::size_t n_blocks_ = 0;   // in use
  // Each particle's slot: its place in the build order, the walls' counted from the first block
  // after the fluid's (block = slot / kBlock).
  std::vector<std::uint32_t> rank_;
};

}  // namespace twinmix::sph
