#include "plucker/matching/track_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/line_lina.h"

namespace plucker {
namespace matching {

int CountTrackViews(const std::vector<TrackNode>& members) {
  int views = 0;
  for (size_t k = 0; k < members.size(); ++k) views += (k == 0 || members[k].view != members[k - 1].view);
  return views;
}

bool TriangulateTrackLine(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                          PluckerLine* line) {
  std::vector<LineObservation> observations;
  for (size_t k = 0; k < members.size(); ++k) {
    const TrackNode& n = members[k];
    if (k == 0 || n.view != members[k - 1].view) {
      LineObservation observation;
      observation.P = views[n.view].P;
      observation.width = views[n.view].width;
      observation.height = views[n.view].height;
      observations.push_back(observation);
    }
    const MatchingSegment& s = views[n.view].segments[n.segment];
    observations.back().points.push_back(s.x1);
    observations.back().points.push_back(s.x2);
  }
  if (observations.size() < 2) return false;
  const LineTriangulation result = TriangulateLineLina(observations);
  if (!result.ok() || !result.line.IsFinite() || result.line.direction().squaredNorm() < 1e-24) return false;
  *line = result.line;
  return true;
}

double MaxTrackResidual(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                        const PluckerLine& line) {
  double worst = 0.0;
  for (const TrackNode& n : members) {
    const Eigen::Vector3d l = ProjectLine(views[n.view].P, line);
    const MatchingSegment& s = views[n.view].segments[n.segment];
    const double d = std::max(std::abs(l.dot(s.x1.homogeneous())), std::abs(l.dot(s.x2.homogeneous())));
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, d);
  }
  return worst;
}

// True when at least half of `members` have both endpoints within `distance` of `line`'s projection.
bool MostlyOnLine(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                  const PluckerLine& line, double distance) {
  int on = 0;
  for (const TrackNode& n : members) on += MaxTrackResidual(views, {n}, line) <= distance;
  return 2 * on >= static_cast<int>(members.size());
}

bool TrackExtent(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members, const PluckerLine& line,
                 Eigen::Vector3d* X1, Eigen::Vector3d* X2) {
  const Eigen::Vector3d origin = line.PointClosestToOrigin();
  const Eigen::Vector3d direction = line.UnitDirection();
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const TrackNode& n : members) {
    const MatchingView& view = views[n.view];
    const MatchingSegment& s = view.segments[n.segment];
    for (const Eigen::Vector3d* ray_raw : {&s.ray1, &s.ray2}) {
      // The point of the line nearest the ray: minimise |origin + t·direction − center − u·ray| over (t, u).
      const Eigen::Vector3d ray = ray_raw->normalized();
      const double c = direction.dot(ray);
      const double denominator = 1.0 - c * c;
      if (denominator < 1e-12) continue;
      const Eigen::Vector3d w = origin - view.center;
      const double t = (c * w.dot(ray) - w.dot(direction)) / denominator;
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
  }
  if (!(t_min <= t_max)) return false;
  *X1 = origin + t_min * direction;
  *X2 = origin + t_max * direction;
  return X1->allFinite() && X2->allFinite();
}

bool ProjectsAlongSegment(const MatchingView& view, const MatchingSegment& s, const Eigen::Vector3d& X1,
                          const Eigen::Vector3d& X2) {
  return (view.Project(X2) - view.Project(X1)).dot(s.direction) > 0.0;
}

void OrientTrackExtent(const std::vector<MatchingView>& views, const std::vector<TrackNode>& members,
                       Eigen::Vector3d* X1, Eigen::Vector3d* X2) {
  double vote = 0.0;
  for (const TrackNode& n : members) {
    const MatchingView& view = views[n.view];
    if (view.Depth(*X1) <= 0.0 || view.Depth(*X2) <= 0.0) continue;
    const MatchingSegment& s = view.segments[n.segment];
    vote += ProjectsAlongSegment(view, s, *X1, *X2) ? s.length : -s.length;
  }
  if (vote < 0.0) std::swap(*X1, *X2);
}

std::vector<int> TrackSearchViews(const std::vector<TrackNode>& members, const NeighborViews& neighbors) {
  std::vector<int> search;
  for (const TrackNode& n : members) {
    search.push_back(n.view);
    search.insert(search.end(), neighbors.neighbors[n.view].begin(), neighbors.neighbors[n.view].end());
  }
  std::sort(search.begin(), search.end());
  search.erase(std::unique(search.begin(), search.end()), search.end());
  return search;
}

}  // namespace matching
}  // namespace plucker
