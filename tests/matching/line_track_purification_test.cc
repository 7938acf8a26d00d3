#include "plucker/matching/line_track_purification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SimulateDetections;
using testing::Views;

// Exact detections of a scene and their true tracks as (view, segment) lists.
struct PurificationFixture {
  simulation::SimulatedDetections sim;
  std::vector<MatchingView> views;
  NeighborViews neighbors;
  std::map<colmap::line3D_t, std::vector<TrackNode>> truth;

  PurificationFixture() : sim(SimulateDetections(Scene("planes", 8, 25), CleanDetections())), views(Views(sim.model)) {
    neighbors = FindNeighborViews(sim.model, views, LineMatchingOptions());
    for (size_t v = 0; v < views.size(); ++v) {
      for (size_t s = 0; s < views[v].segments.size(); ++s) {
        const auto found = sim.truth.find({views[v].image_id, views[v].segments[s].segment_id});
        if (found != sim.truth.end()) truth[found->second].push_back({static_cast<int>(v), static_cast<int>(s)});
      }
    }
  }
  std::vector<std::vector<TrackNode>> TrueTracks(size_t min_members) const {
    std::vector<std::vector<TrackNode>> tracks;
    for (const auto& [id, members] : truth) {
      if (members.size() >= min_members) tracks.push_back(members);
    }
    return tracks;
  }
};

TEST(LineTrackPurificationTest, TrueTracksAreLeftAlone) {
  const PurificationFixture f;
  std::vector<std::vector<TrackNode>> tracks = f.TrueTracks(3);
  ASSERT_GE(tracks.size(), 10u);
  const std::vector<std::vector<TrackNode>> before = tracks;
  TrackPurificationStats stats;
  PurifyLineTracks(f.views, f.neighbors, LineMatchingOptions(), &tracks, &stats);
  EXPECT_EQ(tracks, before);
  EXPECT_EQ(stats.outliers_removed, 0);
  EXPECT_EQ(stats.ambiguous_removed, 0);
}

// A segment of line B put into track A in place of A's member of that view: the line of A's other views
// misses it by far more than the gate, so it leaves A, and since it lies on B's line alone it goes back
// to B.
TEST(LineTrackPurificationTest, AWrongMemberLeavesAndMovesToTheTrackItLiesOn) {
  const PurificationFixture f;
  std::vector<std::vector<TrackNode>> tracks = f.TrueTracks(6);
  ASSERT_GE(tracks.size(), 2u);
  std::vector<TrackNode>& a = tracks[0];
  std::vector<TrackNode>& b = tracks[1];
  const TrackNode wrong = b[b.size() / 2];
  const colmap::Line3D& line_a = f.sim.lines.at(
      f.sim.truth.at({f.views[a[0].view].image_id, f.views[a[0].view].segments[a[0].segment].segment_id}));
  a.erase(std::remove_if(a.begin(), a.end(), [&](const TrackNode& n) { return n.view == wrong.view; }), a.end());
  ASSERT_GE(CountTrackViews(a), LineMatchingOptions().min_track_views + 2);
  std::vector<std::vector<TrackNode>> expected = tracks;  // A without that view, B whole
  b.erase(std::find(b.begin(), b.end(), wrong));
  a.insert(std::upper_bound(a.begin(), a.end(), wrong), wrong);
  // Independently: A's true line (the simulation's) misses the wrong member by more than the gate.
  ASSERT_GT(MaxTrackResidual(f.views, {wrong}, line_a.line), LineMatchingOptions().purity_outlier_px);
  const std::vector<std::vector<TrackNode>> mixed = tracks;

  TrackPurificationStats stats;
  PurifyLineTracks(f.views, f.neighbors, LineMatchingOptions(), &tracks, &stats);
  EXPECT_EQ(stats.outliers_removed, 1);
  EXPECT_EQ(stats.outliers_moved, 1);
  EXPECT_EQ(tracks, expected);

  // With the leave-one-out test off, the parallel-neighbour test still takes it out of A (it lies on B's
  // line) but moves nothing; with both off, it stays.
  LineMatchingOptions off;
  off.purity_outlier_px = 0.0;
  std::vector<std::vector<TrackNode>> only_neighbours = mixed;
  TrackPurificationStats neighbours;
  PurifyLineTracks(f.views, f.neighbors, off, &only_neighbours, &neighbours);
  EXPECT_EQ(neighbours.outliers_removed, 0);
  EXPECT_EQ(neighbours.ambiguous_removed, 1);
  EXPECT_EQ(only_neighbours[0], expected[0]);
  EXPECT_EQ(only_neighbours[1], mixed[1]);
  off.purity_separation_px = 0.0;
  std::vector<std::vector<TrackNode>> kept = mixed;
  TrackPurificationStats none;
  PurifyLineTracks(f.views, f.neighbors, off, &kept, &none);
  EXPECT_EQ(none.outliers_removed + none.ambiguous_removed, 0);
  EXPECT_EQ(kept, mixed);
}

