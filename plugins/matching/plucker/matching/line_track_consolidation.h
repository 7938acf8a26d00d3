#pragma once

#include <vector>

#include "plucker/matching/matching_view.h"
#include "plucker/matching/neighbor_views.h"
#include "plucker/matching/track_geometry.h"

namespace plucker {
namespace matching {

struct TrackConsolidationStats {
  int merged_duplicates = 0;  // pairs of tracks found to be one line and merged
  int ambiguous_removed = 0;  // segments taken out of a track because another track's line explains them too
  int completed = 0;          // segments in no track added to the one track whose line they lie on
};

// Second pass over the tracks that pairwise matching built, with each track's line known
// (TriangulateTrackLine). For every track seen in at least min_track_views images, its 3D extent is
// projected into its own views and their neighbours and looked up in each view's ImageSegmentIndex: a
// segment "lies on" the track when both endpoints are within max_track_reprojection_px of the projected
// line, its direction within collinear_angle_deg, and it overlaps the projected extent by at least half
// the shorter of the two.
// Each step has its switch in LineMatchingOptions (merge_duplicate_tracks, remove_ambiguous_segments,
// complete_tracks).
//  1. Duplicates: when a segment of another track lies on a track, the two are merged if TracksMayMerge
//     allows (fragments of one line that pairwise matching left apart). Repeated until nothing merges.
//  2. Ambiguity: a segment of one track that still lies on another track's line, while most of its
//     track's members do not, is explained by two lines (edges that coincide in that view); it is
//     removed from its track.
//  3. Completion: a segment in no track that lies on exactly one track joins it if TracksMayMerge allows.
// Everything runs in a fixed order, so the result does not depend on threads.
void ConsolidateLineTracks(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
                           const LineMatchingOptions& options, std::vector<std::vector<TrackNode>>* tracks,
                           TrackConsolidationStats* stats);

}  // namespace matching
}  // namespace plucker
