#pragma once

#include <vector>

#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/matching_view.h"

namespace plucker {
namespace matching {

struct SelectionStats {
  long long rejected_support = 0;     // fewer than min_support_views supporting views
  long long rejected_descriptor = 0;  // LBD distance above max_descriptor_distance
  long long rejected_not_mutual = 0;  // not the best candidate of both its segments
  long long rejected_margin = 0;      // a different line scores too close to it
  long long accepted = 0;
  void Add(const SelectionStats& other);
};

// What candidates are ranked by: the third-view support score (1 without third-view verification),
// times the epipolar overlap (weight_by_overlap), times exp(−descriptor distance / descriptor_scale)
// when descriptors are given.
double MatchStrength(const LineCandidate& candidate, const LineMatchingOptions& options);

// Two segments of one image on the same line: directions within `angle_deg` and every endpoint of each
// within `distance_px` of the other's line.
bool SegmentsCollinear(const MatchingSegment& s, const MatchingSegment& t, double angle_deg, double distance_px);

// From the verified candidates between views v and w (segment a of v, b of w), the accepted matches:
//  1. candidates with fewer than min_support_views supporting views, or (with descriptors) an LBD
//     distance above max_descriptor_distance, are dropped;
//  2. each segment's candidates are ranked by score (the third-view support; the epipolar overlap when
//     use_third_view is off), then overlap, then descriptor distance, then index;
//  3. mutual best: a candidate is kept when it ranks first for a and for b — where a segment collinear
//     with the first (a fragment of the same line, same tolerance as the track builder) counts as first;
//  4. uniqueness: the best-ranked candidate of a (and of b) whose other segment is not collinear with
//     the winner's must score at most (1 − uniqueness_margin) × the winner's score.
// Returns indices into `candidates`, ascending.
std::vector<int> SelectMatches(const MatchingView& v, const MatchingView& w,
                               const std::vector<LineCandidate>& candidates, const LineMatchingOptions& options,
                               SelectionStats* stats);

}  // namespace matching
}  // namespace plucker
