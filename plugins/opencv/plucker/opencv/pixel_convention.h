#pragma once

// Pixel coordinates between OpenCV and plucker.
//
// plucker (and COLMAP) put the origin at the upper-left corner of the image, so the first pixel covers
// [0, 1) × [0, 1) and its centre is (0.5, 0.5). OpenCV's functions (remap, the line detectors,
// KeyLine) put the centre of the first pixel at (0, 0). A point is therefore 0.5 px further right and
// down in plucker's frame than in OpenCV's.
//
// The corner convention is the one in which resizing is exact: an image resized by (sx, sy) with
// cv::resize maps plucker point x to (sx·x.x, sy·x.y). In OpenCV's convention it would be
// s·(x + 0.5) − 0.5 instead, which is what detectors that work on a resampled copy get wrong (see
// line_detectors.cc, LSD).

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace plucker::opencv {

inline Eigen::Vector2d FromOpenCvPixel(double x, double y) { return {x + 0.5, y + 0.5}; }
inline Eigen::Vector2d FromOpenCvPixel(const cv::Point2f& p) { return FromOpenCvPixel(p.x, p.y); }
inline cv::Point2f ToOpenCvPixel(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x() - 0.5), static_cast<float>(p.y() - 0.5)};
}

}  // namespace plucker::opencv
