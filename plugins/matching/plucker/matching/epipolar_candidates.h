#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/matching/matching_view.h"

namespace plucker {
namespace matching {

// A possible correspondence between segment `a` of one view and segment `b` of another (indices into
// MatchingView::segments), with its two-view 3D segment and, once verified and ranked, its scores.
struct LineCandidate {
  int a = 0;
  int b = 0;
  double overlap = 0.0;          // symmetric epipolar overlap ratio, 0…1
  double plane_angle_deg = 0.0;  // smallest ray–plane angle
  // The two-view 3D segment: on the intersection of the two back-projected planes, spanning the points
  // that all four endpoint rays reach there (world frame).
  Eigen::Vector3d X1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d X2 = Eigen::Vector3d::Zero();
  // Filled by third-view verification and selection.
  double score = 0.0;
  int support_views = 0;
  int descriptor_distance = -1;
};

// Counts per rule, for the report ("why are there no tracks?").
struct CandidateStats {
  long long tested = 0;            // segment pairs whose epipolar bands were compared
  long long rejected_overlap = 0;  // epipolar overlap below min_overlap (or none)
  long long rejected_plane_angle = 0;
  long long rejected_depth = 0;     // 3D segment behind a camera or outside its depth range
  long long rejected_polarity = 0;  // 3D directions of opposite sign (use_polarity)
  long long candidates = 0;         // passed all four
  void Add(const CandidateStats& other);
};

// The candidates between views `v` and `w`, ordered by (a, b):
//  1. epipolar overlap — in w, the epipolar lines of a's endpoints cut b's line in an interval; its
//     intersection over union with b is the overlap in w; the same with roles swapped in v; the
//     smaller of the two must reach min_overlap;
//  2. plane angle — every endpoint ray of a must meet b's back-projected plane (and b's rays a's plane)
//     at no less than min_plane_angle_deg (tested once the intervals overlap at all and before the
//     overlap threshold, so that pairs seen along their line are counted here);
//  3. depth — the four points where the rays meet the other plane lie in front of both cameras and
//     within their depth ranges (require_positive_depth, MatchingView::min_depth / max_depth);
//  4. polarity (use_polarity) — a's x1 → x2 and b's x1 → x2, taken to 3D on the other's plane, point the
//     same way.
std::vector<LineCandidate> FindEpipolarCandidates(const MatchingView& v, const MatchingView& w,
                                                  const LineMatchingOptions& options, CandidateStats* stats);

// Overlap of two intervals over their union (0 when disjoint). Intervals in any order of endpoints.
double IntervalOverlapRatio(double a0, double a1, double b0, double b1);

}  // namespace matching
}  // namespace plucker
