#include "plucker/matching/line_track_purification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "plucker/geometry/projective_camera.h"
#include "plucker/matching/line_track_builder.h"
#include "plucker/matching/third_view_support.h"

namespace plucker {
namespace matching {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The members of `track` in view `view`, and the others.
void SplitByView(const std::vector<TrackNode>& track, int view, std::vector<TrackNode>* in_view,
                 std::vector<TrackNode>* others) {
  in_view->clear();
  others->clear();
  for (const TrackNode& n : track) (n.view == view ? in_view : others)->push_back(n);
}

// How much better the line `without` (fitted to `others`) fits `others` than `all` (fitted to every
// member) does: the difference of their largest residuals. A wrong member bends the line of all
// members away from the other views; a true one in a view the others fix poorly (a turntable's end
// view, where the line of the others extrapolates) misses their line by as much but bends nothing.
double Pull(const std::vector<MatchingView>& views, const std::vector<TrackNode>& others, const PluckerLine& all,
            const PluckerLine& without) {
  return MaxTrackResidual(views, others, all) - MaxTrackResidual(views, others, without);
}

// The members of `in_view` that `line` misses by more than `gate`.
std::vector<TrackNode> OffLine(const std::vector<MatchingView>& views, const std::vector<TrackNode>& in_view,
                               const PluckerLine& line, double gate) {
  std::vector<TrackNode> off;
  for (const TrackNode& n : in_view) {
    if (MaxTrackResidual(views, {n}, line) > gate) off.push_back(n);
  }
  return off;
}

// Test 1 on one track: removes, worst view first, the members that the line of the other views misses
// by more than `options.purity_outlier_px` and that pull the track's line (Pull at least
// purity_min_pull_px), or that it misses by more than purity_far_outlier_px; appends them to `removed`.
void RemoveInconsistentMembers(const std::vector<MatchingView>& views, const LineMatchingOptions& options,
                               std::vector<TrackNode>* track, std::vector<TrackNode>* removed) {
  const double gate = options.purity_outlier_px;
  const double far_gate = options.purity_far_outlier_px > 0.0 ? std::max(gate, options.purity_far_outlier_px)
                                                              : std::numeric_limits<double>::infinity();
  std::vector<TrackNode> in_view, others;
  // Down to min_views + 1 views, not min_views: the refinement's outlier drop (steps/line_map.h) may
  // still take one view, and a track left at the minimum would then be dissolved (measured on the house:
  // three lines of the map lost on COLMAP's cameras, none gained in purity). A far miss leaves down to
  // min_views.
  while (CountTrackViews(*track) > options.min_track_views) {
    const bool ordinary = CountTrackViews(*track) > options.min_track_views + 1;
    PluckerLine all;
    const bool pull_test = options.purity_min_pull_px >= 0.0 && TriangulateTrackLine(views, *track, &all);
    double worst = 0.0, best_rest = std::numeric_limits<double>::infinity();
    std::vector<TrackNode> worst_members, far_members;
    for (size_t k = 0; k < track->size(); ++k) {
      const int view = (*track)[k].view;
      if (k > 0 && (*track)[k - 1].view == view) continue;  // members are sorted: one test per view
      SplitByView(*track, view, &in_view, &others);
      PluckerLine line;
      if (CountTrackViews(others) < 2 || !TriangulateTrackLine(views, others, &line)) continue;
      double miss = 0.0;
      for (const TrackNode& n : in_view) miss = std::max(miss, MaxTrackResidual(views, {n}, line));
      // The far test takes the view whose removal leaves the others agreeing best, if its miss is far: in
      // a track of four views one wrong member bends the line of every three that include it, so that
      // true members miss that line by more than the wrong one misses the true members' line.
      const double rest = MaxTrackResidual(views, others, line);
      if (rest < best_rest) {
        best_rest = rest;
        far_members = miss > far_gate ? OffLine(views, in_view, line, gate) : std::vector<TrackNode>();
      }
      if (!(miss > gate)) continue;
      if (!ordinary || miss <= worst) continue;
      if (pull_test && Pull(views, others, all, line) < options.purity_min_pull_px) continue;
      worst = miss;
      worst_members = OffLine(views, in_view, line, gate);
    }
    if (worst_members.empty()) worst_members = far_members;
    if (worst_members.empty()) return;
    for (const TrackNode& n : worst_members) {
      track->erase(std::lower_bound(track->begin(), track->end(), n));
      removed->push_back(n);
    }
  }
}

// `track` without the members in `gone`.
std::vector<TrackNode> Without(const std::vector<TrackNode>& track, const std::set<TrackNode>& gone) {
  std::vector<TrackNode> rest;
  for (const TrackNode& n : track) {
    if (!gone.count(n)) rest.push_back(n);
  }
  return rest;
}

// A track's line and 3D extent projected into one view.
struct ProjectedTrack {
  int track = 0;
  Eigen::Vector2d u1, direction, normal;
  double length = 0.0;
};

// Per view, the tracks (with at least `min_views` views) whose extent projects into it: their own views
// and the neighbours of those.
std::vector<std::vector<ProjectedTrack>> ProjectTracks(const std::vector<MatchingView>& views,
                                                       const NeighborViews& neighbors,
                                                       const std::vector<std::vector<TrackNode>>& tracks, int min_views,
                                                       std::vector<PluckerLine>* lines, std::vector<bool>* has_line) {
  std::vector<std::vector<ProjectedTrack>> projected(views.size());
  lines->assign(tracks.size(), PluckerLine());
  has_line->assign(tracks.size(), false);
  for (size_t t = 0; t < tracks.size(); ++t) {
    const std::vector<TrackNode>& members = tracks[t];
    Eigen::Vector3d X1, X2;
    if (CountTrackViews(members) < min_views || !TriangulateTrackLine(views, members, &(*lines)[t]) ||
        !TrackExtent(views, members, (*lines)[t], &X1, &X2)) {
      continue;
    }
    (*has_line)[t] = true;
    const std::vector<int> search = TrackSearchViews(members, neighbors);
    for (int k : search) {
      const MatchingView& view = views[k];
      if (view.Depth(X1) <= 0.0 || view.Depth(X2) <= 0.0) continue;
      Eigen::Vector2d u1 = view.Project(X1), u2 = view.Project(X2);
      if (!ClipSegmentToImage(view.width, view.height, &u1, &u2)) continue;
      ProjectedTrack p;
      p.track = static_cast<int>(t);
      p.length = (u2 - u1).norm();
      if (!(p.length > 1.0)) continue;
      p.u1 = u1;
      p.direction = (u2 - u1) / p.length;
      p.normal = Eigen::Vector2d(-p.direction.y(), p.direction.x());
      projected[k].push_back(p);
    }
  }
  return projected;
}

// Whether segment `s` lies along projected track `p`: direction within `angle_rad`, overlapping by half
// the shorter; its larger endpoint distance from p's line in `distance`.
bool AlongProjectedTrack(const MatchingSegment& s, const ProjectedTrack& p, double cos_angle, double* distance) {
  if (std::abs(s.direction.dot(p.direction)) < cos_angle) return false;
  const double c0 = (s.x1 - p.u1).dot(p.direction), c1 = (s.x2 - p.u1).dot(p.direction);
  const double inside = std::min(std::max(c0, c1), p.length) - std::max(std::min(c0, c1), 0.0);
  if (inside < 0.5 * std::min(s.length, p.length)) return false;
  *distance = std::max(std::abs(p.normal.dot(s.x1 - p.u1)), std::abs(p.normal.dot(s.x2 - p.u1)));
  return true;
}

}  // namespace

void PurifyLineTracks(const std::vector<MatchingView>& views, const NeighborViews& neighbors,
                      const LineMatchingOptions& options, std::vector<std::vector<TrackNode>>* tracks,
                      TrackPurificationStats* stats) {
  std::vector<TrackNode> removed;
  if (options.purity_outlier_px > 0.0) {
    for (std::vector<TrackNode>& track : *tracks) {
      RemoveInconsistentMembers(views, options, &track, &removed);
    }
  }
  stats->outliers_removed += static_cast<int>(removed.size());
  if (removed.empty() && options.purity_separation_px <= 0.0) return;

  std::vector<PluckerLine> lines;
  std::vector<bool> has_line;
  const std::vector<std::vector<ProjectedTrack>> projected =
      ProjectTracks(views, neighbors, *tracks, options.min_track_views, &lines, &has_line);
  const double cos_angle = std::cos(options.collinear_angle_deg * kDegToRad);

  // Test 2, decided on the tracks as they are and applied after.
  std::set<TrackNode> ambiguous;
  std::map<std::pair<int, int>, bool> one_line;  // (track, other) → the two are one line
  if (options.purity_separation_px > 0.0) {
    for (size_t t = 0; t < tracks->size(); ++t) {
      for (const TrackNode& n : (*tracks)[t]) {
        const MatchingSegment& s = views[n.view].segments[n.segment];
        for (const ProjectedTrack& p : projected[n.view]) {
          double distance = 0.0;
          if (p.track == static_cast<int>(t) || !AlongProjectedTrack(s, p, cos_angle, &distance) ||
              distance > options.purity_separation_px) {
            continue;
          }
          const std::pair<int, int> key(std::min<int>(t, p.track), std::max<int>(t, p.track));
          auto found = one_line.find(key);
          if (found == one_line.end()) {
            const int a = key.first, b = key.second;
            const bool same = has_line[a] && has_line[b] &&
                              (MostlyOnLine(views, (*tracks)[a], lines[b], options.purity_separation_px) ||
                               MostlyOnLine(views, (*tracks)[b], lines[a], options.purity_separation_px));
            found = one_line.emplace(key, same).first;
          }
          if (found->second) continue;
          // A member leaves only while its track keeps min_track_views views: purification costs no line
          // of the map (a short track's doubtful member is the refinement's outlier drop's to judge).
          if (CountTrackViews(Without(Without((*tracks)[t], ambiguous), {n})) < options.min_track_views) break;
          ambiguous.insert(n);
          break;
        }
      }
    }
  }
  for (std::vector<TrackNode>& track : *tracks) {
    const size_t before = track.size();
    track.erase(std::remove_if(track.begin(), track.end(), [&](const TrackNode& n) { return ambiguous.count(n) > 0; }),
                track.end());
    stats->ambiguous_removed += static_cast<int>(before - track.size());
  }

  // Moves: an outlier of test 1 on exactly one other track's line joins it.
  const double on_line =
      options.max_track_reprojection_px > 0.0 ? options.max_track_reprojection_px : options.collinear_distance_px;
  for (const TrackNode& n : removed) {
    const MatchingSegment& s = views[n.view].segments[n.segment];
    int target = -1, count = 0;
    for (const ProjectedTrack& p : projected[n.view]) {
      double distance = 0.0;
      if (AlongProjectedTrack(s, p, cos_angle, &distance) && distance <= on_line) {
        target = p.track;
        ++count;
      }
    }
    if (count != 1) continue;
    std::vector<TrackNode>& track = (*tracks)[target];
    if (track.empty() || !TracksMayMerge(views, track, {n}, options)) continue;
    track.insert(std::upper_bound(track.begin(), track.end(), n), n);
    ++stats->outliers_moved;
  }
}

}  // namespace matching
}  // namespace plucker
