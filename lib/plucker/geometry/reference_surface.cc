#include "plucker/geometry/reference_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "plucker/geometry/segment_geometry.h"
#include "plucker/geometry/triangle_distance.h"

namespace plucker {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Sorted, disjoint closed intervals; Add merges what overlaps or touches.
class IntervalUnion {
 public:
  void Add(double lo, double hi) {
    // The first interval that ends at or after lo; everything from there that starts at or before hi merges.
    auto first = std::lower_bound(intervals_.begin(), intervals_.end(), lo,
                                  [](const std::pair<double, double>& i, double x) { return i.second < x; });
    auto last = first;
    while (last != intervals_.end() && last->first <= hi) {
      lo = std::min(lo, last->first);
      hi = std::max(hi, last->second);
      ++last;
    }
    if (first == last) {
      intervals_.insert(first, {lo, hi});
    } else {
      *first = {lo, hi};
      intervals_.erase(first + 1, last);
    }
  }
  // Whether `test(a, b)` holds for some stretch [a, b] of [lo, hi] (a < b) that no interval covers, the
  // stretches tried in order; false when [lo, hi] is covered.
  template <typename Test>
  bool AnyGap(double lo, double hi, Test&& test) const {
    auto it = std::lower_bound(intervals_.begin(), intervals_.end(), lo,
                               [](const std::pair<double, double>& i, double x) { return i.second < x; });
    double from = lo;
    for (; it != intervals_.end() && it->first <= hi; ++it) {
      if (it->first > from && test(from, it->first)) return true;
      from = std::max(from, it->second);
      if (from >= hi) return false;
    }
    return from < hi && test(from, hi);
  }
  std::vector<std::pair<double, double>> Take() { return std::move(intervals_); }

 private:
  std::vector<std::pair<double, double>> intervals_;
};

double BoxBoxDistance(const Box3& a, const Box3& b) { return (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0).norm(); }

// A lower bound of the distance from the segment p1–p2 to anything in the box: the larger of the
// distance between the box and the segment's box, and the distance to the box's centre less its half
// diagonal.
double SegmentBoxBound(const Box3& box, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Box3 segment_box{p1.cwiseMin(p2), p1.cwiseMax(p2)};
  const double around = PointSegmentDistance(0.5 * (box.lo + box.hi), p1, p2) - 0.5 * (box.hi - box.lo).norm();
  return std::max(BoxBoxDistance(segment_box, box), around);
}

}  // namespace

ReferenceSurface ReferenceSurface::FromPoints(std::vector<Eigen::Vector3d> points) {
  ReferenceSurface surface;
  surface.kind_ = Kind::kPoints;
  surface.vertices_ = std::move(points);
  std::vector<Box3> boxes(surface.vertices_.size());
  for (size_t i = 0; i < boxes.size(); ++i) boxes[i] = surface.PrimitiveBox(i);
  surface.tree_ = AabbTree(boxes);
  return surface;
}

Status ReferenceSurface::FromTriangles(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
                                       ReferenceSurface* out) {
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (triangles[t][k] < 0 || static_cast<size_t>(triangles[t][k]) >= vertices.size()) {
        return Status::Error("triangle " + std::to_string(t) + ": corner " + std::to_string(triangles[t][k]) +
                             " is not a vertex (there are " + std::to_string(vertices.size()) + ")");
      }
    }
  }
  ReferenceSurface surface;
  surface.kind_ = Kind::kTriangles;
  surface.vertices_ = std::move(vertices);
  surface.triangles_ = std::move(triangles);
  std::vector<Box3> boxes(surface.triangles_.size());
  for (size_t i = 0; i < boxes.size(); ++i) boxes[i] = surface.PrimitiveBox(i);
  surface.tree_ = AabbTree(boxes);
  *out = std::move(surface);
  return Status::Ok();
}

Box3 ReferenceSurface::PrimitiveBox(size_t i) const {
  if (kind_ == Kind::kPoints) return {vertices_[i], vertices_[i]};
  const Eigen::Vector3i& t = triangles_[i];
  Box3 box{vertices_[t[0]], vertices_[t[0]]};
  box.Extend({vertices_[t[1]], vertices_[t[1]]});
  box.Extend({vertices_[t[2]], vertices_[t[2]]});
  return box;
}

