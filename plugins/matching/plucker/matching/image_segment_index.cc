#include "plucker/matching/image_segment_index.h"
#include "plucker/base/math_constants.h"

#include <algorithm>
#include <cmath>

namespace plucker {
namespace matching {

namespace {}

void ImageSegmentIndex::LineKey(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& center,
                                double* theta, double* rho) {
  // The direction with θ ∈ [0, π): pointing down the image (y ≥ 0), or right when horizontal. The normal
  // (−sin θ, cos θ) follows from it without trigonometry.
  Eigen::Vector2d d = p2 - p1;
  if (d.y() < 0.0 || (d.y() == 0.0 && d.x() < 0.0)) d = -d;
  const double length = d.norm();
  double t = std::atan2(d.y(), d.x());
  if (t >= kPi) t -= kPi;
  const Eigen::Vector2d normal =
      length > 0.0 ? Eigen::Vector2d(-d.y() / length, d.x() / length) : Eigen::Vector2d(0.0, 1.0);
  *theta = t;
  *rho = normal.dot(0.5 * (p1 + p2) - center);
}

ImageSegmentIndex::ImageSegmentIndex(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& endpoints,
                                     const Eigen::Vector2d& center, double angle_bin_rad)
    : center_(center) {
  num_bins_ = std::max(1, static_cast<int>(std::ceil(kPi / angle_bin_rad)));
  bin_rad_ = kPi / num_bins_;
  keys_.resize(endpoints.size());
  std::vector<int> bin_of(endpoints.size());
  bin_begin_.assign(num_bins_ + 1, 0);
  for (size_t k = 0; k < endpoints.size(); ++k) {
    LineKey(endpoints[k].first, endpoints[k].second, center, &keys_[k](0), &keys_[k](1));
    bin_of[k] = std::min(num_bins_ - 1, static_cast<int>(keys_[k](0) / bin_rad_));
    ++bin_begin_[bin_of[k] + 1];
  }
  for (int b = 0; b < num_bins_; ++b) bin_begin_[b + 1] += bin_begin_[b];
  entries_.resize(endpoints.size());
  std::vector<int> fill(bin_begin_.begin(), bin_begin_.end() - 1);
  for (size_t k = 0; k < endpoints.size(); ++k) {
    entries_[fill[bin_of[k]]++] = {keys_[k](1), static_cast<int>(k)};
  }
  for (int b = 0; b < num_bins_; ++b) {
    std::sort(entries_.begin() + bin_begin_[b], entries_.begin() + bin_begin_[b + 1],
              [](const Entry& x, const Entry& y) { return x.rho != y.rho ? x.rho < y.rho : x.segment < y.segment; });
  }
}

}  // namespace matching
}  // namespace plucker
