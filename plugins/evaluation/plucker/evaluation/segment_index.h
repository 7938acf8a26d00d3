#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace plucker {
namespace evaluation {

// A spatial index over 3D segments answering "which segments may come within r of this segment", so
// that association and coverage test a few candidates per line instead of all pairs.
//
// A uniform grid, stored as a sorted list of (cell, segment) entries: each segment is cut into pieces
// no longer than the cell size, and each piece's bounding box is entered in the cells it overlaps (at
// most 8). A query cuts its segment the same way, inflates each piece's box by r and collects the
// segments entered in the cells those boxes overlap. This returns every segment within r (and some
// farther ones: callers apply their exact test). Long segments cost entries in proportion to
// length / cell, which is why the cell size defaults to the median segment length when that is larger
// than the query radius.
class SegmentIndex {
 public:
  struct Segment {
    Eigen::Vector3d p1, p2;
  };

  // `cell_size` > 0 (non-finite or non-positive values fall back to the bounding box diagonal / 64).
  // The grid is coarsened if the segments' bounding box would need more than 2^20 cells along an axis.
  SegmentIndex(std::vector<Segment> segments, double cell_size);

  // A cell size that suits queries of radius `radius` on these segments: max(radius, median length).
  static double SuggestedCellSize(const std::vector<Segment>& segments, double radius);

  // Indices (into the constructor's vector, ascending, each once) of the segments that may lie within
  // `radius` of the segment a–b; a superset of those that do.
  std::vector<int> Candidates(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) const;

  // The same for many queries without sorting or allocating per query: each Query owns its scratch
  // (one stamp per segment), so one per thread. Candidates come each once, in no particular order, and
  // stay valid until the next call.
  class Query {
   public:
    explicit Query(const SegmentIndex& index) : index_(index), stamp_(index.size(), 0) {}
    const std::vector<int>& Candidates(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

   private:
    const SegmentIndex& index_;
    std::vector<uint32_t> stamp_;
    uint32_t current_ = 0;
    std::vector<int> found_;
  };

  size_t size() const { return segments_.size(); }
  size_t entries() const { return entries_.size(); }
  double cell_size() const { return cell_; }

 private:
  using CellKey = uint64_t;
  CellKey Key(int64_t x, int64_t y, int64_t z) const;
  Eigen::Array3i CellOf(const Eigen::Vector3d& x) const;  // clamped to the grid
  // Calls f(segment index) for every entry in the cells near a–b (with repeats).
  template <typename F>
  void ForEachEntryNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, F&& f) const;

  std::vector<Segment> segments_;
  double cell_ = 1.0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Array3i cells_ = Eigen::Array3i::Ones();  // grid size per axis
  std::vector<std::pair<CellKey, int>> entries_;   // sorted, unique
};

}  // namespace evaluation
}  // namespace plucker
