#include "plucker/opencv/edge_profile.h"

#include <algorithm>
#include <cmath>

namespace plucker::opencv {
namespace {

constexpr int kWindow = 5;  // profile half-width, pixels (a blur of sigma 1.5 px fits)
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

std::vector<EdgeCrossing> EdgeCrossings(const cv::Mat& gray, const ImageSegment& segment, int max_profiles) {
  std::vector<EdgeCrossing> crossings;
  const Eigen::Vector2d along = segment.p2 - segment.p1;
  const double length = along.norm();
  if (!(length > 0.0) || gray.type() != CV_8UC1) return crossings;
  const Eigen::Vector2d direction = along / length;
  const Eigen::Vector2d right(-direction.y(), direction.x());  // the brighter side (OrientSegment)
  // Profiles along pixel rows for edges closer to vertical, along columns otherwise: pixel-aligned, so
  // that the centroid is exact (see EdgeAlongProfile).
  const bool rows = std::abs(direction.y()) >= std::abs(direction.x());
  const int axis = rows ? 1 : 0;  // the coordinate that indexes the profiles
  const double polarity = (rows ? right.x() : right.y()) > 0.0 ? 1.0 : -1.0;
  const double lo = std::min(segment.p1(axis), segment.p2(axis)), hi = std::max(segment.p1(axis), segment.p2(axis));
  const int first = static_cast<int>(std::ceil(lo - 0.5)), last = static_cast<int>(std::floor(hi - 0.5));
  const int step = max_profiles > 0 ? std::max(1, (last - first + 1) / max_profiles) : 1;
  const int extent = rows ? gray.cols : gray.rows;
  constexpr int kCount = 2 * kWindow + 2;
  double values[kCount];
  for (int index = first; index <= last; index += step) {
    if (index < 0 || index >= (rows ? gray.rows : gray.cols)) continue;
    const double centre = index + 0.5;
    // Where the segment's line crosses this row's (column's) centre line.
    const double t = (centre - segment.p1(axis)) / along(axis);
    const double crossing = segment.p1(1 - axis) + t * along(1 - axis);
    const int start = static_cast<int>(std::floor(crossing)) - kWindow;
    if (start < 0 || start + kCount > extent) continue;
    for (int k = 0; k < kCount; ++k) {
      values[k] = rows ? gray.at<uchar>(index, start + k) : gray.at<uchar>(start + k, index);
    }
    double position = 0.0;
    if (!EdgeAlongProfile(values, kCount, start, polarity, &position)) continue;
    crossings.push_back({rows ? Eigen::Vector2d(position, centre) : Eigen::Vector2d(centre, position), t});
  }
  // Rows (columns) run in increasing index; the segment may run the other way.
  if (crossings.size() > 1 && crossings.front().t > crossings.back().t)
    std::reverse(crossings.begin(), crossings.end());
  return crossings;
}

}  // namespace plucker::opencv
