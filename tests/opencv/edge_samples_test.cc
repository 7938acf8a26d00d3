#include "plucker/opencv/edge_samples.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plucker/opencv/lbd_descriptors.h"
#include "support/angles.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

using plucker::testing::kPi;

// Where along the segment (as a fraction of its length) a point projects.
double FractionAlong(const ImageSegment& s, const Eigen::Vector2d& p) {
  return (p - s.p1).dot(s.p2 - s.p1) / (s.p2 - s.p1).squaredNorm();
}

// On a straight step edge at any angle and sub-pixel offset, every sample is on the edge, strictly
// between the endpoints and in order from p1, and there are as many as asked for.
TEST(EdgeSamples, LieOnAStraightEdgeInOrder) {
  constexpr int kWidth = 200, kHeight = 160;
  for (double angle_deg : {0.0, 7.0, 30.0, 45.0, 60.0, 90.0, 133.0, 250.0}) {
    for (double offset : {0.0, 0.3, 0.62}) {
      SCOPED_TRACE(std::to_string(angle_deg) + " deg, offset " + std::to_string(offset));
      const double angle = angle_deg * kPi / 180.0;
      const Eigen::Vector2d n(std::cos(angle), std::sin(angle)), along(-n.y(), n.x());
      const Eigen::Vector2d on_edge = Eigen::Vector2d(kWidth / 2.0, kHeight / 2.0) + offset * n;
      // 32 × 32 samples per pixel: the edge's position in the image is exact to 1/64 px.
      const cv::Mat image = testing::RenderRegion(
          kWidth, kHeight, [&](const Eigen::Vector2d& p) { return n.dot(p - on_edge) > 0.0; }, 32);
      ImageSegment segment{on_edge - 55.0 * along, on_edge + 55.0 * along};
      OrientSegment(image, &segment);
      const std::vector<Eigen::Vector2d> samples = SampleSegmentEdge(image, segment, 5);
      ASSERT_EQ(samples.size(), 5u);
      double previous = 0.0;
      for (const Eigen::Vector2d& p : samples) {
        EXPECT_LT(std::abs(n.dot(p - on_edge)), 0.03);
        const double t = FractionAlong(segment, p);
        EXPECT_GT(t, previous);
        EXPECT_LT(t, 1.0);
        previous = t;
      }
    }
  }
}

// On a curved edge the samples follow the curve, not the chord the segment is: the parabola
// y = y0 + c (x − xc)² under a segment between two of its points, 2.5 px from the chord at its middle.
TEST(EdgeSamples, FollowACurvedEdgeAwayFromItsChord) {
  constexpr int kWidth = 240, kHeight = 120;
  const double xc = 120.3, y0 = 58.6, c = 1.0 / 4000.0;
  auto curve = [&](double x) { return y0 + c * (x - xc) * (x - xc); };
  const cv::Mat image =
      testing::RenderRegion(kWidth, kHeight, [&](const Eigen::Vector2d& p) { return p.y() > curve(p.x()); });
  ImageSegment segment{{xc - 100.0, curve(xc - 100.0)}, {xc + 100.0, curve(xc + 100.0)}};
  OrientSegment(image, &segment);
  const std::vector<Eigen::Vector2d> samples = SampleSegmentEdge(image, segment, 7);
  ASSERT_EQ(samples.size(), 7u);
  double farthest = 0.0;
  for (const Eigen::Vector2d& p : samples) {
    EXPECT_LT(std::abs(p.y() - curve(p.x())), 0.05) << p.transpose();
    farthest = std::max(farthest, testing::DistanceToLine(p, segment.p1, segment.p2));
  }
  EXPECT_GT(farthest, 2.3);
}

// Where there is no edge, or the edge is farther from the segment than the profiles reach, or only one
// part of the segment has its edge, only the parts with their edge give samples.
TEST(EdgeSamples, NoEdgeNoSample) {
  const cv::Mat flat(100, 100, CV_8U, cv::Scalar(128));
  EXPECT_TRUE(SampleSegmentEdge(flat, {{10.0, 50.0}, {90.0, 50.0}}, 4).empty());
  const cv::Mat image = testing::RenderHalfPlane(100, 100, kPi / 2.0, 0.0);        // bright below y = 50
  EXPECT_TRUE(SampleSegmentEdge(image, {{10.0, 40.0}, {90.0, 40.0}}, 4).empty());  // 10 px off
  EXPECT_TRUE(SampleSegmentEdge(image, {{10.0, 50.0}, {90.0, 50.0}}, 0).empty());
  // The edge only under the left part of the segment: a bright rectangle x < 45, y > 50.
  const cv::Mat half =
      testing::RenderRegion(100, 100, [](const Eigen::Vector2d& p) { return p.x() < 45.0 && p.y() > 50.0; });
  const std::vector<Eigen::Vector2d> samples = SampleSegmentEdge(half, {{10.0, 50.0}, {90.0, 50.0}}, 3);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_NEAR(samples[0].x(), 30.0, 1.0);
  EXPECT_NEAR(samples[0].y(), 50.0, 0.03);
}

}  // namespace
}  // namespace plucker::opencv
