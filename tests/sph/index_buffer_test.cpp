// The neighbour list's growing index buffer (solver/sph/index_buffer.h): what it holds survives
// its growth and a move, and its resident bound covers the room handed out, in whole pages.
#include "solver/sph/index_buffer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace twinmix::sph {
namespace {

// Appends count indices first, first + 1, ... in slices of at most 100, as the grid's scan does.
void append(IndexBuffer& b, std::uint32_t first, std::size_t count) {
  for (std::size_t done = 0; done < count;) {
    const std::size_t slice = std::min<std::size_t>(100, count - done);
    std::uint32_t* to = b.room(slice);
    for (std::size_t k = 0; k < slice; ++k) to[k] = first + std::uint32_t(done + k);
    b.n += slice, done += slice;
  }
}

TEST(IndexBuffer, KeepsItsIndicesThroughGrowthAndAMove) {
  IndexBuffer b;
  append(b, 7, 300000);  // 1.2 MB: many growths
  ASSERT_EQ(b.n, 300000u);
  IndexBuffer moved(std::move(b));
  EXPECT_EQ(b.n, 0u);
  EXPECT_EQ(b.data(), nullptr);
  for (std::size_t k = 0; k < moved.n; ++k) ASSERT_EQ(moved.data()[k], 7 + k) << k;
  // Refilled from the start (the list's next build): the storage is kept.
  const std::uint32_t* storage = moved.data();
  moved.n = 0;
  append(moved, 1, 1000);
  EXPECT_EQ(moved.data(), storage);
  EXPECT_EQ(moved.data()[999], 1000u);
}

TEST(IndexBuffer, ItsResidentBoundCoversTheMostRoomHandedOutInWholePages) {
  IndexBuffer b;
  EXPECT_EQ(b.resident_bytes(), 0u);
  append(b, 0, 5000);  // 20 000 bytes
  const std::size_t bytes = b.resident_bytes();
  EXPECT_GE(bytes, 5000 * sizeof(std::uint32_t));
  EXPECT_LT(bytes, 5000 * sizeof(std::uint32_t) + 2 * 65536);  // a page of any usual size beyond
  b.n = 0;
  append(b, 0, 10);  // a smaller build leaves the pages written before
  EXPECT_EQ(b.resident_bytes(), bytes);
}

}  // namespace
}  // namespace twinmix::sph
