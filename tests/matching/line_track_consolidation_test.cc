#include "plucker/matching/line_track_consolidation.h"

#include <gtest/gtest.h>

#include <map>

#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::CleanDetections;
using testing::Scene;
using testing::SimulateDetections;
using testing::Views;

// Exact detections of a scene, their true tracks as (view, segment) lists, and the neighbour views.
struct ConsolidationFixture {
  simulation::SimulatedDetections sim;
  std::vector<MatchingView> views;
  NeighborViews neighbors;
  std::map<colmap::line3D_t, std::vector<TrackNode>> truth;

  explicit ConsolidationFixture(const simulation::DetectionSimulationOptions& detection = CleanDetections())
      : sim(SimulateDetections(Scene("planes", 8, 25), detection)), views(Views(sim.model)) {
    neighbors = FindNeighborViews(sim.model, views, LineMatchingOptions());
    for (size_t v = 0; v < views.size(); ++v) {
      for (size_t s = 0; s < views[v].segments.size(); ++s) {
        const auto found = sim.truth.find({views[v].image_id, views[v].segments[s].segment_id});
        if (found != sim.truth.end()) truth[found->second].push_back({static_cast<int>(v), static_cast<int>(s)});
      }
    }
  }
};

// Each true track split in two halves (by view) that pairwise matching failed to join: consolidation
// merges them back, and adds a member that was left out.
TEST(LineTrackConsolidationTest, SplitTracksMergeAndMissingMembersJoin) {
  const ConsolidationFixture f;
  std::vector<std::vector<TrackNode>> tracks;
  std::vector<TrackNode> left_out;
  for (const auto& [id, members] : f.truth) {
    if (members.size() < 7) continue;
    // First half, second half minus its last member.
    tracks.emplace_back(members.begin(), members.begin() + 3);
    tracks.emplace_back(members.begin() + 3, members.end() - 1);
    left_out.push_back(members.back());
  }
  ASSERT_GE(tracks.size(), 8u);
  const size_t halves = tracks.size();
  TrackConsolidationStats stats;
  ConsolidateLineTracks(f.views, f.neighbors, LineMatchingOptions(), &tracks, &stats);
  EXPECT_EQ(stats.merged_duplicates, static_cast<int>(halves / 2));
  EXPECT_EQ(stats.completed, static_cast<int>(left_out.size()));
  EXPECT_EQ(stats.ambiguous_removed, 0);
  ASSERT_EQ(tracks.size(), halves / 2);
  for (const std::vector<TrackNode>& track : tracks) {
    const colmap::line3D_t id =
        f.sim.truth.at({f.views[track[0].view].image_id, f.views[track[0].view].segments[track[0].segment].segment_id});
    EXPECT_EQ(track, f.truth.at(id));
  }
}

// A segment explained by two tracks whose lines differ (they only coincide in its view) is taken out of
// its track: here a wrong member — a segment of line B put in track A — that lies on B's line.
TEST(LineTrackConsolidationTest, SegmentsOnAnotherTracksLineAreRemoved) {
  const ConsolidationFixture f;
  std::vector<std::vector<TrackNode>> tracks;
  for (const auto& [id, members] : f.truth) {
    if (members.size() >= 5) tracks.push_back(members);
  }
  ASSERT_GE(tracks.size(), 2u);
  // B's last member moved into A (consolidation does not re-check A's members; it finds the segment on
  // B's line while A's other members are far from that line).
  std::vector<TrackNode>& a = tracks[0];
  std::vector<TrackNode>& b = tracks[1];
  const TrackNode moved = b.back();
  b.pop_back();
  a.insert(std::upper_bound(a.begin(), a.end(), moved), moved);
  TrackConsolidationStats stats;
  ConsolidateLineTracks(f.views, f.neighbors, LineMatchingOptions(), &tracks, &stats);
  EXPECT_EQ(stats.ambiguous_removed, 1);
  EXPECT_FALSE(std::binary_search(tracks[0].begin(), tracks[0].end(), moved));
  // It is not given back to B either: it was ambiguous.
  EXPECT_FALSE(std::binary_search(tracks[1].begin(), tracks[1].end(), moved));
}

}  // namespace
}  // namespace plucker::matching
