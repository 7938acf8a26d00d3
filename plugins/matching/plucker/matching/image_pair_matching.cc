#include "plucker/matching/image_pair_matching.h"

#include <algorithm>
#include <map>

#include "plucker/matching/third_view_support.h"

namespace plucker {
namespace matching {

namespace {

// Keeps the candidates that are among the `k` best by epipolar overlap of their segment in v or of their
// segment in w (ties by order); all when k is 0.
void KeepBestByOverlap(int k, std::vector<LineCandidate>* candidates) {
  if (k <= 0) return;
  std::vector<char> keep(candidates->size(), 0);
  for (const bool by_a : {true, false}) {
    std::map<int, std::vector<int>> groups;
    for (size_t c = 0; c < candidates->size(); ++c)
      groups[by_a ? (*candidates)[c].a : (*candidates)[c].b].push_back(static_cast<int>(c));
    for (auto& [segment, list] : groups) {
      std::stable_sort(list.begin(), list.end(),
                       [&](int x, int y) { return (*candidates)[x].overlap > (*candidates)[y].overlap; });
      for (size_t r = 0; r < list.size() && static_cast<int>(r) < k; ++r) keep[list[r]] = 1;
    }
  }
  size_t out = 0;
  for (size_t c = 0; c < candidates->size(); ++c) {
    if (keep[c]) (*candidates)[out++] = (*candidates)[c];
  }
  candidates->resize(out);
}

}  // namespace

std::vector<int> SupportViews(const NeighborViews& neighbors, int v, int w, int max_views) {
  const std::vector<int>& nv = neighbors.neighbors[v];
  const std::vector<int>& nw = neighbors.neighbors[w];
  std::vector<int> others;
  for (size_t rank = 0; rank < std::max(nv.size(), nw.size()); ++rank) {
    for (const std::vector<int>* list : {&nv, &nw}) {
      if (rank >= list->size()) continue;
      const int k = (*list)[rank];
      if (k == v || k == w || std::find(others.begin(), others.end(), k) != others.end()) continue;
      if (max_views > 0 && static_cast<int>(others.size()) >= max_views) continue;
      others.push_back(k);
    }
  }
  std::sort(others.begin(), others.end());
  return others;
}

PairMatches MatchImagePair(const std::vector<MatchingView>& views, int v, int w, const std::vector<int>& support,
                           const LineMatchingOptions& options) {
  PairMatches result;
  std::vector<LineCandidate> candidates = FindEpipolarCandidates(views[v], views[w], options, &result.candidates);
  KeepBestByOverlap(options.max_candidates_per_segment, &candidates);
  if (options.use_third_view) {
    for (LineCandidate& candidate : candidates) ScoreThirdViewSupport(views, support, options, &candidate);
  }
  for (int c : SelectMatches(views[v], views[w], candidates, options, &result.selection)) {
    result.accepted.push_back(candidates[c]);
  }
  return result;
}

}  // namespace matching
}  // namespace plucker
