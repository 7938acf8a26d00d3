#pragma once

// The orthonormal representation of 3D lines (Bartoli & Sturm 2005) as a Ceres manifold.
//
// A unit Plücker line L = (m; d) (moment first, plucker/geometry/plucker_line.h) is written
//   m = cos θ · U e₁,   d = sin θ · U e₂,      U = [m/|m|, d/|d|, m×d/|m×d|] ∈ SO(3),
//   W = [cos θ  −sin θ; sin θ  cos θ] ∈ SO(2),  (cos θ, sin θ) = (|m|, |d|),
// and a step δ ∈ R⁴ updates it as U ← U·exp([δ₁₋₃]ₓ), W ← W·R(δ₄), i.e. θ ← θ + δ₄.
//
// Ambient representation: **quaternion + angle**, x = (q_w, q_x, q_y, q_z, θ), q the unit quaternion of
// U (Hamilton, w first, as Ceres and COLMAP), θ the angle of W. Why not the unit Plücker 6-vector:
//  - At m = 0 (a line through the origin) U is not determined by L (any rotation about d fits), so a
//    Plus on the 6-vector must pick U from L, and no choice is continuous there. Worse, the update
//    above has an intrinsic rank drop at m = 0: with θ = π/2, dL/dδ₂ = 0 (rotating U about the line's
//    own direction does nothing) and the moment can only move along U e₁. On the 6-vector the
//    PlusJacobian would have rank 3, so Minus∘Plus = id cannot hold and Ceres' checks fail there.
//  - Carrying U itself makes the ambient space the Lie group S³ × R (a double cover of SO(3) × SO(2)):
//    Plus, Minus and their Jacobians are smooth everywhere, including m = 0 and d = 0, and the Ceres
//    manifold invariants hold at every point (tests/orthonormal_line_manifold_test.cc).
//  What remains at m = 0 (and d = 0) is a property of the Bartoli–Sturm update, not of the manifold:
//  the cost's Jacobian with respect to δ₂ vanishes, so the problem is locally rank 3 there. plucker's
//  users avoid it by choosing the frame in which the line is parameterised (LineAnchor in
//  cost_functions.h): ML triangulation and the bundle adjuster place each line's initial estimate at
//  distance 1 from that frame's origin, θ = π/4, as far from both singular sets as possible.
// θ is carried as a real number (not wrapped): the line depends on it only through cos θ and sin θ,
// and not wrapping keeps Plus(x, Minus(y, x)) = y exact in the ambient space.
// L and −L are the same line; (U, θ) and (U·diag(−1, −1, 1), θ) give L and −L.
//
// Example (a line block in someone else's problem):
//   double line[5];
//   plucker::PluckerToOrthonormal(plucker_line.coords(), line);
//   problem.AddParameterBlock(line, 5, new plucker::OrthonormalLineManifold);
//   ...  // add residuals, solve
//   plucker::PluckerLine refined(plucker::OrthonormalToPluckerVector(line));

#include <ceres/manifold.h>

#include <cmath>

#include "plucker/types.h"

namespace plucker {

constexpr int kOrthonormalLineAmbientSize = 5;
constexpr int kOrthonormalLineTangentSize = 4;

// L = (cos θ · U e₁; sin θ · U e₂) from x = (q_w, q_x, q_y, q_z, θ). Unit norm; q need not be unit (it is
// normalised on the fly). Templated so that cost functors can differentiate it with ceres::Jet.
template <typename T>
void OrthonormalToPlucker(const T* x, T* line) {
  using std::cos;
  using std::sin;
  const T& w = x[0];
  const T& a = x[1];
  const T& b = x[2];
  const T& c = x[3];
  const T inv_norm2 = T(1) / (w * w + a * a + b * b + c * c);
  const T cos_t = cos(x[4]) * inv_norm2;
  const T sin_t = sin(x[4]) * inv_norm2;
  // First two columns of the rotation matrix of q (times |q|²).
  line[0] = cos_t * (w * w + a * a - b * b - c * c);
  line[1] = cos_t * (T(2) * (a * b + w * c));
  line[2] = cos_t * (T(2) * (a * c - w * b));
  line[3] = sin_t * (T(2) * (a * b - w * c));
  line[4] = sin_t * (w * w - a * a + b * b - c * c);
  line[5] = sin_t * (T(2) * (b * c + w * a));
}

inline Vector6d OrthonormalToPluckerVector(const double* x) {
  Vector6d line;
  OrthonormalToPlucker(x, line.data());
  return line;
}

// The orthonormal representation of a Plücker line of any norm and sign (normalised first; a slightly
// non-Klein input is projected: d is kept, m's component along d is dropped). Where U is not determined
// (m = 0 or d = 0) the free column is completed deterministically. False (x untouched) for a zero or
// non-finite input.
bool PluckerToOrthonormal(const Vector6d& line, double* x);

class OrthonormalLineManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return kOrthonormalLineAmbientSize; }
  int TangentSize() const override { return kOrthonormalLineTangentSize; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  // 5×4, row-major.
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  // 4×5, row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace plucker
