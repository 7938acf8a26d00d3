#pragma once

#include <Eigen/Core>

namespace plucker {

// Closest distances between points, segments and triangles in 3D, in closed form (no iteration, no
// sampling), exact up to rounding: the reference-surface evaluation (reference_surface.h) is built on
// them. A segment is {p1 + t·(p2 − p1) : t ∈ [0, 1]} (p1 = p2 is the point p1); a triangle is the convex
// hull of a, b, c and may be degenerate (collinear or coincident corners: then it is the segment or
// point they span). Frames and units are the caller's; every function is invariant to rigid motions.
// Point–segment distance and the capsule interval are in segment_geometry.h.

// The point of the triangle abc closest to x (Ericson, Real-Time Collision Detection, 5.1.5: by the
// Voronoi region of x; a degenerate triangle falls back to its three edges).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);
double PointTriangleDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

// Distance between the segments p1–p2 and q1–q2 (Ericson 5.1.9, with the parallel and zero-length cases).
double SegmentSegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& q2);

// Distance between the segment p1–p2 and the triangle abc: 0 when they meet, else the least of the
// endpoints' distances to the triangle and the segment's distances to the three edges (when they do not
// meet, a closest pair has a point on the segment's ends or on the triangle's edges: a pair interior to
// both would make the segment parallel to the plane, and sliding along it reaches an end or an edge).
double SegmentTriangleDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// The parameters t ∈ [0, 1] of the points p1 + t·(p2 − p1) within `tau` of the triangle abc: one interval
// [t0, t1], since the set of points within τ of a triangle is convex. That set is the union of the slab
// prism {|n·(x − a)| ≤ τ, x above the triangle} and the three edges' capsules (a point's closest point on
// the triangle is interior, where the prism holds it, or on an edge, where its capsule does), so the
// interval is the hull of the prism's (the line clipped by five planes) and the capsules'
// (segment_geometry.h ParametersWithin), all in closed form. False when no point is that close. A
// zero-length segment gives t0 = t1 = 0 when p1 is within τ.
bool TriangleParametersWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c, double tau, double* t0, double* t1);

}  // namespace plucker
