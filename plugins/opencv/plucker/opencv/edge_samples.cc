#include "plucker/opencv/edge_samples.h"

#include <algorithm>
#include <cmath>

#include "plucker/opencv/edge_profile.h"

namespace plucker::opencv {
namespace {

constexpr double kInlierPx = 0.5;     // a crossing this far from its part's median offset is dropped
constexpr double kMaxOffsetPx = 3.0;  // a part whose median offset is larger holds another edge
constexpr int kMinCrossings = 3;

double Median(std::vector<double> values) {
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  return values[middle];
}

}  // namespace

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
    const double median = Median(offsets);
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
