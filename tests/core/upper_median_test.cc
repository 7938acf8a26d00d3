#include "plucker/base/upper_median.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace plucker {
namespace {

TEST(UpperMedianTest, OddCountGivesTheMiddle) { EXPECT_EQ(UpperMedian({5.0, 1.0, 3.0}), 3.0); }

TEST(UpperMedianTest, EvenCountGivesTheUpperOfTheTwoMiddles) {
  EXPECT_EQ(UpperMedian({4.0, 1.0, 3.0, 2.0}), 3.0);
  EXPECT_EQ(UpperMedian({7.0, -1.0}), 7.0);
}

TEST(UpperMedianTest, OneValueIsItsOwnMedian) { EXPECT_EQ(UpperMedian({2.5}), 2.5); }

TEST(UpperMedianTest, AgreesWithAFullSortAndKeepsTheCallersOrder) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  for (int n = 1; n < 40; ++n) {
    std::vector<double> values(n);
    for (double& v : values) v = value(random);
    const std::vector<double> before = values;
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(UpperMedian(values), sorted[n / 2]) << n << " values";
    EXPECT_EQ(values, before);
  }
}

}  // namespace
}  // namespace plucker
