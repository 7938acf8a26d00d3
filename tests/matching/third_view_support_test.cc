#include "plucker/matching/third_view_support.h"

#include <gtest/gtest.h>

#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SegmentIndexOf;
using testing::SimulateDetections;
using testing::Views;

TEST(ThirdViewSupportTest, ClipSegmentToImage) {
  Eigen::Vector2d p(-10.0, 5.0), q(30.0, 5.0);
  ASSERT_TRUE(ClipSegmentToImage(20.0, 10.0, &p, &q));
  EXPECT_TRUE(p.isApprox(Eigen::Vector2d(0.0, 5.0)));
  EXPECT_TRUE(q.isApprox(Eigen::Vector2d(20.0, 5.0)));
  p = {-5.0, -5.0};
  q = {25.0, 25.0};
  ASSERT_TRUE(ClipSegmentToImage(20.0, 10.0, &p, &q));
  EXPECT_TRUE(p.isApprox(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(q.isApprox(Eigen::Vector2d(10.0, 10.0)));
  p = {-5.0, 20.0};
  q = {25.0, 20.0};
  EXPECT_FALSE(ClipSegmentToImage(20.0, 10.0, &p, &q));
  p = {2.0, 3.0};
  q = {4.0, 5.0};
  ASSERT_TRUE(ClipSegmentToImage(20.0, 10.0, &p, &q));  // inside: unchanged
  EXPECT_EQ(p, Eigen::Vector2d(2.0, 3.0));
}

// The true 3D segment of a line, verified in the other views: every other view that holds a segment of
// that line (exact detections) supports it with similarity 1; moved sideways so that it images 6 px away
// in a view (beyond the 3 px tolerance), that view does not support it.
TEST(ThirdViewSupportTest, TrueLinesAreSupportedByEveryViewThatSeesThem) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 8, 30), CleanDetections());
  LineMatchingOptions options;
  const std::vector<MatchingView> views = Views(sim.model, options);
  int checked = 0;
  for (const auto& [id, line] : sim.lines) {
    if (line.track.size() < 4) continue;
    std::vector<int> others;
    int seen_with_long_segment = 0;
    for (size_t k = 0; k < views.size(); ++k) {
      others.push_back(static_cast<int>(k));
      for (const colmap::LineTrackElement& e : line.track) {
        if (e.image_id == views[k].image_id && SegmentIndexOf(views[k], e.segment_id) >= 0) ++seen_with_long_segment;
      }
    }
    LineCandidate candidate;
    candidate.X1 = line.p1;
    candidate.X2 = line.p2;
    ScoreThirdViewSupport(views, others, options, &candidate);
    EXPECT_EQ(candidate.support_views, seen_with_long_segment) << "line " << id;
    EXPECT_NEAR(candidate.score, seen_with_long_segment, 1e-6);

    // Sideways by 4 px at the line's depth in the first view.
    const MatchingView& first = views[0];
    const Eigen::Vector3d direction = (line.p2 - line.p1).normalized();
    const Eigen::Vector3d viewing = (0.5 * (line.p1 + line.p2) - first.center).normalized();
    const Eigen::Vector3d sideways = direction.cross(viewing).normalized();
    const double depth = first.Depth(0.5 * (line.p1 + line.p2));
    LineCandidate moved;
    moved.X1 = line.p1 + 6.0 * depth / first.K(0, 0) * sideways;
    moved.X2 = line.p2 + 6.0 * depth / first.K(0, 0) * sideways;
    ScoreThirdViewSupport(views, {0}, options, &moved);
    EXPECT_EQ(moved.support_views, 0) << "line " << id;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace plucker::matching
