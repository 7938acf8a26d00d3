// RenderRegion (support/synthetic_images.h) supersamples only the pixels near a boundary; on the
// kinds of region the detection tests render, that must give the very image that supersampling every
// pixel gives.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "support/angles.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

using plucker::testing::kPi;

int DifferingPixels(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

TEST(SyntheticImages, HalfPlanesEqualSupersamplingEveryPixel) {
  for (int step = 0; step < 26; ++step) {
    const double angle = step * 7.1 * kPi / 180.0, offset = 0.37 * step - 4.0;
    const Eigen::Vector2d n(std::cos(angle), std::sin(angle)), centre(100.0, 80.0);
    auto inside = [&](const Eigen::Vector2d& p) { return n.dot(p - centre) > offset; };
    const cv::Mat fast = testing::RenderRegion(200, 160, inside);
    const cv::Mat every = testing::RenderRegion(200, 160, inside, 8, 50, 200, {}, true);
    EXPECT_EQ(DifferingPixels(fast, every), 0) << "angle " << angle << " offset " << offset;
    EXPECT_GT(cv::countNonZero(fast != 50), 0);  // the image is not all dark: the test sees an edge
  }
}

// Nested rectangles seen through strong barrel distortion (k = -0.25 on a 480 × 360 image, as the
// model line detection test's SIMPLE_RADIAL camera): curved edges and corners inside pixels.
TEST(SyntheticImages, DistortedRectanglesEqualSupersamplingEveryPixel) {
  const Eigen::Vector2d principal(240.0, 180.0);
  const double focal = 400.0;
  for (double k : {-0.25, 0.1}) {
    auto at = [&](const Eigen::Vector2d& p) {
      const Eigen::Vector2d u = (p - principal) / focal;
      return Eigen::Vector2d(principal + focal * (1.0 + k * u.squaredNorm()) * u);
    };
    for (const auto& box : {Eigen::Vector4d(60.3, 50.6, 420.2, 310.4), Eigen::Vector4d(200.4, 150.8, 290.1, 210.3)}) {
      auto inside = [&](const Eigen::Vector2d& p) {
        return p.x() > box[0] && p.x() < box[2] && p.y() > box[1] && p.y() < box[3];
      };
      const cv::Mat fast = testing::RenderRegion(480, 360, inside, 8, 0, 255, at);
      const cv::Mat every = testing::RenderRegion(480, 360, inside, 8, 0, 255, at, true);
      EXPECT_EQ(DifferingPixels(fast, every), 0) << "k " << k << " box " << box.transpose();
    }
  }
}

// A region thinner than a pixel that falls between the pixel corners is not seen: the limit the
// header states, shown so that nobody renders such scenes with it unawares.
TEST(SyntheticImages, StripeBetweenPixelCornersIsBelowTheStatedLimit) {
  auto stripe = [](const Eigen::Vector2d& p) { return p.y() > 10.2 && p.y() < 10.8; };
  const cv::Mat fast = testing::RenderRegion(40, 30, stripe);
  const cv::Mat every = testing::RenderRegion(40, 30, stripe, 8, 50, 200, {}, true);
  EXPECT_EQ(cv::countNonZero(fast != 50), 0);
  EXPECT_EQ(cv::countNonZero(every != 50), 40);  // row 10, every column
}

}  // namespace
}  // namespace plucker::opencv
