#include "plucker/evaluation/line_association.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "plucker/base/math_constants.h"
#include "plucker/evaluation/min_cost_assignment.h"
#include "plucker/evaluation/segment_index.h"
#include "plucker/metrics/line_metrics.h"

namespace plucker {
namespace evaluation {

namespace {

bool IsFinite(const MapLine& line) { return line.line.IsFinite() && line.p1.allFinite() && line.p2.allFinite(); }

}  // namespace

bool AllowedLinePair(const MapLine& reference, const MapLine& estimate, const LineAssociationOptions& options,
                     LinePair* pair) {
  // A cheap cosine test first (most candidates fail it), the exact angle only for those that pass.
  const double cosine = std::abs(reference.line.direction().dot(estimate.line.direction())) /
                        (reference.line.direction().norm() * estimate.line.direction().norm());
  if (!(cosine >= std::cos(options.max_angle_deg * kDegToRad) * (1.0 - 1e-12))) return false;
  const double angle = LineAngle(reference.line, estimate.line);
  if (!(angle <= options.max_angle_deg * kDegToRad)) return false;
  const Eigen::Vector3d span = reference.p2 - reference.p1;
  const double length = span.norm();
  if (!(length > 0.0)) return false;
  const Eigen::Vector3d e = span / length;
  // Along r's segment: s ∈ [0, length]; e's endpoints project to s1, s2.
  const double s1 = (estimate.p1 - reference.p1).dot(e), s2 = (estimate.p2 - reference.p1).dot(e);
  const double lo = std::max(std::min(s1, s2), 0.0), hi = std::min(std::max(s1, s2), length);
  if (!(hi > lo)) return false;
  // The ends of the part of e that projects into [0, length].
  auto point_at = [&](double s) {
    return s1 == s2 ? estimate.p1 : Eigen::Vector3d(estimate.p1 + (estimate.p2 - estimate.p1) * ((s - s1) / (s2 - s1)));
  };
  auto perpendicular = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d w = x - reference.p1;
    return (w - w.dot(e) * e).norm();
  };
  const double distance = std::max(perpendicular(point_at(lo)), perpendicular(point_at(hi)));
  if (!(distance <= options.max_distance)) return false;
  pair->angle_deg = angle * kRadToDeg;
  pair->distance = distance;
  pair->overlap = (hi - lo) / length;
  return true;
}

bool AssociateLines(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                    const LineAssociationOptions& options, LineAssociation* association, std::string* error) {
  if (!(options.max_distance > 0.0) || !std::isfinite(options.max_distance)) {
    *error = "the association's maximum distance must be positive and finite";
    return false;
  }
  if (!(options.max_angle_deg > 0.0 && options.max_angle_deg <= 90.0)) {
    *error = "the association's maximum angle must be in (0, 90] degrees";
    return false;
  }
  if (!(options.cost_scale > 0.0) || !std::isfinite(options.cost_scale) || !options.cost_shift.allFinite()) {
    *error = "the association's cost frame must be a finite similarity";
    return false;
  }
  for (const auto* side : {&reference, &estimate}) {
    for (size_t i = 0; i < side->size(); ++i) {
      if (!IsFinite((*side)[i])) {
        *error = std::string(side == &reference ? "reference" : "estimated") + " line " + std::to_string(i) +
                 " has non-finite coordinates";
        return false;
      }
    }
  }
  LineAssociation result;
  std::vector<SegmentIndex::Segment> segments;
  segments.reserve(reference.size());
  for (const MapLine& r : reference) segments.push_back({r.p1, r.p2});
  const double cell = SegmentIndex::SuggestedCellSize(segments, options.max_distance);
  const SegmentIndex index(std::move(segments), cell);

  std::vector<AssignmentEdge> edges;
  std::vector<LinePair> allowed;
  SegmentIndex::Query query(index);
  for (int j = 0; j < static_cast<int>(estimate.size()); ++j) {
    for (int i : query.Candidates(estimate[j].p1, estimate[j].p2, options.max_distance)) {
      LinePair pair;
      if (!AllowedLinePair(reference[i], estimate[j], options, &pair)) continue;
      pair.reference = i;
      pair.estimate = j;
      pair.cost = QuasiRiemannianLineDistance(TransformLine(reference[i].line, options.cost_scale, options.cost_shift),
                                              TransformLine(estimate[j].line, options.cost_scale, options.cost_shift));
      if (!std::isfinite(pair.cost)) continue;
      edges.push_back({i, j, pair.cost});
      allowed.push_back(pair);
    }
  }
  result.allowed_pairs = allowed.size();
  const std::vector<int> match =
      MinCostMaximumMatching(static_cast<int>(reference.size()), static_cast<int>(estimate.size()), edges);
  // The chosen pairs' details, from the allowed list (sorted by (reference, estimate) for lookup).
  std::sort(allowed.begin(), allowed.end(), [](const LinePair& a, const LinePair& b) {
    return std::tie(a.reference, a.estimate) < std::tie(b.reference, b.estimate);
  });
  std::vector<char> estimate_matched(estimate.size(), 0);
  for (int i = 0; i < static_cast<int>(reference.size()); ++i) {
    if (match[i] < 0) {
      result.unmatched_reference.push_back(i);
      continue;
    }
    const auto it = std::lower_bound(allowed.begin(), allowed.end(), std::make_pair(i, match[i]),
                                     [](const LinePair& a, const std::pair<int, int>& key) {
                                       return std::tie(a.reference, a.estimate) < std::tie(key.first, key.second);
                                     });
    result.pairs.push_back(*it);
    estimate_matched[match[i]] = 1;
  }
  for (int j = 0; j < static_cast<int>(estimate.size()); ++j) {
    if (!estimate_matched[j]) result.unmatched_estimate.push_back(j);
  }
  *association = std::move(result);
  return true;
}

}  // namespace evaluation
}  // namespace plucker
