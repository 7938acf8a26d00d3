#pragma once

// Where a segment's edge crosses the image's pixel rows (or columns): the measurement under both the
// sub-pixel refinement of a segment (subpixel_refinement.h) and its interior edge samples
// (edge_samples.h).
//
// On every pixel row the segment crosses (every column for segments closer to horizontal), the 12
// pixels around the crossing give the edge's position as the centroid of their differences of the
// segment's polarity (brighter on the right of p1 → p2, see lbd_descriptors.h), each difference placed
// on the border between its two pixels. That is exact for an area-sampled straight edge at any angle
// up to 45° from the profile (the differences add up the pixels' coverage) and unbiased under a
// symmetric blur. A profile gives no position when its largest difference of that polarity is below
// 4 grey levels, or when the edge's run of differences is cut by the end of the window while still
// steep (above 10 % of its peak): then the edge is not whole inside the window (another edge, texture,
// or an edge more than ~4 px from the segment's line).
//
// Points in plucker's pixel convention of `gray` (8-bit, one channel).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "plucker/opencv/line_detectors.h"

namespace plucker::opencv {

struct EdgeCrossing {
  Eigen::Vector2d point;  // where the edge crosses the row's (column's) centre line
  double t = 0.0;         // where the segment's line crosses it: p1 + t (p2 − p1)
};

// The crossings in order from p1, at most `max_profiles` of them (evenly spread; 0: every row or
// column). Empty for a segment of zero length or an image that is not 8-bit grey.
std::vector<EdgeCrossing> EdgeCrossings(const cv::Mat& gray, const ImageSegment& segment, int max_profiles);

}  // namespace plucker::opencv
