#pragma once

#include <Eigen/Core>

namespace plucker {

// Closed-form geometry of 3D segments, shared by line association and coverage (plugins/evaluation) and
// the reference-surface queries (reference_surface.h, triangle_distance.h). A segment is the set
// {p1 + t·(p2 − p1) : t ∈ [0, 1]}; a zero-length segment is the point p1. Frames and units are the
// caller's (all functions are invariant to rigid motions).

// Distance from x to the segment p1–p2.
double PointSegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);

// The parameters t ∈ [0, 1] of the points a1 + t·(a2 − a1) that lie within `tau` of the segment b1–b2.
// The set of points within τ of a segment (a capsule) is convex, so its intersection with a line is one
// interval: it is the union of three quadratic inequalities in t (the two end balls and the cylinder
// around the segment's own span), solved in closed form. Returns false when no point is that close
// (or a1 = a2 is not). A zero-length b is a ball.
bool ParametersWithin(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                      const Eigen::Vector3d& b2, double tau, double* t0, double* t1);

// The same for the ball of radius `tau` around c (one quadratic inequality): what ParametersWithin
// returns for b1 = b2 = c.
bool BallParametersWithin(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& c, double tau,
                          double* t0, double* t1);

}  // namespace plucker
