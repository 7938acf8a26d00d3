#pragma once

#include <Eigen/Core>

#include "plucker/geometry/plucker_line.h"
#include "plucker/types.h"

namespace plucker {

// A general projective camera: a 3×4 matrix P = [M | p4] mapping homogeneous world points to
// homogeneous image points, x ∝ P·X. Any scale and sign are allowed and M may have skew (VGG data).
// Pixel coordinates are whatever P produces; plucker's COLMAP layer uses COLMAP's convention (origin at
// the upper-left corner of the image, first pixel centre at (0.5, 0.5)).

// [v]×, the cross-product matrix: [v]×·w = v × w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

// cof(M) = det(M)·M⁻ᵀ, computed from cross products of M's columns (defined for singular M too).
Eigen::Matrix3d Cofactor(const Eigen::Matrix3d& M);

// The 3×6 line projection matrix of P (Plücker order (m; d)):
//   l = [cof(M) , [p4]× M] · L,   cof(M) = det(M)·M⁻ᵀ (the cofactor matrix, defined for singular M too)
// so that for a line through finite points X, Y the image line is l = (P·X) × (P·Y).
Matrix36d LineProjectionMatrix(const Matrix34d& P);

// The camera centre: the right null vector of P, as a homogeneous 4-vector (the signed 3×3 minors of P).
Eigen::Vector4d CameraCenterHomogeneous(const Matrix34d& P);

// The finite camera centre (requires det(M) ≠ 0).
Eigen::Vector3d CameraCenter(const Matrix34d& P);

// Image of a world point, dehomogenised.
Eigen::Vector2d ProjectPoint(const Matrix34d& P, const Eigen::Vector3d& point);

// Image line of a 3D line, normalised so that (a, b) is a unit normal: then lᵀ(x, y, 1) is the
// signed perpendicular distance in the image's units.
Eigen::Vector3d ProjectLine(const Matrix34d& P, const PluckerLine& line);

}  // namespace plucker
