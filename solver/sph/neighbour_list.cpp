#include "solver/sph/neighbour_list.h"

namespace twinmix::sph {

void NeighbourList::build(const Particles& ps, const NeighbourGrid& grid, bool with_walls) {
  domain_ = grid.domain();
  const std::vector<std::uint32_t>& fluid = grid.fluid_cell_order();
  const std::vector<std::uint32_t>& walls = grid.wall_cell_order();
  const std::size_t n = with_walls ? ps.size() : ps.n_fluid;
  auto particle_at = [&](std::size_t r) { return r < fluid.size() ? fluid[r] : walls[r - fluid.size()]; };
  // The fluid's blocks, then the walls': no block holds both, and each kind's blocks are built in
  // static shares, so that a block is built by the thread that reads it in the pair passes (their
  // shares of the fluid and of the walls, owner_shares.h).
  const std::size_t n_fluid = ps.n_fluid;
  const std::size_t fluid_blocks = (n_fluid + kBlock - 1) / kBlock;
  const std::size_t n_blocks = fluid_blocks + (n - n_fluid + kBlock - 1) / kBlock;
  auto slot_of = [&](std::size_t r) { return r < n_fluid ? r : fluid_blocks * kBlock + (r - n_fluid); };
  rank_.resize(ps.size());
#pragma omp parallel for schedule(static)
  for (std::size_t r = 0; r < n; ++r) rank_[particle_at(r)] = static_cast<std::uint32_t>(slot_of(r));
  if (blocks_.size() < n_blocks) blocks_.resize(n_blocks);
  n_blocks_ = n_blocks;
  auto build_block = [&](std::size_t b, std::size_t first, std::size_t last,
                         NeighbourGrid::Candidates& fluid_candidates,
                         NeighbourGrid::Candidates& wall_candidates) {
    Block& block = blocks_[b];
    block.j.n = 0;
    block.offset.resize(2 * (last - first) + 1);
    block.offset[0] = 0;
    for (std::size_t r = first; r < last; ++r) {
      const std::size_t i = particle_at(r), k = 2 * (r - first);
      grid.append_fluid_neighbours(ps, i, fluid_candidates, block.j);
      block.offset[k + 1] = static_cast<std::uint32_t>(block.j.n);
      if (ps.is_fluid(i)) grid.append_wall_neighbours(ps, i, wall_candidates, block.j);
      block.offset[k + 2] = static_cast<std::uint32_t>(block.j.n);
    }
  };
#pragma omp parallel
  {
    NeighbourGrid::Candidates fluid_candidates, wall_candidates;
#pragma omp for schedule(static) nowait
    for (std::size_t b = 0; b < fluid_blocks; ++b) {
      build_block(b, b * kBlock, std::min(n_fluid, (b + 1) * kBlock), fluid_candidates, wall_candidates);
    }
#pragma omp for schedule(static)
    for (std::size_t b = fluid_blocks; b < n_blocks; ++b) {
      const std::size_t first = n_fluid + (b - fluid_blocks) * kBlock;
      build_block(b, first, std::min(n, first + kBlock), fluid_candidates, wall_candidates);
    }
  }
}

std::size_t NeighbourList::pairs() const {
  std::size_t n = 0;
  for (std::size_t b = 0; b < n_blocks_; ++b) n += blocks_[b].offset.back();
  return n;
}

std::size_t NeighbourList::bytes() const {
  std::size_t n = 0;
  for (const Block& b : blocks_) n += b.j.resident_bytes() + 4 * b.offset.capacity();
  return n;
}

}  // namespace twinmix::sph
