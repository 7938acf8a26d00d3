#include "plucker/base/counted.h"

#include <gtest/gtest.h>

namespace plucker {
namespace {

TEST(CountedTest, OneIsSingularEveryOtherCountPlural) {
  EXPECT_EQ(Counted(1, "camera"), "1 camera");
  EXPECT_EQ(Counted(0, "camera"), "0 cameras");
  EXPECT_EQ(Counted(2, "free parameter"), "2 free parameters");
  EXPECT_EQ(Counted(-1, "line"), "-1 lines");
  EXPECT_EQ(Counted(1, "matrix", "matrices"), "1 matrix");
  EXPECT_EQ(Counted(3, "matrix", "matrices"), "3 matrices");
}

}  // namespace
}  // namespace plucker
