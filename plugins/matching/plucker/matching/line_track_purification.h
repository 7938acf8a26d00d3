#pragma once

#include <vector>

#include "plucker/matching/matching_view.h"
#include "plucker/matching/neighbor_views.h"
#include "plucker/matching/track_geometry.h"

namespace plucker {
namespace matching {

struct TrackPurificationStats {
  int outliers_removed = 0;   // members that the line of the rest of their track misses (leave one view out)
  int outliers_moved = 0;     // ...of which joined the one other track whose line they lie on
  int ambiguous_removed = 0;  // members that a parallel neighbour track's line explains as well
};

// The last pass over the tracks, so that no track mixes two edges (issue 20). Two tests per member,
// each against a line triangulated without it:
//  1. Self-consistency, leave one view out: a member whose view the line of the track's other views
//     (TriangulateTrackLine, at least two of them) misses by more than purity_outlier_px is not an
//     image of that line, however well the line of all members fits it (with two or three wide-baseline
//     views a wrong member pulls the line onto itself) — and when it pulls: the other views' line fits
//     them better by purity_min_pull_px than the line of all members. A true member in a view that
//     the others fix poorly (narrow baselines, the line extrapolated) misses as much but pulls nothing;
//     without this condition the test took such members out of tracks that were pure, and the lines,
//     left with narrower baselines, lost accuracy (steps/line_map_test.cc, simulated map: median angle
//     0.54° → 0.69° at 1.5 px). The worst view goes first, then the line is fitted again, while the
//     track keeps min_track_views + 1 views. When that finds nothing, a far miss leaves: the view whose
//     removal leaves the other views agreeing best (the smallest largest residual of their line) goes
//     if their line misses it by more than purity_far_outlier_px (3 px, twice the gate), without the
//     pull condition and while the track keeps min_track_views views. On the house the wrong members
//     this is for miss the others' line by 3.2–4.1 px and pull nothing (an end view of the turntable, a
//     track of four views). In a track of four views one wrong member bends the line of every three that
//     include it, so the view of the largest miss is often a true member's: taking that dissolved
//     tracks and, below 2.75 px, cost the simulated map accuracy; the best-agreement choice at 3 px
//     leaves it unchanged (docs/line_matching.md, "The far miss"). A removed member that lies on
//     exactly one other track (within max_track_reprojection_px, TracksMayMerge) moves there.
//  2. Parallel neighbours: a member both of whose endpoints lie within purity_separation_px of the
//     projected line (and extent) of another track — a different edge, 3–5 px away in most views, that
//     comes closer in this one — cannot be told from that edge with the model's accuracy: it leaves its
//     track. Tracks that are one line (each mostly on the other's line) are left to the merge step.
// Lines and extents are computed once per test from the tracks as they are, then every decision is
// applied, in a fixed order: the result does not depend on threads.
void PurifyLineTracks(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
                      const LineMatchingOptions& options, std::vector<std::vector<TrackNode>>* tracks,
                      TrackPurificationStats* stats);

}  // namespace matching
}  // namespace plucker
