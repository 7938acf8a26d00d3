#pragma once

// Whether an image pixel (BGR) has a drawing colour, each channel within `tolerance` (antialiasing
// moves a drawn colour by a unit or two).
#include <opencv2/core.hpp>

#include <cstdlib>

namespace plucker::testing {

inline bool NearColor(const cv::Vec3b& pixel, const cv::Scalar& color, int tolerance = 2) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(pixel[k] - static_cast<int>(color[k])) > tolerance) return false;
  }
  return true;
}

}  // namespace plucker::testing
