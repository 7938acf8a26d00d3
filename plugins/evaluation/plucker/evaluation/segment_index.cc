#include "plucker/evaluation/segment_index.h"

#include <algorithm>
#include <cmath>

#include "plucker/base/upper_median.h"

namespace plucker {
namespace evaluation {

namespace {

constexpr int kMaxCellsPerAxis = 1 << 20;  // 20 bits per axis in a 64-bit key

// Calls f(piece_start, piece_end) for consecutive pieces of a–b no longer than `max_length`.
template <typename F>
void ForEachPiece(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double max_length, F&& f) {
  const double length = (b - a).norm();
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / max_length)));
  for (int i = 0; i < pieces; ++i) {
    f(a + (b - a) * (static_cast<double>(i) / pieces), a + (b - a) * (static_cast<double>(i + 1) / pieces));
  }
}

}  // namespace

double SegmentIndex::SuggestedCellSize(const std::vector<Segment>& segments, double radius) {
  std::vector<double> lengths;
  lengths.reserve(segments.size());
  for (const Segment& s : segments) lengths.push_back((s.p2 - s.p1).norm());
  double median = 0.0;
  if (!lengths.empty()) median = UpperMedian(std::move(lengths));
  return std::max(radius, median);
}

SegmentIndex::SegmentIndex(std::vector<Segment> segments, double cell_size) : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  Eigen::Vector3d lo = segments_.front().p1, hi = lo;
  for (const Segment& s : segments_) {
    lo = lo.cwiseMin(s.p1).cwiseMin(s.p2);
    hi = hi.cwiseMax(s.p1).cwiseMax(s.p2);
  }
  const double diagonal = (hi - lo).norm();
  cell_ = std::isfinite(cell_size) && cell_size > 0.0 ? cell_size : std::max(diagonal / 64.0, 1e-300);
  // Never more than kMaxCellsPerAxis cells along an axis (keys have 20 bits per axis).
  cell_ = std::max(cell_, (hi - lo).maxCoeff() / (kMaxCellsPerAxis - 1));
  if (!(cell_ > 0.0)) cell_ = 1.0;  // all segments at one point
  origin_ = lo;
  for (int k = 0; k < 3; ++k) {
    cells_[k] = std::min(kMaxCellsPerAxis, static_cast<int>(std::floor((hi[k] - lo[k]) / cell_)) + 1);
  }
  for (int index = 0; index < static_cast<int>(segments_.size()); ++index) {
    const Segment& s = segments_[index];
    ForEachPiece(s.p1, s.p2, cell_, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      const Eigen::Array3i c0 = CellOf(a.cwiseMin(b)), c1 = CellOf(a.cwiseMax(b));
      for (int x = c0[0]; x <= c1[0]; ++x) {
        for (int y = c0[1]; y <= c1[1]; ++y) {
          for (int z = c0[2]; z <= c1[2]; ++z) entries_.emplace_back(Key(x, y, z), index);
        }
      }
    });
  }
  std::sort(entries_.begin(), entries_.end());
  entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
}

SegmentIndex::CellKey SegmentIndex::Key(int64_t x, int64_t y, int64_t z) const {
  return (static_cast<CellKey>(x) << 40) | (static_cast<CellKey>(y) << 20) | static_cast<CellKey>(z);
}

Eigen::Array3i SegmentIndex::CellOf(const Eigen::Vector3d& x) const {
  Eigen::Array3i cell;
  for (int k = 0; k < 3; ++k) {
    const double c = std::floor((x[k] - origin_[k]) / cell_);
    cell[k] = static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_[k] - 1)));
  }
  return cell;
}

template <typename F>
void SegmentIndex::ForEachEntryNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, F&& f) const {
  if (segments_.empty() || !(radius >= 0.0) || !a.allFinite() || !b.allFinite()) return;
  const Eigen::Vector3d grid_lo = origin_;
  const Eigen::Vector3d grid_hi = origin_ + cell_ * cells_.cast<double>().matrix();
  ForEachPiece(a, b, cell_, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    const Eigen::Vector3d lo = p.cwiseMin(q).array() - radius, hi = p.cwiseMax(q).array() + radius;
    // A box wholly outside the grid meets no segment (clamping would wrongly bring it to the border).
    if ((hi.array() < grid_lo.array()).any() || (lo.array() > grid_hi.array()).any()) return;
    const Eigen::Array3i c0 = CellOf(lo), c1 = CellOf(hi);
    for (int x = c0[0]; x <= c1[0]; ++x) {
      for (int y = c0[1]; y <= c1[1]; ++y) {
        // Cells along z are consecutive keys: one search for the run.
        auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(Key(x, y, c0[2]), -1));
        const CellKey last = Key(x, y, c1[2]);
        for (; it != entries_.end() && it->first <= last; ++it) f(it->second);
      }
    }
  });
}

std::vector<int> SegmentIndex::Candidates(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) const {
  std::vector<int> found;
  ForEachEntryNear(a, b, radius, [&](int index) { found.push_back(index); });
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

const std::vector<int>& SegmentIndex::Query::Candidates(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                        double radius) {
  found_.clear();
  if (++current_ == 0) {  // wrapped around: forget all stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
  index_.ForEachEntryNear(a, b, radius, [&](int index) {
    if (stamp_[index] == current_) return;
    stamp_[index] = current_;
    found_.push_back(index);
  });
  return found_;
}

}  // namespace evaluation
}  // namespace plucker
