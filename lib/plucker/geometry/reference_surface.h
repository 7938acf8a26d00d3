#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/geometry/aabb_tree.h"

namespace plucker {

// Dense ground truth for a line map: a point cloud or a triangle mesh, with the distance queries of the
// surface evaluation (LIMAP's protocol, plugins/evaluation/.../surface_evaluation.h), each over a
// bounding-volume hierarchy (aabb_tree.h) so that a query costs about the logarithm of the surface's size
// plus what lies near the query. The distance to a cloud is the distance to its nearest point; to a mesh,
// to its nearest triangle (exact point–triangle distance, triangle_distance.h). Coordinates are the
// caller's (one frame and unit for the surface and the segments).
//
// The quantity the evaluation needs is, per 3D segment p1–p2 and distance τ, the part of the segment
// within τ of the surface:
//   W_τ = {t ∈ [0, 1] : d(p1 + t·(p2 − p1), S) ≤ τ}.
// ParametersWithin computes it exactly (up to rounding): the points within τ of one point (a ball) or
// one triangle (a convex set, triangle_distance.h) meet the segment in one interval, computed in closed
// form, and W_τ is the union of those intervals over the primitives near the segment. The search takes
// the tree's nodes nearer the segment first and enters one only if the segment passes through its box
// grown by τ (Box3::Clip) and a stretch of that passage not covered yet comes within τ of the box (a
// primitive inside could add nothing elsewhere), so a query costs about log N plus the leaves within τ
// of the segment's uncovered part: on a surface sampled by N points their number grows as √N (the
// segment's length over the leaves' spacing), and a large τ, which covers a segment near the surface
// after a few primitives, stops early (benchmark in docs/line_maps.md).
//
// SamplesWithin is LIMAP's estimate of the same set (limap/evaluation/base_evaluator.cc,
// ComputeInlierRatio): the n midpoints t_i = (i + 0.5)/n, i = 0 … n − 1 (LIMAP: n = 1000), counted when
// d(p(t_i), S) ≤ τ. Each midpoint stands for its cell [i/n, (i + 1)/n], which is misjudged only where an
// end of an interval of W_τ cuts it, so |W_τ| and that count / n differ by at most 1/(2n) per such end.
//
// Example (a scan in metres, a 3D line p1–p2 of the map in the same frame):
//   const ReferenceSurface scan = ReferenceSurface::FromPoints(points);  // or FromTriangles(...)
//   const double within = scan.LengthWithin(p1, p2, 0.005);              // metres of it within 5 mm
//   const double limap = scan.SamplesWithin(p1, p2, 0.005, 1000) / 1000.0 * (p2 - p1).norm();
// Queries are const: threads may share one surface.
class ReferenceSurface {
 public:
  enum class Kind { kPoints, kTriangles };

  ReferenceSurface() = default;  // an empty cloud: every distance is +∞, nothing is within τ
  static ReferenceSurface FromPoints(std::vector<Eigen::Vector3d> points);
  // Fails (naming the triangle) if a corner index is negative or not below vertices.size().
  // Degenerate triangles (repeated or collinear corners) are kept: they are the segment or point they span.
  static Status FromTriangles(std::vector<Eigen::Vector3d> vertices, std::vector<Eigen::Vector3i> triangles,
                              ReferenceSurface* surface);

  Kind kind() const { return kind_; }
  // Points of a cloud, triangles of a mesh.
  size_t size() const { return kind_ == Kind::kPoints ? vertices_.size() : triangles_.size(); }
  bool empty() const { return size() == 0; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }

  // d(x, S); +∞ for an empty surface.
  double PointDistance(const Eigen::Vector3d& x) const;
  // min over the segment of d(·, S), exact (points: point–segment, triangles: segment–triangle distance).
  double SegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) const;
  // d(x, S) ≤ τ, stopping at the first primitive that is that close.
  bool IsWithin(const Eigen::Vector3d& x, double tau) const;

  // W_τ as sorted, disjoint closed intervals of t (touching intervals merged); empty if τ < 0 or nothing
  // is that close. A zero-length segment gives [0, 0] when p1 is within τ.
  std::vector<std::pair<double, double>> ParametersWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                                          double tau) const;
  // |W_τ| · |p2 − p1|: the length of the segment within τ of the surface.
  double LengthWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double tau) const;
  // How many of the n midpoints p1 + ((i + 0.5)·(1/n))·(p2 − p1) are within τ (n ≥ 1), computed in
  // LIMAP's order of operations so that the same points are tested.
  int SamplesWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double tau, int n) const;

 private:
  Box3 PrimitiveBox(size_t i) const;
  double PrimitivePointDistance(uint32_t i, const Eigen::Vector3d& x) const;

  Kind kind_ = Kind::kPoints;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  AabbTree tree_;
};

}  // namespace plucker
