#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "plucker/base/math_constants.h"

namespace plucker {
namespace matching {

// A per-image index of 2D segments by the line they lie on, so that "which segments of this image lie
// near that line?" costs a few bins instead of a pass over every segment.
//
// A line is keyed by its direction angle θ ∈ [0, π) and its offset ρ = n·(p − o), the signed distance
// from the image centre o, with the unit normal n = (−sin θ, cos θ) and p any point of the line.
// Segments are bucketed by θ (bins of `angle_bin_rad`) and sorted by ρ within a bucket. A query visits
// every segment whose θ is within a tolerance of the query's (wrapping at π, where the normal and so
// the offset change sign) and whose ρ is within a tolerance of the query's.
class ImageSegmentIndex {
 public:
  ImageSegmentIndex() = default;
  // `endpoints[k]` = the two endpoints of segment k (pixels); `center` the image centre o.
  ImageSegmentIndex(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& endpoints,
                    const Eigen::Vector2d& center, double angle_bin_rad);

  // θ and ρ of the line through two points.
  static void LineKey(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& center,
                      double* theta, double* rho);

  // Calls visit(k) for every segment k with |θ_k − θ| ≤ angle_tol (modulo π) and |ρ_k − ρ| ≤ rho_tol
  // (ρ compared with the sign that matches θ across the wrap). Each segment is visited at most once;
  // order: by bin, then by ρ.
  template <typename Visit>
  void Query(double theta, double rho, double angle_tol, double rho_tol, Visit&& visit) const;

  int size() const { return static_cast<int>(keys_.size()); }
  const Eigen::Vector2d& center() const { return center_; }

 private:
  struct Entry {
    double rho;
    int segment;
  };
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double bin_rad_ = 1.0;
  int num_bins_ = 0;
  std::vector<Eigen::Vector2d> keys_;  // (θ, ρ) per segment
  std::vector<int> bin_begin_;         // CSR offsets into entries_, num_bins_ + 1
  std::vector<Entry> entries_;         // by bin, sorted by ρ within a bin
};

template <typename Visit>
void ImageSegmentIndex::Query(double theta, double rho, double angle_tol, double rho_tol, Visit&& visit) const {
  if (num_bins_ == 0 || !std::isfinite(theta) || !std::isfinite(rho) || !(angle_tol >= 0.0)) return;
  // Two lines differ in θ by at most π/2 (modulo π): a wider tolerance reaches the bins π/2 reaches, all
  // of them, and the bins computed below stay within one wrap of [0, num_bins_).
  angle_tol = std::min(angle_tol, kPi / 2.0);
  const int first = static_cast<int>(std::floor((theta - angle_tol) / bin_rad_));
  const int last = static_cast<int>(std::floor((theta + angle_tol) / bin_rad_));
  // With a tolerance of at least π/2 every bin is reached twice (once on each side of the wrap): visit
  // each bin once, on the side nearer the query.
  const int span = std::min(last - first + 1, num_bins_);
  for (int step = 0; step < span; ++step) {
    const int b = first + step;
    const int wraps = b < 0 ? -1 : (b >= num_bins_ ? 1 : 0);
    const int bin = b - wraps * num_bins_;
    // Across the wrap, stored θ' = θ ± π: the normal is reversed, so the offset is too.
    const double query_rho = wraps == 0 ? rho : -rho;
    const Entry* begin = entries_.data() + bin_begin_[bin];
    const Entry* end = entries_.data() + bin_begin_[bin + 1];
    const Entry* it =
        std::lower_bound(begin, end, query_rho - rho_tol, [](const Entry& e, double value) { return e.rho < value; });
    for (; it != end && it->rho <= query_rho + rho_tol; ++it) {
      double d = std::abs(keys_[it->segment](0) - theta);
      d = std::min(d, kPi - d);
      if (d <= angle_tol) visit(it->segment);
    }
  }
}

}  // namespace matching
}  // namespace plucker
