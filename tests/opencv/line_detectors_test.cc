#include "plucker/opencv/line_detectors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "support/angles.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

using plucker::testing::kPi;

TEST(LineDetectors, RegistryNamesEveryDetector) {
  EXPECT_EQ(LineDetectorNames(), "lsd|fld|edlines");
  ASSERT_NE(FindLineDetector("lsd"), nullptr);
  EXPECT_NE(FindLineDetector(kDefaultLineDetector), nullptr);
  EXPECT_NE(FindLineDetector("fld"), nullptr);
  EXPECT_NE(FindLineDetector("edlines"), nullptr);
  EXPECT_EQ(FindLineDetector("LSD"), nullptr);
  EXPECT_EQ(FindLineDetector("hough"), nullptr);
}

// Signed distances (along the edge normal) of the endpoints of the segments found on a straight step
// edge rendered at a known sub-pixel position, over 8 sub-pixel offsets and both polarities.
struct EdgeErrors {
  double mean = 0.0;
  double max_abs = 0.0;
  int endpoints = 0;
  int images_without_edge = 0;
};

EdgeErrors MeasureEdge(const LineDetectorInfo& detector, double angle_deg) {
  constexpr int kWidth = 200, kHeight = 160;
  const double angle = angle_deg * kPi / 180.0;
  const Eigen::Vector2d n(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d centre(kWidth / 2.0, kHeight / 2.0);
  EdgeErrors errors;
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double offset = k / 8.0;
    for (bool bright_on_normal_side : {true, false}) {
      const cv::Mat image = testing::RenderHalfPlane(kWidth, kHeight, angle, offset, bright_on_normal_side);
      bool found = false;
      for (const ImageSegment& s : detector.detect(image)) {
        // The edge's segments: long, and parallel to it within 2°.
        const Eigen::Vector2d d = (s.p2 - s.p1).normalized();
        if (s.Length() < 30.0 || std::abs(d.dot(n)) > std::sin(2.0 * kPi / 180.0)) continue;
        for (const Eigen::Vector2d& p : {s.p1, s.p2}) {
          const double e = n.dot(p - centre) - offset;
          if (std::abs(e) > 2.0) continue;  // another edge (there is none: a check on the renderer)
          sum += e;
          errors.max_abs = std::max(errors.max_abs, std::abs(e));
          ++errors.endpoints;
          found = true;
        }
      }
      if (!found) ++errors.images_without_edge;
    }
  }
  errors.mean = errors.endpoints > 0 ? sum / errors.endpoints : 0.0;
  return errors;
}

// The pixel convention: a 0.5 px mistake (OpenCV's pixel centres taken for plucker's) shows as a
// mean error of ±0.5 px; LSD's resampling mistake (line_detectors.cc) as 0.125 px. Near-axis edges,
// where every detector is unbiased up to pixel quantisation.
TEST(LineDetectors, EndpointsAreInPluckersPixelConvention) {
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (double angle : {0.0, 3.0, 90.0, 183.0, 270.0}) {
      const EdgeErrors errors = MeasureEdge(detector, angle);
      SCOPED_TRACE(std::string(detector.name) + " at " + std::to_string(angle) + " deg");
      EXPECT_EQ(errors.images_without_edge, 0);
      EXPECT_GT(errors.endpoints, 0);
      EXPECT_LT(std::abs(errors.mean), 0.07) << "max " << errors.max_abs;
    }
  }
}

// Accuracy at every angle, per detector (the numbers in line_detectors.h).
TEST(LineDetectors, EdgeAccuracyPerDetector) {
  const std::map<std::string, std::pair<double, double>> bounds = {
      // (|mean|, max |error|) in pixels
      {"lsd", {0.05, 0.15}},
      {"edlines", {0.07, 0.55}},  // axis-aligned edges come back on the nearest pixel centre
      {"fld", {0.35, 0.55}},      // staircase Canny chains bias oblique edges by 0.2-0.3 px
  };
  for (const LineDetectorInfo& detector : LineDetectors()) {
    for (double angle : {0.0, 3.0, 30.0, 47.0, 90.0, 120.0, 200.0, 300.0}) {
      const EdgeErrors errors = MeasureEdge(detector, angle);
      SCOPED_TRACE(std::string(detector.name) + " at " + std::to_string(angle) + " deg");
      EXPECT_EQ(errors.images_without_edge, 0);
      EXPECT_LT(std::abs(errors.mean), bounds.at(detector.name).first);
      EXPECT_LT(errors.max_abs, bounds.at(detector.name).second);
    }
  }
}

}  // namespace
}  // namespace plucker::opencv
