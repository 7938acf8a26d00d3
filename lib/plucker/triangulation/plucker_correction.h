#pragma once

#include "plucker/types.h"

namespace plucker {

// Plücker corrections: the nearest point on the Klein quadric LᵀKL = 0 to an arbitrary 6-vector.
// Input and output use the (m; d) = (u; v) order.

// Wu et al. (2015), Proposition 1: the nearest unit Klein point to a unit vector L̄ = (ū; v̄),
//   L* = ½ ( a/|a| + b/|b| ; a/|a| − b/|b| ),  a = ū + v̄, b = ū − v̄        (Eq. 18a)
// When ū = ±v̄ (a or b vanishes) the nearest point is not unique (Eq. 18b); plucker returns the member
// of that family with |u| = |v|, built from a fixed axis so the result is deterministic. Never NaN for a
// finite nonzero input. The input need not be normalised (it is normalised first).
Vector6d LinaCorrection(const Vector6d& l_bar);

// Bartoli & Sturm (2005): the SVD correction. Writes C = [ū v̄] (3×2) = UΣVᵀ and finds the matrix with
// orthogonal columns nearest to C in the Frobenius norm: C' = U·W·diag(x, y) with W ∈ SO(2) maximising
// (w₁ᵀz₁)² + (w₂ᵀz₂)², Z = ΣVᵀ = [z₁ z₂]. Returned at unit norm. An independent route to the same line as
// LinaCorrection (Lemma 1).
Vector6d SvdCorrection(const Vector6d& l_bar);

}  // namespace plucker
