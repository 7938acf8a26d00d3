#include "plucker/matching/line_track_builder.h"

#include <gtest/gtest.h>

#include <map>

#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SegmentIndexOf;
using testing::SimulateDetections;
using testing::Views;

struct Fixture {
  simulation::SimulatedDetections sim;
  std::vector<MatchingView> views;
  // Per truth line, its members (view, segment).
  std::map<colmap::line3D_t, std::vector<TrackNode>> members;

  Fixture() : sim(SimulateDetections(Scene("planes", 6, 20), CleanDetections())), views(Views(sim.model)) {
    for (size_t v = 0; v < views.size(); ++v) {
      for (size_t s = 0; s < views[v].segments.size(); ++s) {
        members[sim.truth.at({views[v].image_id, views[v].segments[s].segment_id})].push_back(
            {static_cast<int>(v), static_cast<int>(s)});
      }
    }
  }
  // Consecutive members of every true line matched, score 1.
  std::vector<PairwiseLineMatch> TrueChains() const {
    std::vector<PairwiseLineMatch> matches;
    for (const auto& [id, list] : members) {
      for (size_t k = 1; k < list.size(); ++k)
        matches.push_back({list[k - 1].view, list[k - 1].segment, list[k].view, list[k].segment, 1.0});
    }
    return matches;
  }
};

TEST(LineTrackBuilderTest, TrueMatchesGiveTheTrueTracks) {
  const Fixture f;
  TrackBuildStats stats;
  const std::vector<std::vector<TrackNode>> tracks =
      BuildLineTracks(f.views, f.TrueChains(), LineMatchingOptions(), &stats);
  int expected = 0;
  for (const auto& [id, list] : f.members) expected += list.size() >= 2;
  ASSERT_EQ(static_cast<int>(tracks.size()), expected);
  for (const std::vector<TrackNode>& track : tracks) {
    const colmap::line3D_t truth =
        f.sim.truth.at({f.views[track[0].view].image_id, f.views[track[0].view].segments[track[0].segment].segment_id});
    EXPECT_EQ(track, f.members.at(truth));
    EXPECT_TRUE(std::is_sorted(track.begin(), track.end()));
  }
  EXPECT_EQ(stats.refused_reprojection + stats.refused_same_image, 0);
}

// A wrong match joining two lines' tracks is refused — by the same-image check when an image holds both
// lines, else by the reprojection check — and the rest completes. The strongest match goes first, so the wrong one is
// tried after the tracks have formed.
TEST(LineTrackBuilderTest, WrongMergesAreRefused) {
  const Fixture f;
  std::vector<PairwiseLineMatch> matches = f.TrueChains();
  auto first = f.members.begin();
  auto second = std::next(first);
  ASSERT_GE(first->second.size(), 3u);
  ASSERT_GE(second->second.size(), 3u);
  const TrackNode x = first->second[0], y = second->second[1];
  matches.push_back({x.view, x.segment, y.view, y.segment, 0.5});
  TrackBuildStats stats;
  const std::vector<std::vector<TrackNode>> tracks = BuildLineTracks(f.views, matches, LineMatchingOptions(), &stats);
  EXPECT_EQ(stats.refused_reprojection + stats.refused_same_image, 1);
  bool found_first = false;
  for (const auto& track : tracks) found_first |= track == first->second;
  EXPECT_TRUE(found_first);

  // With both checks off the wrong match merges the two lines.
  LineMatchingOptions unchecked;
  unchecked.check_same_image_collinear = false;
  unchecked.max_track_reprojection_px = 0.0;
  stats = TrackBuildStats();
  EXPECT_EQ(BuildLineTracks(f.views, matches, unchecked, &stats).size(), tracks.size() - 1);
  EXPECT_EQ(stats.refused_reprojection + stats.refused_same_image, 0);
}

// Two segments of one image on one line but of opposite orientation (two edges of opposite contrast
// that meet there) may not share a track under the polarity rule; collinear fragments of one
// orientation may.
TEST(LineTrackBuilderTest, OneImageSegmentsOfOppositeOrientationDoNotMerge) {
  const Fixture f;
  std::vector<MatchingView> views = f.views;
  MatchingView& view = views[0];
  const MatchingSegment s = view.segments[0];
  const Eigen::Vector2d middle = 0.5 * (s.x1 + s.x2);
  view.segments.push_back(MakeMatchingSegment(view, 1000, s.x2, middle));  // a fragment, reversed
  view.segments.push_back(MakeMatchingSegment(view, 1001, middle, s.x2));  // a fragment
  const int reversed = static_cast<int>(view.segments.size()) - 2, fragment = reversed + 1;
  LineMatchingOptions options;
  options.use_polarity = true;
  bool refused_same_image = false;
  EXPECT_FALSE(TracksMayMerge(views, {{0, 0}}, {{0, reversed}}, options, &refused_same_image));
  EXPECT_TRUE(refused_same_image);
  EXPECT_TRUE(TracksMayMerge(views, {{0, 0}}, {{0, fragment}}, options, &refused_same_image));
  LineMatchingOptions any_orientation = options;
  any_orientation.use_polarity = false;
  EXPECT_TRUE(TracksMayMerge(views, {{0, 0}}, {{0, reversed}}, any_orientation, &refused_same_image));
}

TEST(LineTrackBuilderTest, NumberTracksDropsShortOnes) {
  const Fixture f;
  TrackBuildStats stats;
  const std::vector<std::vector<TrackNode>> tracks =
      BuildLineTracks(f.views, f.TrueChains(), LineMatchingOptions(), &stats);
  for (int min_views : {2, 3, 5}) {
    LineMatchingOptions options;
    options.min_track_views = min_views;
    const std::vector<std::vector<int>> number = NumberTracks(f.views, tracks, options, &stats);
    int kept = 0, members = 0;
    for (const auto& track : tracks) {
      if (CountTrackViews(track) >= min_views) {
        ++kept;
        members += static_cast<int>(track.size());
      }
    }
    EXPECT_EQ(stats.tracks, kept);
    EXPECT_EQ(stats.segments_in_tracks, members);
    EXPECT_EQ(stats.dropped_short, static_cast<int>(tracks.size()) - kept);
    int numbered = 0;
    for (const auto& per_view : number) {
      for (int t : per_view) {
        EXPECT_LT(t, kept);
        numbered += t >= 0;
      }
    }
    EXPECT_EQ(numbered, members);
  }
}

}  // namespace
}  // namespace plucker::matching
