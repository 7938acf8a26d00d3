#include "plucker/triangulation/point_trifocal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/triangulation/point_problem.h"
#include "plucker/triangulation/point_two_view.h"
#include "plucker/triangulation/trifocal_tensor.h"

namespace plucker {

namespace {

// Floor for noise-free input, where E sits at rounding level (scaled units: 1 ≈ the image size).
constexpr double kAbsoluteTolerance = 1e-26;
// A pivot of GGᵀ below this fraction of its diagonal means the kept rows are dependent.
constexpr double kPivotTolerance = 1e-13;

using Row6 = Eigen::Matrix<double, 1, 6>;
using Rows2x6 = Eigen::Matrix<double, 2, 6>;

// Per triple κ: its two kept rows H_κ (support: views κ … κ+2), and the block Cholesky factor of
// HHᵀ, block pentadiagonal with 2×2 blocks (H_κ meets H_{κ−1} in 4 columns and H_{κ−2} in 2).
struct TripleBlock {
  Rows2x6 rows;
  Eigen::Matrix2d diag_inv;  // L_κκ⁻¹
  Eigen::Matrix2d lower1;    // L_{κ,κ−1}
  Eigen::Matrix2d lower2;    // L_{κ,κ−2}
  Eigen::Matrix2d rhs;       // columns: s_κ and H_κ·eᵀ, then the solutions
};

struct Workspace {
  PointProblem problem;
  std::vector<TrifocalTensor> tensors;
  std::vector<Eigen::Vector3d> hat;  // x̂_k
  Eigen::VectorXd tilde;             // x̃, 2M
  std::vector<TripleBlock> blocks;
};

// Orthonormalises the columns 4, 5 of the Jacobian (the newest view) into w, with wᵀ·(columns 4, 5) =
// r (upper triangular, Gram–Schmidt). False if they are dependent.
bool NewestViewBasis(const TrilinearJacobian4& jac, Eigen::Matrix<double, 4, 2>* w, Eigen::Matrix2d* r) {
  // Reciprocals once: a division per element would dominate this function.
  const double n0 = jac.col(4).norm();
  if (!(n0 > 0.0)) return false;
  w->col(0) = jac.col(4) * (1.0 / n0);
  const double r01 = w->col(0).dot(jac.col(5));
  w->col(1) = jac.col(5) - r01 * w->col(0);
  const double n1 = w->col(1).norm();
  if (!(n1 > 1e-10 * jac.col(5).norm())) return false;
  w->col(1) *= 1.0 / n1;
  *r << n0, r01, 0.0, n1;
  return true;
}

// Lower Cholesky factor of a 2×2 SPD matrix, returned inverted. False if not positive definite
// (relative to the diagonal `scale`).
bool InverseCholesky2(const Eigen::Matrix2d& k, double scale0, double scale1, Eigen::Matrix2d* inv) {
  if (!(k(0, 0) > kPivotTolerance * scale0)) return false;
  const double inv00 = 1.0 / std::sqrt(k(0, 0));
  const double l10 = k(1, 0) * inv00;
  const double d = k(1, 1) - l10 * l10;
  if (!(d > kPivotTolerance * scale1)) return false;
  const double inv11 = 1.0 / std::sqrt(d);
  *inv << inv00, 0.0, -l10 * inv00 * inv11, inv11;
  return true;
}

}  // namespace

PointTriangulation TriangulatePointTrifocal(const std::vector<PointObservation>& views,
                                            std::vector<Eigen::Vector2d>* corrected) {
  thread_local Workspace tls_workspace;
  Workspace& ws = tls_workspace;  // one TLS lookup (the core is built position-independent)
  PointProblem& problem = ws.problem;
  PointTriangulation result;
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  const int m = problem.num_views;
  if (m == 2) return TriangulatePointTwoView(views, problem, corrected);

  const int triples = m - 2;
  ws.tensors.resize(triples);
  for (int t = 0; t < triples; ++t) {
    ws.tensors[t] = TrifocalTensorFromCameras(problem.cameras[t], problem.cameras[t + 1], problem.cameras[t + 2]);
  }
  ws.hat = problem.points;
  ws.tilde.setZero(2 * m);
  ws.blocks.resize(triples);

  auto degenerate = [&](int t, const char* what) {
    result.status = PointTriangulationStatus::kDegenerate;
    result.message = "views " + std::to_string(t) + "-" + std::to_string(t + 2) + ": " + what;
    return result;
  };

  double e_prev = std::numeric_limits<double>::infinity();
  double e = 0.0;
  int iteration = 0;
  bool converged = false;
  TrilinearValues4 values;
  TrilinearJacobian4 jac;
  Eigen::Matrix<double, 4, 2> w;
  Eigen::Matrix2d w_r;
  Eigen::Matrix<double, 4, 1> w2;
  Row6 epipolar = Row6::Zero();  // the extra row e of triple 0 (views 0 and 1)
  double epipolar_rhs = 0.0;     // its right-hand side
  while (iteration < kCorrectionMaxIterations) {
    ++iteration;
    // Kept rows and right-hand sides W(F + J·x̃), and the block Cholesky of HHᵀ, triple by triple.
    for (int t = 0; t < triples; ++t) {
      TripleBlock& b = ws.blocks[t];
      LinearizeTrilinear4(ws.tensors[t], ws.hat[t], ws.hat[t + 1], ws.hat[t + 2], &values, &jac);
      // Right-hand sides w·(F + J·x̃) = w·F + (wᵀJ)·x̃, without forming J·x̃.
      const Eigen::Matrix<double, 6, 1> tilde6 = ws.tilde.segment<6>(2 * t);
      if (!NewestViewBasis(jac, &w, &w_r)) {
        return degenerate(t, "the trilinear constraints do not fix the last view (point on a baseline?)");
      }
      if (t == 0) {
        // The combination orthogonal to w with the largest reach into views 0 and 1.
        double best = -1.0;
        for (int c = 0; c < 4; ++c) {
          const Eigen::Matrix<double, 4, 1> v = jac.col(c) - w * (w.transpose() * jac.col(c));
          const double norm = v.squaredNorm();
          if (norm > best) {
            best = norm;
            w2 = v;
          }
        }
        if (!(best > 0.0)) return degenerate(0, "no epipolar constraint between the first two views");
        w2 /= std::sqrt(best);
        epipolar = w2.transpose() * jac;
        epipolar_rhs = w2.dot(values) + epipolar.dot(tilde6.transpose());
      }
      b.rows.leftCols<4>().noalias() = w.transpose().lazyProduct(jac.leftCols<4>());
      b.rows.rightCols<2>() = w_r;
      b.rhs.col(0) = b.rows * tilde6;
      b.rhs.col(0).noalias() += w.transpose() * values;
      // H_κ·eᵀ: e lives on views 0 … 2, i.e. columns 0 … 5 − 2κ of H_κ's six.
      if (t == 0) {
        b.rhs.col(1) = b.rows * epipolar.transpose();
      } else if (t <= 2) {
        const int overlap = 6 - 2 * t;
        b.rhs.col(1) = b.rows.leftCols(overlap) * epipolar.tail(overlap).transpose();
      } else {
        b.rhs.col(1).setZero();
      }

      // K_κκ − L_{κ,κ−2}L_{κ,κ−2}ᵀ − L_{κ,κ−1}L_{κ,κ−1}ᵀ, with L_{κ,κ−j} = (K_{κ,κ−j} − …)·L_{κ−j,κ−j}⁻ᵀ.
      Eigen::Matrix2d k = b.rows * b.rows.transpose();
      if (t >= 2) {
        const TripleBlock& b2 = ws.blocks[t - 2];
        b.lower2 = (b.rows.leftCols<2>() * b2.rows.rightCols<2>().transpose()) * b2.diag_inv.transpose();
        k.noalias() -= b.lower2 * b.lower2.transpose();
      }
      if (t >= 1) {
        const TripleBlock& b1 = ws.blocks[t - 1];
        Eigen::Matrix2d k1 = b.rows.leftCols<4>() * b1.rows.rightCols<4>().transpose();
        if (t >= 2) k1.noalias() -= b.lower2 * b1.lower1.transpose();
        b.lower1 = k1 * b1.diag_inv.transpose();
        k.noalias() -= b.lower1 * b.lower1.transpose();
      }
      if (!InverseCholesky2(k, b.rows.row(0).squaredNorm(), b.rows.row(1).squaredNorm(), &b.diag_inv)) {
        return degenerate(t, "dependent trilinear constraints (degenerate camera or point configuration)");
      }
      // Forward substitution, both right-hand sides.
      if (t >= 2) b.rhs.noalias() -= b.lower2 * ws.blocks[t - 2].rhs;
      if (t >= 1) b.rhs.noalias() -= b.lower1 * ws.blocks[t - 1].rhs;
      b.rhs = b.diag_inv * b.rhs;
    }
    // Back substitution: columns become u = (HHᵀ)⁻¹s_H and v = (HHᵀ)⁻¹He ᵀ.
    for (int t = triples - 1; t >= 0; --t) {
      TripleBlock& b = ws.blocks[t];
      if (t + 1 < triples) b.rhs.noalias() -= ws.blocks[t + 1].lower1.transpose() * ws.blocks[t + 1].rhs;
      if (t + 2 < triples) b.rhs.noalias() -= ws.blocks[t + 2].lower2.transpose() * ws.blocks[t + 2].rhs;
      b.rhs = b.diag_inv.transpose() * b.rhs;
    }
    // The epipolar row by its Schur complement: y_e = (s_e − eHᵀu)/(eeᵀ − eHᵀv), y_H = u − v·y_e.
    // eHᵀ·(·) needs only the triples that touch views 0 … 2.
    Eigen::Vector2d ehu_ehv = Eigen::Vector2d::Zero();
    for (int t = 0; t < std::min(triples, 3); ++t) {
      const int overlap = 6 - 2 * t;
      const Eigen::Vector2d he = ws.blocks[t].rows.leftCols(overlap) * epipolar.tail(overlap).transpose();  // H_κ eᵀ
      ehu_ehv += ws.blocks[t].rhs.transpose() * he;
    }
    const double schur = epipolar.squaredNorm() - ehu_ehv(1);
    if (!(schur > kPivotTolerance * epipolar.squaredNorm())) {
      return degenerate(0, "the epipolar constraint of the first two views depends on the others");
    }
    const double y_e = (epipolar_rhs - ehu_ehv(0)) / schur;
    // Δ = eᵀy_e + Σ H_κᵀ y_κ.
    ws.tilde.setZero();
    ws.tilde.head<6>() = y_e * epipolar.transpose();
    for (int t = 0; t < triples; ++t) {
      const Eigen::Vector2d y = ws.blocks[t].rhs.col(0) - y_e * ws.blocks[t].rhs.col(1);
      ws.tilde.segment<6>(2 * t).noalias() += ws.blocks[t].rows.transpose() * y;
    }
    for (int k = 0; k < m; ++k) ws.hat[k].head<2>() = problem.points[k].head<2>() - ws.tilde.segment<2>(2 * k);
    e = ws.tilde.squaredNorm();
    if (!std::isfinite(e)) break;
    if (CorrectionConverged(e, e_prev, kAbsoluteTolerance)) {
      converged = true;
      break;
    }
    e_prev = e;
  }
  if (!converged) {
    result.status = PointTriangulationStatus::kFailed;
    result.message = std::isfinite(e) ? "trifocal correction did not converge in " +
                                            std::to_string(kCorrectionMaxIterations) + " iterations"
                                      : "trifocal correction diverged";
    return result;
  }
  FinishPointTriangulation(views, problem, ConsistentPointInNorm(problem, ws.hat), &result);
  result.iterations = iteration;
  result.scaled_error = e;
  if (corrected != nullptr) {
    corrected->resize(m);
    for (int k = 0; k < m; ++k) (*corrected)[k] = ws.hat[k].head<2>() * problem.f0 + problem.image_centers[k];
  }
  return result;
}

PointTriangulation TriangulatePointTrifocal(const std::vector<PointObservation>& views) {
  return TriangulatePointTrifocal(views, nullptr);
}

}  // namespace plucker
