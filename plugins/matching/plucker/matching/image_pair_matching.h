#pragma once

// Steps 3–5 of line matching (match_model_lines.h) for one image pair: the unit of work that runs in
// parallel, on threads (MatchModelLines) or on a cluster's workers (plucker/steps/map_lines_tasks.h).
// It reads only the two views and the views that verify their candidates, and writes only its result,
// so that its output is a function of those views and the options alone.
//
// Example:
//   const std::vector<int> support = SupportViews(neighbors, v, w, options.max_support_views);
//   PairMatches pair = MatchImagePair(views, v, w, support, options);
//   // pair.accepted: segment a of views[v] matched with b of views[w], ordered by (a, b)

#include <vector>

#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/line_matching_options.h"
#include "plucker/matching/match_selection.h"
#include "plucker/matching/matching_view.h"
#include "plucker/matching/neighbor_views.h"

namespace plucker {
namespace matching {

struct PairMatches {
  std::vector<LineCandidate> accepted;  // indices a, b into the two views' segments
  CandidateStats candidates;
  SelectionStats selection;
};

// The views that verify the candidates of pair (v, w): the neighbours of v and of w, taken alternately
// by rank (the most co-visible first), without v and w, at most `max_views` (0: all); ascending.
std::vector<int> SupportViews(const NeighborViews& neighbors, int v, int w, int max_views);

// Candidates (epipolar_candidates.h), the best by overlap (max_candidates_per_segment), third-view
// support from views[k] for k in `support` (when use_third_view), selection (match_selection.h).
// `v`, `w` and `support` index `views`; no other view is read.
PairMatches MatchImagePair(const std::vector<MatchingView>& views, int v, int w, const std::vector<int>& support,
                           const LineMatchingOptions& options);

}  // namespace matching
}  // namespace plucker
