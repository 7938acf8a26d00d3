#include "plucker/opencv/edge_samples.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "plucker/base/upper_median.h"
#include "plucker/opencv/edge_profile.h"

namespace plucker::opencv {
namespace {

// A crossing this far from its part's median offset (or from the fitted quadratic) is dropped.
constexpr double kInlierPx = 0.5;
constexpr double kMaxOffsetPx = 3.0;  // a part whose median offset is larger holds another edge
constexpr int kMinCrossings = 3;

// offset(t) = c0 + c1 t + c2 t² through the (t, offset) pairs whose `keep` is set (least squares).
Eigen::Vector3d FitQuadratic(const std::vector<EdgeCrossing>& crossings, const std::vector<double>& offsets,
                             const std::vector<char>& keep) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < crossings.size(); ++k) {
    if (!keep[k]) continue;
    const Eigen::Vector3d basis(1.0, crossings[k].t, crossings[k].t * crossings[k].t);
    normal += basis * basis.transpose();
    right += basis * offsets[k];
  }
  return normal.ldlt().solve(right);
}

double Evaluate(const Eigen::Vector3d& c, double t) { return c(0) + t * (c(1) + t * c(2)); }

}  // namespace

int PutEndpointsOnEdge(const cv::Mat& gray, ImageSegment* segment) {
  constexpr int kMinAll = 8, kMinAtEnd = 3;
  constexpr double kMaxMovePx = 1.0;
  const std::vector<EdgeCrossing> crossings = EdgeCrossings(gray, *segment, 0);
  const Eigen::Vector2d along = segment->p2 - segment->p1;
  const double length = along.norm();
  if (static_cast<int>(crossings.size()) < kMinAll || !(length > 0.0)) return 0;
  const Eigen::Vector2d normal = Eigen::Vector2d(-along.y(), along.x()) / length;
  std::vector<double> offsets;
  for (const EdgeCrossing& c : crossings) offsets.push_back(normal.dot(c.point - segment->p1));
  const double median = UpperMedian(offsets);
  std::vector<char> keep(crossings.size());
  for (size_t k = 0; k < crossings.size(); ++k) keep[k] = std::abs(offsets[k] - median) <= kMaxOffsetPx;
  Eigen::Vector3d fit = FitQuadratic(crossings, offsets, keep);
  int kept = 0, first = 0, last = 0;
  for (size_t k = 0; k < crossings.size(); ++k) {
    keep[k] = keep[k] && std::abs(offsets[k] - Evaluate(fit, crossings[k].t)) <= kInlierPx;
    kept += keep[k];
    first += keep[k] && crossings[k].t <= 0.25;
    last += keep[k] && crossings[k].t >= 0.75;
  }
  if (kept < kMinAll) return 0;
  fit = FitQuadratic(crossings, offsets, keep);
  if (!fit.allFinite()) return 0;
  const double move1 = Evaluate(fit, 0.0), move2 = Evaluate(fit, 1.0);
  int moved = 0;
  if (first >= kMinAtEnd && std::abs(move1) <= kMaxMovePx) {
    segment->p1 += move1 * normal;
    ++moved;
  }
  if (last >= kMinAtEnd && std::abs(move2) <= kMaxMovePx) {
    segment->p2 += move2 * normal;
    ++moved;
  }
  return moved;
}

std::vector<Eigen::Vector2d> SampleSegmentEdge(const cv::Mat& gray, const ImageSegment& segment, int count) {
  std::vector<Eigen::Vector2d> samples;
  if (count <= 0) return samples;
  const std::vector<EdgeCrossing> crossings = EdgeCrossings(gray, segment, 0);
  const Eigen::Vector2d along = segment.p2 - segment.p1;
  const double length = along.norm();
  if (crossings.empty() || !(length > 0.0)) return samples;
  const Eigen::Vector2d normal = Eigen::Vector2d(-along.y(), along.x()) / length;
  // Rows (columns) per part: the segment's extent along the profiles' axis, shared by the parts.
  const double extent = std::max(std::abs(along.x()), std::abs(along.y()));
  const double half = 0.5 / (count + 1);
  const double rows_per_part = extent / (count + 1);
  for (int i = 1; i <= count; ++i) {
    const double centre = static_cast<double>(i) / (count + 1);
    std::vector<const EdgeCrossing*> part;
    std::vector<double> offsets;
    for (const EdgeCrossing& c : crossings) {
      if (std::abs(c.t - centre) < half) {
        part.push_back(&c);
        offsets.push_back(normal.dot(c.point - segment.p1));
      }
    }
    if (static_cast<int>(part.size()) < kMinCrossings) continue;
    const double median = UpperMedian(offsets);
    if (!(std::abs(median) <= kMaxOffsetPx)) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int kept = 0;
    for (size_t k = 0; k < part.size(); ++k) {
      if (std::abs(offsets[k] - median) <= kInlierPx) {
        sum += part[k]->point;
        ++kept;
      }
    }
    if (kept < kMinCrossings || kept < 0.5 * rows_per_part) continue;
    const Eigen::Vector2d sample = sum / kept;
    if (sample.allFinite()) samples.push_back(sample);
  }
  return samples;
}

}  // namespace plucker::opencv
