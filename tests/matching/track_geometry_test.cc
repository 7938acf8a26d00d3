#include "plucker/matching/track_geometry.h"

#include <gtest/gtest.h>

#include "plucker/metrics/line_metrics.h"
#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SegmentIndexOf;
using testing::SimulateDetections;
using testing::Views;

std::vector<TrackNode> Members(const std::vector<MatchingView>& views, const colmap::Line3D& line) {
  std::vector<TrackNode> members;
  for (size_t v = 0; v < views.size(); ++v) {
    for (const colmap::LineTrackElement& e : line.track) {
      const int s = e.image_id == views[v].image_id ? SegmentIndexOf(views[v], e.segment_id) : -1;
      if (s >= 0) members.push_back({static_cast<int>(v), s});
    }
  }
  std::sort(members.begin(), members.end());
  return members;
}

TEST(TrackGeometryTest, ExactTracksGiveTheTrueLineAndExtent) {
  for (const char* camera : {"PINHOLE", "OPENCV"}) {
    const simulation::SimulatedDetections sim = SimulateDetections(Scene("box", 8, 30, camera), CleanDetections());
    const std::vector<MatchingView> views = Views(sim.model);
    int checked = 0;
    for (const auto& [id, line] : sim.lines) {
      const std::vector<TrackNode> members = Members(views, line);
      if (CountTrackViews(members) < 3) continue;
      PluckerLine estimate;
      ASSERT_TRUE(TriangulateTrackLine(views, members, &estimate));
      EXPECT_LT(QuasiRiemannianLineDistance(estimate, line.line), 1e-6) << camera << " line " << id;
      EXPECT_LT(MaxTrackResidual(views, members, estimate), 1e-6);
      Eigen::Vector3d X1, X2;
      ASSERT_TRUE(TrackExtent(views, members, estimate, &X1, &X2));
      // The extent spans the true endpoints (in either order).
      const double direct = (X1 - line.p1).norm() + (X2 - line.p2).norm();
      const double swapped = (X1 - line.p2).norm() + (X2 - line.p1).norm();
      EXPECT_LT(std::min(direct, swapped), 1e-6);
      ++checked;
    }
    EXPECT_GT(checked, 10) << camera;
  }
}

// The simulator draws every segment p1 → p2 as its 3D line runs: the oriented extent runs p1 → p2
// whichever order it came in.
TEST(TrackGeometryTest, OrientedExtentFollowsTheMembers) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("box", 8, 30), CleanDetections());
  const std::vector<MatchingView> views = Views(sim.model);
  int checked = 0;
  for (const auto& [id, line] : sim.lines) {
    const std::vector<TrackNode> members = Members(views, line);
    PluckerLine estimate;
    Eigen::Vector3d X1, X2;
    if (CountTrackViews(members) < 3 || !TriangulateTrackLine(views, members, &estimate) ||
        !TrackExtent(views, members, estimate, &X1, &X2)) {
      continue;
    }
    for (int order = 0; order < 2; ++order) {
      if (order == 1) std::swap(X1, X2);
      Eigen::Vector3d Y1 = X1, Y2 = X2;
      OrientTrackExtent(views, members, &Y1, &Y2);
      EXPECT_GT((Y2 - Y1).dot(line.p2 - line.p1), 0.0) << "line " << id;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(TrackGeometryTest, ResidualIsTheLargestEndpointDistance) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 6, 10), CleanDetections());
  std::vector<MatchingView> views = Views(sim.model);
  const colmap::Line3D& line = sim.lines.begin()->second;
  const std::vector<TrackNode> members = Members(views, line);
  ASSERT_GE(members.size(), 3u);
  // Move one endpoint of one member 2.5 px along the segment's normal: the residual against the true
  // line is 2.5 px.
  MatchingSegment& s = views[members[1].view].segments[members[1].segment];
  s.x2 += 2.5 * s.line.head<2>();
  EXPECT_NEAR(MaxTrackResidual(views, members, line.line), 2.5, 1e-6);
  EXPECT_EQ(CountTrackViews(members), static_cast<int>(members.size()));
  EXPECT_EQ(CountTrackViews({{0, 1}, {0, 2}, {3, 0}}), 2);
  PluckerLine estimate;
  EXPECT_FALSE(TriangulateTrackLine(views, {members[0]}, &estimate));  // one view determines no line
}

}  // namespace
}  // namespace plucker::matching
