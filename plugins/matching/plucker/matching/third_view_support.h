#pragma once

#include <vector>

#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/matching_view.h"

namespace plucker {
namespace matching {

// Third-view verification: a candidate's two-view 3D segment, projected into another view that sees it,
// should land on a segment detected there. For each view in `others` (indices into `views`) where the
// projected segment is in front of the camera and at least min_segment_length_px of it lies inside the
// image, the best segment found through that view's ImageSegmentIndex within support_angle_deg of the
// projected line, with both endpoints within support_distance_px of it and overlapping the projected
// segment by support_min_overlap of the shorter one, scores 1 − (its larger endpoint distance) /
// support_distance_px. The candidate's score is the sum over views (each view counts once) and
// support_views the number of views that contributed. Cost: per view a projection and a few index bins.
void ScoreThirdViewSupport(const std::vector<MatchingView>& views, const std::vector<int>& others,
                           const LineMatchingOptions& options, LineCandidate* candidate);

// The part of the segment p–q inside the rectangle [0, width] × [0, height] (Liang–Barsky). False when
// nothing is inside.
bool ClipSegmentToImage(double width, double height, Eigen::Vector2d* p, Eigen::Vector2d* q);

}  // namespace matching
}  // namespace plucker
