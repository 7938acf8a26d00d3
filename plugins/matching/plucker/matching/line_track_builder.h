#pragma once

#include <vector>

#include "plucker/matching/matching_view.h"
#include "plucker/matching/track_geometry.h"

namespace plucker {
namespace matching {

// An accepted pairwise match between segment `a` of view `v` and segment `b` of view `w` (indices into
// the views and their segments), with the score it was ranked by.
struct PairwiseLineMatch {
  int v = 0;
  int a = 0;
  int w = 0;
  int b = 0;
  double score = 0.0;
};

struct TrackBuildStats {
  int merges = 0;                // accepted matches that joined two tracks
  int redundant = 0;             // both segments were already in one track
  int refused_same_image = 0;    // would have put two non-collinear segments of one image together
  int refused_reprojection = 0;  // the merged track's line missed a member by more than the threshold
  int tracks = 0;                // kept (≥ min_track_views images)
  int dropped_short = 0;         // tracks seen in too few images
  int segments_in_tracks = 0;
};

// Tracks from pairwise matches by union–find, strongest matches first (score, then indices). A merge of
// two tracks is refused when
//  - some image would hold two segments of the merged track that are not collinear (check_same_image_
//    collinear; same tolerance as SegmentsCollinear), or
//  - the merged track spans three or more images and its line (TriangulateTrackLine) reprojects a member
//    endpoint farther than max_track_reprojection_px.
// Returns the tracks with at least two members, members sorted, tracks in the order of their first
// member.
std::vector<std::vector<TrackNode>> BuildLineTracks(const std::vector<MatchingView>& views,
                                                    std::vector<PairwiseLineMatch> matches,
                                                    const LineMatchingOptions& options, TrackBuildStats* stats);

// True when the union of two sorted member lists passes the merge checks above.
bool TracksMayMerge(const std::vector<MatchingView>& views, const std::vector<TrackNode>& a,
                    const std::vector<TrackNode>& b, const LineMatchingOptions& options,
                    bool* refused_same_image = nullptr);

// Drops the tracks seen in fewer than min_track_views images and numbers the rest 0, 1, … in order;
// returns per view and segment the track number or −1.
std::vector<std::vector<int>> NumberTracks(const std::vector<MatchingView>& views,
                                           const std::vector<std::vector<TrackNode>>& tracks,
                                           const LineMatchingOptions& options, TrackBuildStats* stats);

}  // namespace matching
}  // namespace plucker
