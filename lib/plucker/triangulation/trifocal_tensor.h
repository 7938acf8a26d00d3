#pragma once

#include <Eigen/Core>
#include <array>

#include "plucker/types.h"

namespace plucker {

// T[i](q, r) = T_i^{qr} (Hartley & Zisserman's index placement): for a point x in the first view and
// lines l', l'' through its matches in the second and third, x^i l'_q l''_r T_i^{qr} = 0.
using TrifocalTensor = std::array<Eigen::Matrix3d, 3>;

// HZ Eq. (17.12): T_i^{qr} = (−1)^{i+1} det[~a^i; b^q; c^r], ~a^i = A without row i, b^q and c^r rows of B
// and C. Valid for general cameras (no canonical form A = [I | 0] needed, so no re-normalisation).
TrifocalTensor TrifocalTensorFromCameras(const Matrix34d& a, const Matrix34d& b, const Matrix34d& c);

// HZ Eq. (17.3): F with x_bᵀ·F·x_a = 0 for matching points x_a (camera a) and x_b (camera b).
Eigen::Matrix3d FundamentalFromCameras(const Matrix34d& a, const Matrix34d& b);

// The trilinear constraint of Kanatani et al. (2010), Eq. (19):
//   T_pq = ε_ljp ε_mkq T_i^{lm} x^i y^j z^k   (= ([y]×ᵀ (Σ_i x^i T_i) [z]×)_pq),
// zero for all p, q iff the three lines of sight meet (away from degenerate configurations).
// Evaluated by the 12-term contraction of Eq. (34), with the sum over i hoisted out of the nine
// (p, q) entries: 27 products for Σ x^i T_i, then 4 per entry, instead of 243 per entry.
Eigen::Matrix3d TrilinearConstraint(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                    const Eigen::Vector3d& z);

// The same contraction with the first factor already summed: A = Σ_i x^i T_i.
Eigen::Matrix3d TrilinearConstraintContracted(const Eigen::Matrix3d& a, const Eigen::Vector3d& y,
                                              const Eigen::Vector3d& z);

// The literal 243-term sum of Eq. (33), kept as the reference that Eq. (34) is checked against.
Eigen::Matrix3d TrilinearConstraintNaive(const TrifocalTensor& t, const Eigen::Vector3d& x, const Eigen::Vector3d& y,
                                         const Eigen::Vector3d& z);

}  // namespace plucker

namespace plucker {

using TrilinearValues = Eigen::Matrix<double, 9, 1>;
using TrilinearJacobian = Eigen::Matrix<double, 9, 6>;

// The nine trilinear constraints T_pq (entry 3p + q) at the scaled points a, b, c of three views and
// their Jacobian with respect to the six free coordinates (a1, a2, b1, b2, c1, c2): the third
// components are fixed at 1 (P_k = diag(1, 1, 0)). T_pq is trilinear, so each column is the
// constraint with one factor replaced by a unit vector.
void LinearizeTrilinear(const TrifocalTensor& t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, TrilinearValues* values, TrilinearJacobian* jacobian);

}  // namespace plucker

namespace plucker {

using TrilinearValues4 = Eigen::Matrix<double, 4, 1>;
using TrilinearJacobian4 = Eigen::Matrix<double, 4, 6>;

// The four constraints T_pq with p, q ∈ {1, 2} (entry 2p + q, 0-based) and their Jacobian, as
// LinearizeTrilinear. They are independent and equivalent to all nine whenever the third components of
// b and c are non-zero (always, in scaled coordinates): Y = [b]×ᵀA[c]× satisfies bᵀY = 0 and Yc = 0
// identically, so its third row and column follow from the top-left 2×2 block.
void LinearizeTrilinear4(const TrifocalTensor& t, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, TrilinearValues4* values, TrilinearJacobian4* jacobian);

}  // namespace plucker
