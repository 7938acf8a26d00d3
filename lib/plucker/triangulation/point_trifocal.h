#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

// Multiview optimal correction (Kanatani, Sugaya & Niitsuma 2010, §6): the orthogonal projection of the
// joint observation p = x₀ ⊕ … ⊕ x_{M−1} (scaled coordinates, only the first two components free) onto
// the 3-dimensional manifold S cut out by the trilinear constraints of the consecutive triples
// (κ, κ+1, κ+2). One iteration, always projecting from the observations (the paper's Fig. 2):
//   x̂ ← x − J⁺(F(x̂) + J·x̃),  x̃ = x − x̂,  E = Σ|x̃|²,
// until E changes by less than 1e-12 relative; then X is the linear solution from the (consistent)
// corrected points. M = 2 falls back to the two-view correction (point_two_view.h).
//
// Banded solve (beyond the paper, whose dense pseudoinverse costs O(M³)). Per triple we linearise the
// four independent constraints T_pq, p, q ∈ {1, 2} (equivalent to all nine since the third components
// are 1; see LinearizeTrilinear4) and keep 2M − 3 independent combinations, chosen from the Jacobian
// at the current x̂:
//   - triple κ: the two combinations w = orthonormal basis of the columns of ∂F_κ/∂x̂_{κ+2} (the
//     constraints that move the newest view); their 2×2 block in view κ+2 is invertible and no earlier
//     triple touches view κ+2, so they are independent of everything before;
//   - triple 0 also keeps one combination orthogonal to those two (it does not involve view 2: the
//     epipolar constraint of views 0 and 1), giving 3 + 2(M − 3) = 2M − 3 rows.
// Every kept row is a combination of rows of J, so on S they span J's row space, the normal space of
// S: the fixed point x̃ ⊥ T(S), F(x̂) = 0 is the one of the truncated pseudoinverse J⁺_{2M−3}. Off S the
// intermediate iterates differ; the converged points agree (checked against point_trifocal_dense.h,
// which uses all nine constraints and the dense truncated SVD, as the paper).
// The minimum-norm step Δ = Gᵀ(GGᵀ)⁻¹s: the 2(M − 2) rows H of the triples give HHᵀ block pentadiagonal
// with 2×2 blocks (block Cholesky), the epipolar row e of views 0, 1 enters by its Schur complement:
// O(M) per iteration.
PointTriangulation TriangulatePointTrifocal(const std::vector<PointObservation>& views);

// The same; `corrected` receives the corrected points x̂_k in pixels.
PointTriangulation TriangulatePointTrifocal(const std::vector<PointObservation>& views,
                                            std::vector<Eigen::Vector2d>* corrected);

}  // namespace plucker
