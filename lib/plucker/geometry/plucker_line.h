#pragma once

#include <Eigen/Core>
#include <utility>

#include "plucker/types.h"

namespace plucker {

// A 3D line in Plücker coordinates.
//
// Convention (Wu et al. 2015, Eq. 1): for two homogeneous points X = (x; x4), Y = (y; y4) on the line,
//   L = (m; d) = (x × y ; x4·y − y4·x)          — moment first, then direction.
// For finite points (x4 = y4 = 1): d = y − x and m = x × y = x × d, so m is the moment of the line
// about the world origin. The Klein constraint is mᵀd = 0 (LᵀKL = 0 with K = [0 I; I 0]).
// L and −L (and every nonzero multiple) are the same line; the canonical form used throughout plucker
// is unit norm |L| = 1, sign left as it comes. Functions that compare lines are sign invariant.
// Lines at infinity have d = 0; lines through the origin have m = 0.
class PluckerLine {
 public:
  PluckerLine() = default;
  // Takes the coordinates as given (no normalisation): use Normalized() for the canonical form.
  explicit PluckerLine(const Vector6d& coords) : coords_(coords) {}

  static PluckerLine FromPoints(const Eigen::Vector3d& x, const Eigen::Vector3d& y);
  static PluckerLine FromHomogeneousPoints(const Eigen::Vector4d& x, const Eigen::Vector4d& y);
  // The line where two planes (aᵀX = 0 for homogeneous X) meet.
  static PluckerLine FromPlanes(const Eigen::Vector4d& plane_a, const Eigen::Vector4d& plane_b);
  // A finite line through `point` with direction `direction`.
  static PluckerLine FromPointDirection(const Eigen::Vector3d& point, const Eigen::Vector3d& direction);

  const Vector6d& coords() const { return coords_; }
  Eigen::Vector3d moment() const { return coords_.head<3>(); }
  Eigen::Vector3d direction() const { return coords_.tail<3>(); }

  PluckerLine Normalized() const { return PluckerLine(coords_.normalized()); }
  // mᵀd relative to |L|² (zero on a line; scale free, so meaningful for any representative).
  double KleinResidual() const;
  bool IsFinite() const { return coords_.allFinite(); }

  // The point of the line closest to the origin (requires a finite line, d ≠ 0).
  Eigen::Vector3d PointClosestToOrigin() const;
  // Unit direction (requires d ≠ 0).
  Eigen::Vector3d UnitDirection() const { return direction().normalized(); }

  // This line, with its sign flipped if needed so that Lᵀ·reference ≥ 0.
  PluckerLine SignAlignedTo(const PluckerLine& reference) const;

 private:
  Vector6d coords_ = Vector6d::Zero();
};

// The Klein form LᵀKL' = m·d' + d·m' : zero exactly when the two lines are coplanar (meet or parallel).
double KleinForm(const Vector6d& a, const Vector6d& b);

// The closest points of two finite lines (first on `a`, second on `b`). For parallel lines any pair of
// opposite points is closest; the one through a's point closest to the origin is returned.
std::pair<Eigen::Vector3d, Eigen::Vector3d> ClosestPoints(const PluckerLine& a, const PluckerLine& b);
// Euclidean distance between two finite lines.
double LineDistance(const PluckerLine& a, const PluckerLine& b);
// Angle between the directions of two finite lines, in [0, π/2] radians.
double LineAngle(const PluckerLine& a, const PluckerLine& b);

// The Plücker coordinates of a line after the points move by X' = s·X + c (a similarity without rotation,
// the normalising transform used by the triangulators). Returned at unit norm.
PluckerLine TransformLine(const PluckerLine& line, double scale, const Eigen::Vector3d& translation);
// The same for a similarity with rotation, X' = s·R·X + t (e.g. a pose cam_from_world with s = 1):
// L' = (s·R·m + t × R·d ; R·d), returned at unit norm. `rotation` must be a rotation matrix.
PluckerLine TransformLine(const PluckerLine& line, const Eigen::Matrix3d& rotation, double scale,
                          const Eigen::Vector3d& translation);

}  // namespace plucker
