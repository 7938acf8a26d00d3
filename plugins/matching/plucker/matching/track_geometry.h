#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/geometry/plucker_line.h"
#include "plucker/matching/matching_view.h"
#include "plucker/matching/neighbor_views.h"

namespace plucker {
namespace matching {

// A member of a line track during matching: segment `segment` of view `view` (indices into the views
// and MatchingView::segments).
struct TrackNode {
  int view = 0;
  int segment = 0;
  bool operator<(const TrackNode& other) const {
    return view != other.view ? view < other.view : segment < other.segment;
  }
  bool operator==(const TrackNode& other) const { return view == other.view && segment == other.segment; }
};

// The number of distinct views among sorted members.
int CountTrackViews(const std::vector<TrackNode>& sorted_members);

// The track's 3D line: LINa (plucker/triangulation/line_lina.h) on every member endpoint, one
// observation per view (so that two fragments of one image count as one view); with two views the
// intersection of the two back-projected least-squares planes. False when the track does not
// determine a line (one view, degenerate geometry).
bool TriangulateTrackLine(const std::vector<MatchingView>& views, const std::vector<TrackNode>& sorted_members,
                          PluckerLine* line);

// The largest distance (pixels, pinhole image) of a member endpoint from the projection of `line`.
double MaxTrackResidual(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                        const PluckerLine& line);

// True when at least half of `members` have both endpoints within `distance` of `line`'s projection
// (two tracks that are one line: consolidation's merge, purification's parallel-neighbour test).
bool MostlyOnLine(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                  const PluckerLine& line, double distance);

// The views a track's line is looked for in: its members' views and their neighbours, sorted, each once.
std::vector<int> TrackSearchViews(const std::vector<TrackNode>& members, const NeighborViews& neighbors);

// The 3D extent of the members along `line`: the points of the line nearest the viewing rays of the
// extreme member endpoints. False when no ray fixes an extent (every ray runs along the line).
bool TrackExtent(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members, const PluckerLine& line,
                 Eigen::Vector3d* X1, Eigen::Vector3d* X2);

// Whether X1 → X2, projected into `view` (both in front of it), runs along segment `s`'s x1 → x2.
bool ProjectsAlongSegment(const MatchingView& view, const MatchingSegment& s, const Eigen::Vector3d& X1,
                          const Eigen::Vector3d& X2);

// For segments oriented by their edge's contrast (LineMatchingOptions::use_polarity): swaps X1 and X2
// unless X1 → X2 projects along the members' x1 → x2 (their vote weighted by length), so that the extent
// carries the track's orientation; a member it then does not project along is of the other contrast
// (`plucker_line_bench house --list-impure` marks those).
void OrientTrackExtent(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                       Eigen::Vector3d* X1, Eigen::Vector3d* X2);

}  // namespace matching
}  // namespace plucker
