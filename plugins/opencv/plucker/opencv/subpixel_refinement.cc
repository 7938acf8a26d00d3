#include "plucker/opencv/subpixel_refinement.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace plucker::opencv {
namespace {

constexpr int kWindow = 5;  // profile half-width, pixels (a blur of sigma 1.5 px fits)
constexpr int kMinProfiles = 5;
constexpr int kMaxProfiles = 200;
constexpr double kMaxShiftPx = 1.0;
// A profile counts when its largest difference of the right polarity is at least this (grey levels).
constexpr double kMinContrast = 4.0;

// The edge's position along one row (or column) of pixels: `values[k]` is the pixel whose left (top)
// border is at `first_border + k`; `polarity` +1 if the edge brightens towards +x (+y). The centroid
// of the differences of that sign around the largest one, each at the border between its two pixels.
// For an area-sampled straight edge this is exactly where the edge crosses the row's centre line
// (the differences sum the pixels' coverage), and it stays unbiased under a symmetric blur.
bool EdgeAlongProfile(const double* values, int count, double first_border, double polarity, double* position) {
  std::vector<double> difference(count - 1);
  int peak = 0;
  for (int k = 0; k + 1 < count; ++k) {
    difference[k] = polarity * (values[k + 1] - values[k]);
    if (difference[k] > difference[peak]) peak = k;
  }
  if (difference[peak] < kMinContrast) return false;
  int from = peak, to = peak;
  while (from > 0 && difference[from - 1] > 0.0) --from;
  while (to + 2 < count && difference[to + 1] > 0.0) ++to;
  // A run cut by the end of the window while still steep: no position (a small tail is harmless).
  const double tail = 0.1 * difference[peak];
  if ((from == 0 && difference[0] > tail) || (to + 2 == count && difference[to] > tail)) return false;
  double sum = 0.0, weighted = 0.0;
  for (int k = from; k <= to; ++k) {
    sum += difference[k];
    weighted += difference[k] * (first_border + k + 1);
  }
  *position = weighted / sum;
  return true;
}

}  // namespace

bool RefineSegmentToSubpixel(const cv::Mat& gray, ImageSegment* segment) {
  const Eigen::Vector2d along = segment->p2 - segment->p1;
  const double length = along.norm();
  if (!(length > 0.0) || gray.type() != CV_8UC1) return false;
  const Eigen::Vector2d direction = along / length;
  const Eigen::Vector2d right(-direction.y(), direction.x());  // the brighter side (OrientSegment)
  // Profiles along pixel rows for edges closer to vertical, along columns otherwise: pixel-aligned, so
  // that the centroid is exact (see EdgeAlongProfile).
  const bool rows = std::abs(direction.y()) >= std::abs(direction.x());
  const int axis = rows ? 1 : 0;  // the coordinate that indexes the profiles
  const double polarity = (rows ? right.x() : right.y()) > 0.0 ? 1.0 : -1.0;
  const double lo = std::min(segment->p1(axis), segment->p2(axis)), hi = std::max(segment->p1(axis), segment->p2(axis));
  const int first = static_cast<int>(std::ceil(lo - 0.5)), last = static_cast<int>(std::floor(hi - 0.5));
  const int step = std::max(1, (last - first + 1) / kMaxProfiles);
  const int extent = rows ? gray.cols : gray.rows;
  std::vector<Eigen::Vector2d> points;
  double values[2 * kWindow + 2];
  for (int index = first; index <= last; index += step) {
    if (index < 0 || index >= (rows ? gray.rows : gray.cols)) continue;
    const double centre = index + 0.5;
    // Where the segment's line crosses this row's (column's) centre line.
    const double t = (centre - segment->p1(axis)) / along(axis);
    const double crossing = segment->p1(1 - axis) + t * along(1 - axis);
    const int start = static_cast<int>(std::floor(crossing)) - kWindow;
    const int count = 2 * kWindow + 2;
    if (start < 0 || start + count > extent) continue;
    for (int k = 0; k < count; ++k) {
      values[k] = rows ? gray.at<uchar>(index, start + k) : gray.at<uchar>(start + k, index);
    }
    double position = 0.0;
    if (!EdgeAlongProfile(values, count, start, polarity, &position)) continue;
    points.push_back(rows ? Eigen::Vector2d(position, centre) : Eigen::Vector2d(centre, position));
  }
  if (static_cast<int>(points.size()) < kMinProfiles) return false;
  // Total least squares: the line through the centroid along the principal direction.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& q : points) centroid += q;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& q : points) scatter += (q - centroid) * (q - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  Eigen::Vector2d fitted = eigen.eigenvectors().col(1);
  if (fitted.dot(direction) < 0.0) fitted = -fitted;
  const Eigen::Vector2d a = centroid + fitted * fitted.dot(segment->p1 - centroid);
  const Eigen::Vector2d b = centroid + fitted * fitted.dot(segment->p2 - centroid);
  if (!a.allFinite() || !b.allFinite() || (a - segment->p1).norm() > kMaxShiftPx ||
      (b - segment->p2).norm() > kMaxShiftPx) {
    return false;
  }
  segment->p1 = a;
  segment->p2 = b;
  return true;
}

}  // namespace plucker::opencv