// The far-miss test: in a track of min_track_views + 1 views, where the ordinary test does not act, a
// segment of line B in place of A's member of one view leaves (and goes back to B); a true member moved
// across itself by less than purity_far_outlier_px stays. The parallel-neighbour test is off, so that
// only the leave-one-out test acts.
TEST(LineTrackPurificationTest, AFarMissLeavesATrackOfFewViews) {
  const PurificationFixture f;
  std::vector<std::vector<TrackNode>> tracks = f.TrueTracks(6);
  ASSERT_GE(tracks.size(), 2u);
  LineMatchingOptions options;
  options.purity_separation_px = 0.0;
  const int min_views = options.min_track_views;
  std::vector<TrackNode>& a = tracks[0];
  std::vector<TrackNode>& b = tracks[1];
  const colmap::Line3D& line_a = f.sim.lines.at(
      f.sim.truth.at({f.views[a[0].view].image_id, f.views[a[0].view].segments[a[0].segment].segment_id}));
  // A wrong member from a view that both tracks see; A keeps that view and min_views others.
  TrackNode wrong{-1, -1};
  for (const TrackNode& n : b) {
    if (std::any_of(a.begin(), a.end(), [&](const TrackNode& m) { return m.view == n.view; })) wrong = n;
  }
  ASSERT_GE(wrong.view, 0);
  std::vector<TrackNode> kept;
  int other_views = 0;
  for (const TrackNode& n : a) {
    if (n.view != wrong.view && other_views < min_views) {
      kept.push_back(n);
      ++other_views;
    }
  }
  ASSERT_EQ(other_views, min_views);
  a = kept;
  const std::vector<std::vector<TrackNode>> expected = tracks;  // A of min_views views, B whole
  b.erase(std::find(b.begin(), b.end(), wrong));
  a.insert(std::upper_bound(a.begin(), a.end(), wrong), wrong);
  ASSERT_EQ(CountTrackViews(a), min_views + 1);
  // Independently: A's true line (the simulation's) misses the wrong member by more than the far gate.
  ASSERT_GT(MaxTrackResidual(f.views, {wrong}, line_a.line), options.purity_far_outlier_px);
  const std::vector<std::vector<TrackNode>> mixed = tracks;

  std::vector<std::vector<TrackNode>> purified = mixed;
  TrackPurificationStats stats;
  PurifyLineTracks(f.views, f.neighbors, options, &purified, &stats);
  EXPECT_EQ(stats.outliers_removed, 1);
  EXPECT_EQ(stats.outliers_moved, 1);
  EXPECT_EQ(purified, expected);

  // Without the far-miss test the ordinary one leaves a track of min_views + 1 views alone.
  LineMatchingOptions no_far = options;
  no_far.purity_far_outlier_px = 0.0;
  std::vector<std::vector<TrackNode>> left = mixed;
  TrackPurificationStats none;
  PurifyLineTracks(f.views, f.neighbors, no_far, &left, &none);
  EXPECT_EQ(none.outliers_removed, 0);
  EXPECT_EQ(left, mixed);
}

TEST(LineTrackPurificationTest, AMissBetweenTheGatesStaysInATrackOfFewViews) {
  PurificationFixture f;
  std::vector<std::vector<TrackNode>> tracks = f.TrueTracks(6);
  ASSERT_FALSE(tracks.empty());
  LineMatchingOptions options;
  options.purity_separation_px = 0.0;
  std::vector<TrackNode> a(tracks[0].begin(), tracks[0].begin() + options.min_track_views + 1);
  ASSERT_EQ(CountTrackViews(a), options.min_track_views + 1);
  // One member moved 2 px across itself: between purity_outlier_px (1.5) and purity_far_outlier_px (3).
  const TrackNode moved = a.back();
  MatchingSegment& s = f.views[moved.view].segments[moved.segment];
  const Eigen::Vector2d shift = 2.0 * Eigen::Vector2d(-s.direction.y(), s.direction.x());
  s.x1 += shift;
  s.x2 += shift;
  s.line = s.x1.homogeneous().cross(s.x2.homogeneous());
  s.line /= s.line.head<2>().norm();
  ASSERT_GT(2.0, options.purity_outlier_px);
  ASSERT_LT(2.0, options.purity_far_outlier_px);
  std::vector<std::vector<TrackNode>> purified{a};
  TrackPurificationStats stats;
  PurifyLineTracks(f.views, f.neighbors, options, &purified, &stats);
  EXPECT_EQ(stats.outliers_removed, 0);
  EXPECT_EQ(purified[0], a);
}

// A parallel twin: in one view a new segment 1 px beside a member of track B, put into track A. With the
// leave-one-out test off, the parallel-neighbour test takes it out (B's line explains it as well), and
// leaves every true member where it is.
TEST(LineTrackPurificationTest, AMemberOnAParallelTracksLineLeaves) {
  PurificationFixture f;
  std::vector<std::vector<TrackNode>> tracks = f.TrueTracks(6);
  ASSERT_GE(tracks.size(), 2u);
  const TrackNode beside = tracks[1][1];
  MatchingView& view = f.views[beside.view];
  MatchingSegment twin = view.segments[beside.segment];
  const Eigen::Vector2d normal(-twin.direction.y(), twin.direction.x());
  twin.segment_id = 100000;
  twin.x1 += normal;
  twin.x2 += normal;
  twin.line = twin.x1.homogeneous().cross(twin.x2.homogeneous());
  twin.line /= twin.line.head<2>().norm();
  view.segments.push_back(twin);
  const TrackNode added{beside.view, static_cast<int>(view.segments.size()) - 1};
  std::vector<std::vector<TrackNode>> expected = tracks;
  std::vector<TrackNode>& a = tracks[0];
  a.erase(std::remove_if(a.begin(), a.end(), [&](const TrackNode& n) { return n.view == added.view; }), a.end());
  expected[0] = a;
  a.insert(std::upper_bound(a.begin(), a.end(), added), added);
  ASSERT_GE(CountTrackViews(a), LineMatchingOptions().min_track_views + 1);

  LineMatchingOptions options;
  options.purity_outlier_px = 0.0;
  TrackPurificationStats stats;
  PurifyLineTracks(f.views, f.neighbors, options, &tracks, &stats);
  EXPECT_EQ(stats.ambiguous_removed, 1);
  EXPECT_EQ(tracks, expected);
}

}  // namespace
}  // namespace plucker::matching
