#include "plucker/matching/line_track_consolidation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "plucker/base/math_constants.h"
#include "plucker/matching/line_track_builder.h"
#include "plucker/matching/third_view_support.h"

namespace plucker {
namespace matching {

namespace {

struct Hit {
  int track;
  TrackNode node;
};

// The segments of the views near a track that lie on its line (see the header), other than its own.
void FindHits(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
              const LineMatchingOptions& options, int t, const std::vector<TrackNode>& members,
              std::vector<Hit>* hits) {
  PluckerLine line;
  Eigen::Vector3d X1, X2;
  if (CountTrackViews(members) < options.min_track_views || !TriangulateTrackLine(views, members, &line) ||
      !TrackExtent(views, members, line, &X1, &X2)) {
    return;
  }
  const std::vector<int> search = TrackSearchViews(members, neighbors);
  const double distance =
      options.max_track_reprojection_px > 0.0 ? options.max_track_reprojection_px : options.collinear_distance_px;
  const double angle_tol = options.collinear_angle_deg * kDegToRad;
  for (int k : search) {
    const MatchingView& view = views[k];
    if (view.Depth(X1) <= 0.0 || view.Depth(X2) <= 0.0) continue;
    Eigen::Vector2d u1 = view.Project(X1), u2 = view.Project(X2);
    if (!ClipSegmentToImage(view.width, view.height, &u1, &u2)) continue;
    const double length = (u2 - u1).norm();
    if (!(length > 1.0)) continue;
    const Eigen::Vector2d direction = (u2 - u1) / length;
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    double theta, rho;
    ImageSegmentIndex::LineKey(u1, u2, view.index.center(), &theta, &rho);
    const double reach = std::max((u1 - view.index.center()).norm(), (u2 - view.index.center()).norm());
    view.index.Query(theta, rho, angle_tol, distance + std::sin(angle_tol) * reach, [&](int s) {
      const MatchingSegment& c = view.segments[s];
      if (std::max(std::abs(normal.dot(c.x1 - u1)), std::abs(normal.dot(c.x2 - u1))) > distance) return;
      const double c0 = (c.x1 - u1).dot(direction), c1 = (c.x2 - u1).dot(direction);
      const double inside = std::min(std::max(c0, c1), length) - std::max(std::min(c0, c1), 0.0);
      if (inside < 0.5 * std::min(c.length, length)) return;
      const TrackNode node{k, s};
      if (!std::binary_search(members.begin(), members.end(), node)) hits->push_back({t, node});
    });
  }
}

std::vector<Hit> AllHits(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
                         const LineMatchingOptions& options, const std::vector<std::vector<TrackNode>>& tracks) {
  std::vector<Hit> hits;
  for (size_t t = 0; t < tracks.size(); ++t) FindHits(views, neighbors, options, static_cast<int>(t), tracks[t], &hits);
  return hits;
}

// owner[v][s] = track index or −1.
std::vector<std::vector<int>> Owners(const std::vector<MatchingView>& views,
                                     const std::vector<std::vector<TrackNode>>& tracks) {
  std::vector<std::vector<int>> owner(views.size());
  for (size_t v = 0; v < views.size(); ++v) owner[v].assign(views[v].segments.size(), -1);
  for (size_t t = 0; t < tracks.size(); ++t) {
    for (const TrackNode& n : tracks[t]) owner[n.view][n.segment] = static_cast<int>(t);
  }
  return owner;
}

// Merges tracks whose lines coincide; true if anything merged.
bool MergeDuplicates(const std::vector<MatchingView>& views, const LineMatchingOptions& options,
                     const std::vector<Hit>& hits, std::vector<std::vector<TrackNode>>* tracks,
                     TrackConsolidationStats* stats) {
  const std::vector<std::vector<int>> owner = Owners(views, *tracks);
  std::set<std::pair<int, int>> pairs;
  for (const Hit& hit : hits) {
    const int other = owner[hit.node.view][hit.node.segment];
    if (other >= 0 && other != hit.track) pairs.insert({std::min(hit.track, other), std::max(hit.track, other)});
  }
  std::vector<int> parent(tracks->size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  bool merged_any = false;
  for (const auto& [a, b] : pairs) {
    const int ra = find(a), rb = find(b);
    if (ra == rb || !TracksMayMerge(views, (*tracks)[ra], (*tracks)[rb], options)) continue;
    std::vector<TrackNode> merged;
    std::merge((*tracks)[ra].begin(), (*tracks)[ra].end(), (*tracks)[rb].begin(), (*tracks)[rb].end(),
               std::back_inserter(merged));
    const int keep = std::min(ra, rb), gone = std::max(ra, rb);
    (*tracks)[keep] = std::move(merged);
    (*tracks)[gone].clear();
    parent[gone] = keep;
    ++stats->merged_duplicates;
    merged_any = true;
  }
  tracks->erase(
      std::remove_if(tracks->begin(), tracks->end(), [](const std::vector<TrackNode>& t) { return t.empty(); }),
      tracks->end());
  return merged_any;
}

}  // namespace

void ConsolidateLineTracks(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
                           const LineMatchingOptions& options, std::vector<std::vector<TrackNode>>* tracks,
                           TrackConsolidationStats* stats) {
  constexpr int kMaxRounds = 4;
  if (!options.merge_duplicate_tracks && !options.remove_ambiguous_segments && !options.complete_tracks) return;
  std::vector<Hit> hits = AllHits(views, neighbors, options, *tracks);
  for (int round = 0;
       options.merge_duplicate_tracks && round < kMaxRounds && MergeDuplicates(views, options, hits, tracks, stats);
       ++round) {
    hits = AllHits(views, neighbors, options, *tracks);
  }

  // Ambiguity: a member of one track on another track's line, where the two tracks are different lines
  // (most of its track's members are off that line: the lines only coincide in some views). Tracks
  // that are one line but did not merge (an outlier member) are left alone.
  std::vector<std::vector<int>> owner = Owners(views, *tracks);
  std::vector<PluckerLine> lines(tracks->size());
  std::vector<bool> has_line(tracks->size());
  for (size_t t = 0; t < tracks->size(); ++t) has_line[t] = TriangulateTrackLine(views, (*tracks)[t], &lines[t]);
  const double distance =
      options.max_track_reprojection_px > 0.0 ? options.max_track_reprojection_px : options.collinear_distance_px;
  std::set<TrackNode> ambiguous;
  std::map<TrackNode, std::set<int>> free_hits;
  for (const Hit& hit : hits) {
    const int other = owner[hit.node.view][hit.node.segment];
    if (other < 0) {
      free_hits[hit.node].insert(hit.track);
    } else if (options.remove_ambiguous_segments && other != hit.track && has_line[hit.track] &&
               !MostlyOnLine(views, (*tracks)[other], lines[hit.track], distance)) {
      ambiguous.insert(hit.node);
    }
  }
  for (std::vector<TrackNode>& track : *tracks) {
    const size_t before = track.size();
    track.erase(std::remove_if(track.begin(), track.end(), [&](const TrackNode& n) { return ambiguous.count(n) > 0; }),
                track.end());
    stats->ambiguous_removed += static_cast<int>(before - track.size());
  }

  // Completion: free segments on exactly one track's line.
  for (const auto& [node, on_tracks] : free_hits) {
    if (!options.complete_tracks) break;
    if (on_tracks.size() != 1) continue;
    std::vector<TrackNode>& track = (*tracks)[*on_tracks.begin()];
    if (track.empty() || !TracksMayMerge(views, track, {node}, options)) continue;
    track.insert(std::upper_bound(track.begin(), track.end(), node), node);
    ++stats->completed;
  }
}

}  // namespace matching
}  // namespace plucker
