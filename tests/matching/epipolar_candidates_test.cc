#include "plucker/matching/epipolar_candidates.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SegmentIndexOf;
using testing::SimulateDetections;
using testing::Views;

TEST(EpipolarCandidatesTest, IntervalOverlapRatio) {
  EXPECT_DOUBLE_EQ(IntervalOverlapRatio(0, 10, 0, 10), 1.0);
  EXPECT_DOUBLE_EQ(IntervalOverlapRatio(10, 0, 5, 15), 5.0 / 15.0);  // endpoints in any order
  EXPECT_DOUBLE_EQ(IntervalOverlapRatio(0, 4, 1, 2), 0.25);
  EXPECT_DOUBLE_EQ(IntervalOverlapRatio(0, 1, 2, 3), 0.0);
  EXPECT_DOUBLE_EQ(IntervalOverlapRatio(0, 1, 1, 3), 0.0);  // touching is no overlap
}

// On exact detections every true pair of views v, w is a candidate with overlap 1, and its two-view 3D
// segment is the true one: the line through the true endpoints, spanning them.
TEST(EpipolarCandidatesTest, TruePairsAreCandidatesWithTheTrue3DSegment) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 6, 30), CleanDetections());
  LineMatchingOptions options;
  const std::vector<MatchingView> views = Views(sim.model, options);
  int checked = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t w = v + 1; w < views.size(); ++w) {
      CandidateStats stats;
      const std::vector<LineCandidate> candidates = FindEpipolarCandidates(views[v], views[w], options, &stats);
      EXPECT_EQ(stats.candidates, static_cast<long long>(candidates.size()));
      EXPECT_EQ(stats.tested, static_cast<long long>(views[v].segments.size() * views[w].segments.size()));
      for (const auto& [id, line] : sim.lines) {
        int a = -1, b = -1;
        for (const colmap::LineTrackElement& e : line.track) {
          if (e.image_id == views[v].image_id) a = SegmentIndexOf(views[v], e.segment_id);
          if (e.image_id == views[w].image_id) b = SegmentIndexOf(views[w], e.segment_id);
        }
        if (a < 0 || b < 0) continue;
        const LineCandidate* found = nullptr;
        for (const LineCandidate& c : candidates) {
          if (c.a == a && c.b == b) found = &c;
        }
        // A true pair seen at a grazing angle is rightly not a candidate: the angle between each camera's
        // rays to the true endpoints and the other camera's plane through the true line.
        double min_sin = 1.0;
        for (const auto& [from, to] : {std::make_pair(v, w), std::make_pair(w, v)}) {
          const Eigen::Vector3d normal = (line.p1 - views[to].center).cross(line.p2 - views[to].center).normalized();
          for (const Eigen::Vector3d* X : {&line.p1, &line.p2}) {
            min_sin = std::min(min_sin, std::abs(normal.dot((*X - views[from].center).normalized())));
          }
        }
        if (min_sin < std::sin((options.min_plane_angle_deg + 0.5) * 3.14159265358979 / 180.0)) continue;
        ASSERT_NE(found, nullptr) << "line " << id << " images " << views[v].image_id << ", " << views[w].image_id;
        EXPECT_NEAR(found->overlap, 1.0, 1e-6);
        // Both 3D endpoints on the true line, and the extent is the true one.
        const PluckerLine truth = line.line;
        for (const Eigen::Vector3d* X : {&found->X1, &found->X2}) {
          const Eigen::Vector3d to_line =
              (*X - line.p1) - (*X - line.p1).dot(truth.UnitDirection()) * truth.UnitDirection();
          EXPECT_LT(to_line.norm(), 1e-8);
        }
        EXPECT_NEAR((found->X2 - found->X1).norm(), (line.p2 - line.p1).norm(), 1e-7);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// One true pair between two views, then each rule made to fail on its own.
TEST(EpipolarCandidatesTest, RulesRejectWhatTheyShould) {
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 2, 1), CleanDetections());
  LineMatchingOptions options;
  std::vector<MatchingView> views = Views(sim.model, options);
  ASSERT_EQ(views.size(), 2u);
  ASSERT_EQ(views[0].segments.size(), 1u);
  ASSERT_EQ(views[1].segments.size(), 1u);
  CandidateStats stats;
  EXPECT_EQ(FindEpipolarCandidates(views[0], views[1], options, &stats).size(), 1u);

  // Move view 1's segment along its own line, out of the epipolar band: no overlap.
  MatchingView shifted = views[1];
  MatchingSegment& s = shifted.segments[0];
  const Eigen::Vector2d step = 3.0 * s.length * s.direction;
  s.x1 += step;
  s.x2 += step;
  stats = CandidateStats();
  EXPECT_TRUE(FindEpipolarCandidates(views[0], shifted, options, &stats).empty());
  EXPECT_EQ(stats.rejected_overlap, 1);

  // A plane-angle threshold above the pair's angle rejects it.
  stats = CandidateStats();
  const std::vector<LineCandidate> one = FindEpipolarCandidates(views[0], views[1], options, &stats);
  LineMatchingOptions strict = options;
  strict.min_plane_angle_deg = one.at(0).plane_angle_deg + 0.1;
  stats = CandidateStats();
  EXPECT_TRUE(FindEpipolarCandidates(views[0], views[1], strict, &stats).empty());
  EXPECT_EQ(stats.rejected_plane_angle, 1);

  // A depth range that excludes the line rejects it; without the depth rule it is accepted again.
  MatchingView near_only = views[1];
  near_only.max_depth = 0.5 * near_only.Depth(one[0].X1);
  stats = CandidateStats();
  EXPECT_TRUE(FindEpipolarCandidates(views[0], near_only, options, &stats).empty());
  EXPECT_EQ(stats.rejected_depth, 1);
  LineMatchingOptions no_depth = options;
  no_depth.require_positive_depth = false;
  EXPECT_EQ(FindEpipolarCandidates(views[0], near_only, no_depth, &stats).size(), 1u);

  // The simulator draws every segment p1 → p2 as its 3D line runs. View 1's segment reversed (the darker
  // side on its other side: an edge of the opposite contrast) is rejected by the polarity rule and
  // accepted without it.
  MatchingView reversed = views[1];
  const MatchingSegment original = reversed.segments[0];
  reversed.segments[0] = MakeMatchingSegment(reversed, original.segment_id, original.x2, original.x1);
  LineMatchingOptions polarity = options;
  polarity.use_polarity = true;
  stats = CandidateStats();
  EXPECT_EQ(FindEpipolarCandidates(views[0], views[1], polarity, &stats).size(), 1u);
  stats = CandidateStats();
  EXPECT_TRUE(FindEpipolarCandidates(views[0], reversed, polarity, &stats).empty());
  EXPECT_EQ(stats.rejected_polarity, 1);
  stats = CandidateStats();
  EXPECT_EQ(FindEpipolarCandidates(views[0], reversed, options, &stats).size(), 1u);  // the default: off
  EXPECT_EQ(stats.rejected_polarity, 0);
}

}  // namespace
}  // namespace plucker::matching
