#include "plucker/matching/third_view_support.h"
#include "plucker/base/math_constants.h"

#include <algorithm>
#include <cmath>

namespace plucker {
namespace matching {

namespace {}

bool ClipSegmentToImage(double width, double height, Eigen::Vector2d* p, Eigen::Vector2d* q) {
  auto inside = [&](const Eigen::Vector2d& x) {
    return x.x() >= 0.0 && x.y() >= 0.0 && x.x() <= width && x.y() <= height;
  };
  if (inside(*p) && inside(*q)) return true;
  const Eigen::Vector2d d = *q - *p;
  double t0 = 0.0, t1 = 1.0;
  const double lower[2] = {0.0, 0.0};
  const double upper[2] = {width, height};
  for (int axis = 0; axis < 2; ++axis) {
    if (d(axis) == 0.0) {
      if ((*p)(axis) < lower[axis] || (*p)(axis) > upper[axis]) return false;
      continue;
    }
    double ta = (lower[axis] - (*p)(axis)) / d(axis);
    double tb = (upper[axis] - (*p)(axis)) / d(axis);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d start = *p;
  *p = start + t0 * d;
  *q = start + t1 * d;
  return true;
}

void ScoreThirdViewSupport(const std::vector<MatchingView>& views, const std::vector<int>& others,
                           const LineMatchingOptions& options, LineCandidate* candidate) {
  const double angle_tol = options.support_angle_deg * kDegToRad;
  const double sin_angle_tol = std::sin(angle_tol);
  const double max_distance = options.support_distance_px;
  candidate->score = 0.0;
  candidate->support_views = 0;
  for (int k : others) {
    const MatchingView& view = views[k];
    if (view.segments.empty() || view.Depth(candidate->X1) <= 0.0 || view.Depth(candidate->X2) <= 0.0) continue;
    Eigen::Vector2d u1 = view.Project(candidate->X1);
    Eigen::Vector2d u2 = view.Project(candidate->X2);
    if (!ClipSegmentToImage(view.width, view.height, &u1, &u2)) continue;
    const double length = (u2 - u1).norm();
    if (!(length >= options.min_segment_length_px)) continue;
    const Eigen::Vector2d direction = (u2 - u1) / length;
    const Eigen::Vector2d normal(-direction.y(), direction.x());
    double theta, rho;
    ImageSegmentIndex::LineKey(u1, u2, view.index.center(), &theta, &rho);
    // A segment within max_distance of the line near it, at an angle up to angle_tol, can have an offset
    // from the image centre that differs by up to max_distance + angle_tol·(distance from the centre).
    const double reach = std::max((u1 - view.index.center()).norm(), (u2 - view.index.center()).norm());
    const double rho_tol = max_distance + sin_angle_tol * reach;
    double best = 0.0;
    view.index.Query(theta, rho, angle_tol, rho_tol, [&](int s) {
      const MatchingSegment& c = view.segments[s];
      const double d1 = std::abs(normal.dot(c.x1 - u1));
      const double d2 = std::abs(normal.dot(c.x2 - u1));
      const double d = std::max(d1, d2);
      if (d > max_distance) return;
      const double c0 = (c.x1 - u1).dot(direction);
      const double c1 = (c.x2 - u1).dot(direction);
      const double inside = std::min(std::max(c0, c1), length) - std::max(std::min(c0, c1), 0.0);
      if (inside < options.support_min_overlap * std::min(c.length, length)) return;
      const double similarity = max_distance > 0.0 ? 1.0 - d / max_distance : 1.0;
      best = std::max(best, similarity);
    });
    if (best > 0.0) {
      candidate->score += best;
      ++candidate->support_views;
    }
  }
}

}  // namespace matching
}  // namespace plucker
