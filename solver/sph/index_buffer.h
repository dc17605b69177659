// A growing buffer of particle indices, filled by NeighbourGrid::append_* (a neighbour list's
// block, kept from step to step). Its storage is pages of its own (an anonymous mapping, grown by
// mremap, which moves page tables instead of copying), so that only the pages written are
// resident: the room reserved ahead costs address space, not memory, and grows by an eighth at a
// time where a vector's slack (zero-filled) was a fiftieth (docs/performance.md, "The walls'
// kinematics on demand, the list's own pages"). Linux (mremap).
#pragma once

#include <cstddef>
#include <cstdint>

namespace twinmix::sph {

class IndexBuffer {
 public:
  IndexBuffer() = default;
  IndexBuffer(IndexBuffer&& other) noexcept;
  IndexBuffer& operator=(IndexBuffer&& other) noexcept;
  IndexBuffer(const IndexBuffer&) = delete;
  IndexBuffer& operator=(const IndexBuffer&) = delete;
  ~IndexBuffer();

  std::size_t n = 0;  // indices held

  // Room for `extra` more indices after the n held. Throws std::bad_alloc if the pages cannot be
  // had.
  std::uint32_t* room(std::size_t extra) {
    if (n + extra > capacity_) grow(n + extra);
    high_water_ = n + extra > high_water_ ? n + extra : high_water_;
    return data_ + n;
  }
  const std::uint32_t* data() const { return data_; }
  // An upper bound on the bytes resident: the pages up to the most room ever handed out.
  std::size_t resident_bytes() const;

 private:
  void grow(std::size_t at_least);
  void release();

  std::uint32_t* data_ = nullptr;
  std::size_t capacity_ = 0;    // indices mapped
  std::size_t high_water_ = 0;  // the most indices room() ever handed out
};

}  // namespace twinmix::sph
