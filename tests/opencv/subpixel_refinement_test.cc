#include "plucker/opencv/subpixel_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "plucker/opencv/lbd_descriptors.h"
#include "support/angles.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

using plucker::testing::kPi;
constexpr int kEdgeWidth = 200, kEdgeHeight = 160;

// Rendered once per edge and shared by the detectors (rendering dominates the test's time).
const cv::Mat& EdgeImage(double angle_deg, int k, bool bright_on_normal_side, double blur_sigma) {
  static std::map<std::tuple<double, int, bool, double>, cv::Mat> cache;
  cv::Mat& image = cache[{angle_deg, k, bright_on_normal_side, blur_sigma}];
  if (image.empty()) {
    image = testing::RenderHalfPlane(kEdgeWidth, kEdgeHeight, angle_deg * kPi / 180.0, k / 8.0, bright_on_normal_side);
    if (blur_sigma > 0.0) cv::GaussianBlur(image, image, cv::Size(0, 0), blur_sigma);
  }
  return image;
}

struct Errors {
  double mean = 0.0;
  double max_abs = 0.0;
  int endpoints = 0;
  int refined = 0;
  int segments = 0;
};

// Detects a step edge rendered at a known sub-pixel position (8 offsets, both polarities), orients
// and (optionally) refines its segments, and measures the endpoints' signed distance to the edge.
Errors MeasureEdge(const LineDetectorInfo& detector, double angle_deg, bool refine, double blur_sigma = 0.0) {
  const double angle = angle_deg * kPi / 180.0;
  const Eigen::Vector2d n(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d centre(kEdgeWidth / 2.0, kEdgeHeight / 2.0);
  Errors errors;
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double offset = k / 8.0;
    for (bool bright_on_normal_side : {true, false}) {
      const cv::Mat& image = EdgeImage(angle_deg, k, bright_on_normal_side, blur_sigma);
      for (ImageSegment s : detector.detect(image)) {
        const Eigen::Vector2d d = (s.p2 - s.p1).normalized();
        if (s.Length() < 30.0 || std::abs(d.dot(n)) > std::sin(2.0 * kPi / 180.0)) continue;
        OrientSegment(image, &s);
        ++errors.segments;
        if (refine) errors.refined += RefineSegmentToSubpixel(image, &s);
        for (const Eigen::Vector2d& p : {s.p1, s.p2}) {
          const double e = n.dot(p - centre) - offset;
          sum += e;
          errors.max_abs = std::max(errors.max_abs, std::abs(e));
          ++errors.endpoints;
        }
      }
    }
  }
  errors.mean = errors.endpoints > 0 ? sum / errors.endpoints : 0.0;
  return errors;
}

// Every detector's segments end up on the edge within 0.1 px at every angle, including the axis-aligned
// ones that EDLines and FLD put on the nearest pixel centre, and FLD's oblique bias.
TEST(SubpixelRefinement, PutsEveryDetectorsSegmentsOnTheEdge) {
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (double angle : {0.0, 1.0, 3.0, 30.0, 47.0, 90.0, 91.0, 120.0, 200.0, 300.0}) {
      SCOPED_TRACE(std::string(detector.name) + " at " + std::to_string(angle) + " deg");
      const Errors refined = MeasureEdge(detector, angle, true);
      ASSERT_GT(refined.segments, 0);
      EXPECT_EQ(refined.refined, refined.segments);
      EXPECT_LT(std::abs(refined.mean), 0.03);
      EXPECT_LT(refined.max_abs, 0.1);
    }
  }
}

// The improvement is real: without refinement the same edges come back up to 0.5 px off (EDLines and
// FLD on the axes).
TEST(SubpixelRefinement, WithoutItAxisAlignedEdgesAreOnPixelCentres) {
  EXPECT_GT(MeasureEdge(*FindLineDetector("edlines"), 0.0, false).max_abs, 0.4);
  EXPECT_GT(MeasureEdge(*FindLineDetector("fld"), 90.0, false).max_abs, 0.4);
  EXPECT_GT(std::abs(MeasureEdge(*FindLineDetector("fld"), 47.0, false).mean), 0.2);
}

TEST(SubpixelRefinement, BlurredEdgesStayUnbiased) {
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (double angle : {0.0, 30.0, 90.0}) {
      SCOPED_TRACE(std::string(detector.name) + " at " + std::to_string(angle) + " deg");
      const Errors refined = MeasureEdge(detector, angle, true, 1.2);
      ASSERT_GT(refined.segments, 0);
      EXPECT_LT(std::abs(refined.mean), 0.05);
      EXPECT_LT(refined.max_abs, 0.15);
    }
  }
}

TEST(SubpixelRefinement, LeavesSegmentsWithoutANearbyEdgeAlone) {
  // Bright where x > 100.25 (a multiple of the renderer's 1/8 px supersampling, so exactly there).
  const cv::Mat image = testing::RenderHalfPlane(kEdgeWidth, kEdgeHeight, 0.0, 0.25);
  // 0.6 px off the edge, oriented (dark on the left walking up): moved onto it.
  ImageSegment near{{100.9, 140.0}, {100.9, 20.0}};
  EXPECT_TRUE(RefineSegmentToSubpixel(image, &near));
  EXPECT_NEAR(near.p1.x(), 100.25, 0.01);
  EXPECT_NEAR(near.p2.x(), 100.25, 0.01);
  EXPECT_NEAR(near.p1.y(), 140.0, 1e-9);  // endpoints projected, not moved along the line
  // 2.5 px off: the edge is more than 1 px away, the segment stays.
  ImageSegment far{{102.8, 140.0}, {102.8, 20.0}};
  const ImageSegment far_before = far;
  EXPECT_FALSE(RefineSegmentToSubpixel(image, &far));
  EXPECT_EQ(far.p1, far_before.p1);
  // The wrong polarity (dark on the right): no edge of that sign, the segment stays.
  ImageSegment reversed{{100.9, 20.0}, {100.9, 140.0}};
  EXPECT_FALSE(RefineSegmentToSubpixel(image, &reversed));
  EXPECT_EQ(reversed.p1, Eigen::Vector2d(100.9, 20.0));
  // A flat image: nothing to refine onto.
  ImageSegment flat{{50.0, 20.0}, {50.0, 140.0}};
  EXPECT_FALSE(RefineSegmentToSubpixel(cv::Mat(kEdgeHeight, kEdgeWidth, CV_8U, cv::Scalar(90)), &flat));
  // Too short for 5 profiles.
  ImageSegment tiny{{100.9, 52.0}, {100.9, 49.0}};
  EXPECT_FALSE(RefineSegmentToSubpixel(image, &tiny));
}

}  // namespace
}  // namespace plucker::opencv
