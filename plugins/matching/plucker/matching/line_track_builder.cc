#include "plucker/matching/line_track_builder.h"

#include <algorithm>
#include <numeric>

#include "plucker/matching/match_selection.h"

namespace plucker {
namespace matching {

namespace {

class TrackForest {
 public:
  TrackForest(const std::vector<MatchingView>& views, const LineMatchingOptions& options)
      : views_(views), options_(options) {
    offset_.resize(views.size() + 1, 0);
    for (size_t v = 0; v < views.size(); ++v) offset_[v + 1] = offset_[v] + static_cast<int>(views[v].segments.size());
    parent_.resize(offset_.back());
    std::iota(parent_.begin(), parent_.end(), 0);
    members_.resize(offset_.back());
    for (size_t v = 0; v < views.size(); ++v) {
      for (size_t s = 0; s < views[v].segments.size(); ++s)
        members_[offset_[v] + s] = {{static_cast<int>(v), static_cast<int>(s)}};
    }
  }

  int Id(int view, int segment) const { return offset_[view] + segment; }
  int Find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  const std::vector<TrackNode>& Members(int root) const { return members_[root]; }

  // Tries to merge the tracks of x and y; the outcome is counted in `stats`.
  void TryMerge(int x, int y, TrackBuildStats* stats) {
    int rx = Find(x), ry = Find(y);
    if (rx == ry) {
      ++stats->redundant;
      return;
    }
    bool same_image = false;
    if (!TracksMayMerge(views_, members_[rx], members_[ry], options_, &same_image)) {
      ++(same_image ? stats->refused_same_image : stats->refused_reprojection);
      return;
    }
    if (members_[rx].size() < members_[ry].size()) std::swap(rx, ry);
    parent_[ry] = rx;
    std::vector<TrackNode> merged;
    std::merge(members_[rx].begin(), members_[rx].end(), members_[ry].begin(), members_[ry].end(),
               std::back_inserter(merged));
    members_[rx] = std::move(merged);
    members_[ry].clear();
    ++stats->merges;
  }

 private:
  const std::vector<MatchingView>& views_;
  const LineMatchingOptions& options_;
  std::vector<int> offset_;
  std::vector<int> parent_;
  std::vector<std::vector<TrackNode>> members_;  // at each root, sorted
};

}  // namespace

bool TracksMayMerge(const std::vector<MatchingView>& views, const std::vector<TrackNode>& a,
                    const std::vector<TrackNode>& b, const LineMatchingOptions& options, bool* refused_same_image) {
  if (refused_same_image) *refused_same_image = false;
  if (options.check_same_image_collinear) {
    for (const TrackNode& x : a) {
      for (const TrackNode& y : b) {
        if (x.view != y.view) continue;
        const MatchingSegment& s = views[x.view].segments[x.segment];
        const MatchingSegment& t = views[y.view].segments[y.segment];
        if (!SegmentsCollinear(s, t, options.collinear_angle_deg, options.collinear_distance_px) ||
            (options.use_polarity && !(s.direction.dot(t.direction) > 0.0))) {
          if (refused_same_image) *refused_same_image = true;
          return false;
        }
      }
    }
  }
  if (options.max_track_reprojection_px <= 0.0) return true;
  std::vector<TrackNode> merged;
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(merged));
  if (CountTrackViews(merged) < 3) return true;  // two images: the planes' intersection fits both exactly
  PluckerLine line;
  return TriangulateTrackLine(views, merged, &line) &&
         MaxTrackResidual(views, merged, line) <= options.max_track_reprojection_px;
}

std::vector<std::vector<TrackNode>> BuildLineTracks(const std::vector<MatchingView>& views,
                                                    std::vector<PairwiseLineMatch> matches,
                                                    const LineMatchingOptions& options, TrackBuildStats* stats) {
  std::sort(matches.begin(), matches.end(), [](const PairwiseLineMatch& x, const PairwiseLineMatch& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.v != y.v) return x.v < y.v;
    if (x.a != y.a) return x.a < y.a;
    if (x.w != y.w) return x.w < y.w;
    return x.b < y.b;
  });
  TrackForest forest(views, options);
  for (const PairwiseLineMatch& m : matches) forest.TryMerge(forest.Id(m.v, m.a), forest.Id(m.w, m.b), stats);

  std::vector<std::vector<TrackNode>> tracks;
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t s = 0; s < views[v].segments.size(); ++s) {
      const int id = forest.Id(static_cast<int>(v), static_cast<int>(s));
      const int root = forest.Find(id);
      // A track is listed once, at its first member (members are sorted, ids follow (view, segment)).
      const std::vector<TrackNode>& members = forest.Members(root);
      if (members.size() >= 2 && forest.Id(members.front().view, members.front().segment) == id)
        tracks.push_back(members);
    }
  }
  return tracks;
}

std::vector<std::vector<int>> NumberTracks(const std::vector<MatchingView>& views,
                                           const std::vector<std::vector<TrackNode>>& tracks,
                                           const LineMatchingOptions& options, TrackBuildStats* stats) {
  std::vector<std::vector<int>> number(views.size());
  for (size_t v = 0; v < views.size(); ++v) number[v].assign(views[v].segments.size(), -1);
  stats->tracks = 0;
  stats->dropped_short = 0;
  stats->segments_in_tracks = 0;
  for (const std::vector<TrackNode>& members : tracks) {
    if (members.size() < 2) continue;
    if (CountTrackViews(members) < options.min_track_views) {
      ++stats->dropped_short;
      continue;
    }
    for (const TrackNode& n : members) number[n.view][n.segment] = stats->tracks;
    stats->segments_in_tracks += static_cast<int>(members.size());
    ++stats->tracks;
  }
  return number;
}

}  // namespace matching
}  // namespace plucker