double ReferenceSurface::PrimitivePointDistance(uint32_t i, const Eigen::Vector3d& x) const {
  if (kind_ == Kind::kPoints) return (x - vertices_[i]).norm();
  const Eigen::Vector3i& t = triangles_[i];
  return PointTriangleDistance(x, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
}

double ReferenceSurface::PointDistance(const Eigen::Vector3d& x) const {
  return tree_.Nearest([&](const Box3& box) { return box.Distance(x); },
                       [&](uint32_t i) { return PrimitivePointDistance(i, x); }, kInfinity);
}

bool ReferenceSurface::IsWithin(const Eigen::Vector3d& x, double tau) const {
  if (!(tau >= 0.0)) return false;
  return tree_.Any([&](const Box3& box) { return box.Distance(x) <= tau; },
                   [&](uint32_t i) { return PrimitivePointDistance(i, x) <= tau; });
}

double ReferenceSurface::SegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) const {
  auto bound = [&](const Box3& box) { return SegmentBoxBound(box, p1, p2); };
  auto distance = [&](uint32_t i) {
    if (kind_ == Kind::kPoints) return PointSegmentDistance(vertices_[i], p1, p2);
    const Eigen::Vector3i& t = triangles_[i];
    return SegmentTriangleDistance(p1, p2, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
  };
  return tree_.Nearest(bound, distance, kInfinity);
}

std::vector<std::pair<double, double>> ReferenceSurface::ParametersWithin(const Eigen::Vector3d& p1,
                                                                          const Eigen::Vector3d& p2, double tau) const {
  if (!(tau >= 0.0)) return {};
  const Eigen::Vector3d u = p2 - p1;
  if (u.squaredNorm() == 0.0) {
    if (IsWithin(p1, tau)) return {{0.0, 0.0}};
    return {};
  }
  IntervalUnion covered;
  // Into a node only if the segment passes through its box grown by τ, and only if some stretch of that
  // passage not covered yet comes within τ of the box: a primitive inside can add nothing elsewhere.
  auto enter = [&](const Box3& box) {
    double t0 = 0.0, t1 = 0.0;
    if (!box.Clip(p1, u, tau, &t0, &t1)) return false;
    return covered.AnyGap(t0, t1,
                          [&](double a, double b) { return SegmentBoxBound(box, p1 + a * u, p1 + b * u) <= tau; });
  };
  auto leaf = [&](uint32_t i) {
    double t0 = 0.0, t1 = 0.0;
    bool within = false;
    if (kind_ == Kind::kPoints) {
      within = BallParametersWithin(p1, p2, vertices_[i], tau, &t0, &t1);
    } else {
      const Eigen::Vector3i& t = triangles_[i];
      within = TriangleParametersWithin(p1, p2, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]], tau, &t0, &t1);
    }
    if (within) covered.Add(t0, t1);
  };
  // Nearer the segment first (by the cheap box-to-box distance): a point or triangle close to it covers a
  // long stretch (up to 2τ), after which the nodes farther away find no gap near them and are skipped
  // whole — what keeps a large τ (Tanks and Temples' 0.5 and 1 m) affordable.
  const Box3 segment_box{p1.cwiseMin(p2), p1.cwiseMax(p2)};
  tree_.VisitNearestFirst([&](const Box3& box) { return BoxBoxDistance(segment_box, box); }, tau, enter, leaf);
  return covered.Take();
}

double ReferenceSurface::LengthWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double tau) const {
  double sum = 0.0;
  for (const auto& [t0, t1] : ParametersWithin(p1, p2, tau)) sum += t1 - t0;
  return sum * (p2 - p1).norm();
}

int ReferenceSurface::SamplesWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double tau, int n) const {
  int count = 0;
  const double interval = 1.0 / n;
  const Eigen::Vector3d u = p2 - p1;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = p1 + (i + 0.5) * interval * u;
    if (IsWithin(x, tau)) ++count;
  }
  return count;
}

}  // namespace plucker
