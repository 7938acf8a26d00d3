#pragma once

#include "plucker/geometry/plucker_line.h"

namespace plucker {

// Distances between 3D lines (Wu et al. 2015, Section 5 and Appendices I–II). Inputs are lines in
// Plücker coordinates (m; d) of any norm and sign; each function normalises to the unit Klein quadric
// K(1) (snapping a slightly non-Klein input to its nearest Klein point) and takes the minimum over the
// two signs ±L', so all three are sign invariant. None is invariant to the world frame: the paper's
// Table 4 is computed in the frame as given.

// d_E = min(|L − L'|, |L + L'|).
double EuclideanLineDistance(const PluckerLine& a, const PluckerLine& b);

// d_o (Eqs. 71–77): the angular distance on SO(3) × SO(2) between the orthogonal representations
//   R = [u/|u|, v/|v|, u×v/|u×v|],  W = [|u| −|v|; |v| |u|]
// with Eq. (75) for lines through the origin (u = 0: R = 2vvᵀ − I, W = rotation by π/2) and lines at
// infinity (v = 0: R = 2uuᵀ − I, W = I).
double OrthogonalLineDistance(const PluckerLine& a, const PluckerLine& b);

// d_QR (Eqs. 79, 97–98): the length on the unit sphere of R⁶ of the Klein projection of the chord
// between L and ±L'. Evaluated by adaptive Gauss–Kronrod quadrature of Eq. (97) to 1e-12 (absolute);
// by the closed form arccos(LᵀL') of Eq. (80) when the lines are coplanar (LᵀKL' = 0).
double QuasiRiemannianLineDistance(const PluckerLine& a, const PluckerLine& b);

}  // namespace plucker
