#include "plucker/ceres/elimination_slots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace plucker {
namespace {

TEST(EliminationSlotsTest, OneThreadKeepsTheOrder) {
  const std::vector<uint32_t> key = {5, 1, 4, 1, 3};
  EXPECT_EQ(EliminationSlots(key, 1, 0), (std::vector<size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(EliminationSlots(key, 0, 7), (std::vector<size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(EliminationSlots({}, 2, 0).empty());
}

// A small case worked by hand: keys 3 0 2 1 (sorted: blocks 1, 3, 2, 0), two threads, slot 0 is chunk 0.
// Work item 0 owns slots 0 and 2 and gets the two lowest keys (blocks 1, 3); work item 1 slots 1 and 3.
TEST(EliminationSlotsTest, TwoThreadsByHand) {
  EXPECT_EQ(EliminationSlots({3, 0, 2, 1}, 2, 0), (std::vector<size_t>{3, 0, 1, 2}));
  // After an odd number of chunks, work item 0 owns slots 1 and 3.
  EXPECT_EQ(EliminationSlots({3, 0, 2, 1}, 2, 5), (std::vector<size_t>{2, 1, 0, 3}));
}

// For any sizes: a permutation of the slots, and each work item's blocks (the slots s with
// (first_chunk + s) mod threads = item, in slot order) are one run of the blocks sorted by key (ties by
// index), the runs in work-item order.
TEST(EliminationSlotsTest, EachWorkItemGetsOneRunOfTheSortedBlocks) {
  std::mt19937 rng(3);
  for (int threads : {2, 3, 4}) {
    for (size_t first_chunk : {0, 1, 2, 7}) {
      for (size_t n : {1, 2, 3, 5, 8, 13, 100, 101}) {
        std::vector<uint32_t> key(n);
        for (uint32_t& k : key) k = std::uniform_int_distribution<uint32_t>(0, 20)(rng);
        const std::vector<size_t> slot = EliminationSlots(key, threads, first_chunk);
        ASSERT_EQ(slot.size(), n);
        std::vector<size_t> block_at(n, n);
        for (size_t i = 0; i < n; ++i) {
          ASSERT_LT(slot[i], n);
          ASSERT_EQ(block_at[slot[i]], n) << "slot " << slot[i] << " used twice";
          block_at[slot[i]] = i;
        }
        std::vector<size_t> sorted(n);
        for (size_t i = 0; i < n; ++i) sorted[i] = i;
        std::stable_sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
        std::vector<size_t> dealt;
        for (int item = 0; item < threads; ++item) {
          for (size_t s = 0; s < n; ++s) {
            if ((first_chunk + s) % threads == static_cast<size_t>(item)) dealt.push_back(block_at[s]);
          }
        }
        EXPECT_EQ(dealt, sorted) << threads << " threads, first chunk " << first_chunk << ", n " << n;
      }
    }
  }
}

}  // namespace
}  // namespace plucker
