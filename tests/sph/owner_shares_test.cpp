// The threads' shares of owner_shares.h: every index visited once, and the fluid's indices on the
// threads that a `schedule(static)` loop over the fluid alone gives them (the pair passes' loops),
// so that a record written in one pass is read by the same thread in the next.
#include "solver/sph/owner_shares.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

namespace twinmix::sph {
namespace {

constexpr std::size_t kFluid = 1003, kAll = 1710;  // shares that do not divide evenly

// Restores the thread count the test found.
struct ThreadCount {
  int saved = omp_get_max_threads();
  ~ThreadCount() { omp_set_num_threads(saved); }
};

std::vector<int> threads_of_fluid_loop(std::size_t n_fluid) {
  std::vector<int> thread(n_fluid, -1);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n_fluid; ++i) thread[i] = omp_get_thread_num();
  return thread;
}

TEST(OwnerShares, VisitEveryIndexOnceOnTheFluidLoopsThreads) {
  const ThreadCount restore;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    std::vector<int> visits(kAll, 0), thread(kAll, -1);
    for_each_in_owner_shares(kFluid, 0, kAll, [&](std::size_t i) {
      ++visits[i];
      thread[i] = omp_get_thread_num();
    });
    const std::vector<int> reference = threads_of_fluid_loop(kFluid);
    for (std::size_t i = 0; i < kAll; ++i) ASSERT_EQ(visits[i], 1) << "index " << i;
    for (std::size_t i = 0; i < kFluid; ++i) {
      ASSERT_EQ(thread[i], reference[i]) << "fluid index " << i << ", " << threads << " threads";
    }
    // The walls get static shares of their own: with 2 threads, the first half on thread 0.
    if (threads == 2) {
      EXPECT_EQ(thread[kFluid], 0);
      EXPECT_EQ(thread[kAll - 1], 1);
    }
  }
}

TEST(OwnerShares, ARangeOfWallsOnlyVisitsTheWalls) {
  const ThreadCount restore;
  omp_set_num_threads(2);
  std::vector<int> visits(kAll, 0);
  for_each_in_owner_shares(kFluid, kFluid, kAll, [&](std::size_t i) { ++visits[i]; });
  for (std::size_t i = 0; i < kAll; ++i) ASSERT_EQ(visits[i], i >= kFluid ? 1 : 0) << "index " << i;
}

}  // namespace
}  // namespace twinmix::sph
