#include "plucker/triangulation/point_trifocal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/triangulation/point_problem.h"
#include "plucker/triangulation/point_two_view.h"
#include "plucker/triangulation/trifocal_tensor.h"

namespace plucker {

namespace {

constexpr int kMaxIterations = 100;
constexpr double kRelativeTolerance = 1e-12;
// Floor for noise-free input, where E sits at rounding level (scaled units: 1 ≈ the image size).
constexpr double kAbsoluteTolerance = 1e-26;
constexpr int kHalfBandwidth = 6;  // row i of group g meets rows of groups g − 2 … g; see the header
// A pivot of GGᵀ below this fraction of its diagonal means the kept rows are dependent.
constexpr double kPivotTolerance = 1e-13;

using Row6 = Eigen::Matrix<double, 1, 6>;

struct Workspace {
  PointProblem problem;
  std::vector<TrifocalTensor> tensors;
  std::vector<Eigen::Vector3d> hat;        // x̂_k
  Eigen::VectorXd tilde;                   // x̃, 2M
  std::vector<Row6> rows;                  // kept rows of J, 2M − 3
  std::vector<int> row_view;               // first view of each row's triple
  Eigen::VectorXd rhs;                     // kept combinations of F(x̂) + J·x̃
  std::vector<double> band;                // Cholesky factor of GGᵀ, row-major band
  std::vector<double> inv_diag;            // its inverse diagonal
};


// Orthonormalises the columns 4, 5 of the Jacobian (the newest view). False if they are dependent.
bool NewestViewBasis(const TrilinearJacobian& jac, Eigen::Matrix<double, 9, 1>* w0, Eigen::Matrix<double, 9, 1>* w1) {
  const double n0 = jac.col(4).norm();
  if (!(n0 > 0.0)) return false;
  *w0 = jac.col(4) / n0;
  *w1 = jac.col(5) - w0->dot(jac.col(5)) * *w0;
  const double n1 = w1->norm();
  if (!(n1 > 1e-10 * jac.col(5).norm())) return false;
  *w1 /= n1;
  return true;
}

}  // namespace

PointTriangulation TriangulatePointTrifocal(const std::vector<PointObservation>& views,
                                            std::vector<Eigen::Vector2d>* corrected) {
  thread_local Workspace ws;
  PointProblem& problem = ws.problem;
  PointTriangulation result;
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  const int m = problem.num_views;
  if (m == 2) return TriangulatePointTwoView(views, problem, corrected);

  const int triples = m - 2;
  const int n = 2 * m - 3;
  ws.tensors.resize(triples);
  for (int t = 0; t < triples; ++t) {
    ws.tensors[t] = TrifocalTensorFromCameras(problem.cameras[t], problem.cameras[t + 1], problem.cameras[t + 2]);
  }
  ws.hat = problem.points;
  ws.tilde.setZero(2 * m);
  ws.rows.resize(n);
  ws.row_view.resize(n);
  ws.rhs.resize(n);
  ws.band.assign(static_cast<size_t>(n) * (kHalfBandwidth + 1), 0.0);
  ws.inv_diag.resize(n);
  auto band = [&](int i, int j) -> double& { return ws.band[static_cast<size_t>(i) * (kHalfBandwidth + 1) + (i - j)]; };

  double e_prev = std::numeric_limits<double>::infinity();
  double e = 0.0;
  int iteration = 0;
  bool converged = false;
  TrilinearValues values;
  TrilinearJacobian jac;
  Eigen::Matrix<double, 9, 1> w0, w1, w2;
  while (iteration < kMaxIterations) {
    ++iteration;
    // Kept rows G and right-hand side s = W(F + J·x̃), triple by triple.
    int row = 0;
    for (int t = 0; t < triples; ++t) {
      LinearizeTrilinear(ws.tensors[t], ws.hat[t], ws.hat[t + 1], ws.hat[t + 2], &values, &jac);
      const TrilinearValues r = values + jac * ws.tilde.segment<6>(2 * t);
      if (!NewestViewBasis(jac, &w0, &w1)) {
        result.status = PointTriangulationStatus::kDegenerate;
        result.message = "views " + std::to_string(t) + "-" + std::to_string(t + 2) +
                         ": the trilinear constraints do not fix view " + std::to_string(t + 2) +
                         " (point on a baseline?)";
        return result;
      }
      if (t == 0) {
        // The combination orthogonal to w0, w1 with the largest reach into views 0 and 1.
        double best = -1.0;
        for (int c = 0; c < 4; ++c) {
          const Eigen::Matrix<double, 9, 1> v = jac.col(c) - w0.dot(jac.col(c)) * w0 - w1.dot(jac.col(c)) * w1;
          const double norm = v.squaredNorm();
          if (norm > best) {
            best = norm;
            w2 = v;
          }
        }
        if (!(best > 0.0)) {
          result.status = PointTriangulationStatus::kDegenerate;
          result.message = "views 0 and 1: no epipolar constraint (coincident or degenerate cameras)";
          return result;
        }
        w2 /= std::sqrt(best);
        ws.rows[row] = w2.transpose() * jac;
        ws.rhs(row) = w2.dot(r);
        ws.row_view[row++] = t;
      }
      ws.rows[row] = w0.transpose() * jac;
      ws.rhs(row) = w0.dot(r);
      ws.row_view[row++] = t;
      ws.rows[row] = w1.transpose() * jac;
      ws.rhs(row) = w1.dot(r);
      ws.row_view[row++] = t;
    }

    // Banded Cholesky of K = GGᵀ: K(i, j) is the overlap of two rows whose triples start ≤ 2 views apart.
    for (int i = 0; i < n; ++i) {
      const int vi = ws.row_view[i];
      const int j0 = std::max(0, i - kHalfBandwidth);
      for (int j = j0; j <= i; ++j) {
        const int shift = 2 * (vi - ws.row_view[j]);  // column offset of row i within row j's six
        double s = 0.0;
        for (int c = shift; c < 6; ++c) s += ws.rows[i](c - shift) * ws.rows[j](c);
        for (int k = j0; k < j; ++k) s -= band(i, k) * band(j, k);
        if (i == j) {
          const double diag = ws.rows[i].squaredNorm();
          if (!(s > kPivotTolerance * diag)) {
            result.status = PointTriangulationStatus::kDegenerate;
            result.message = "views " + std::to_string(vi) + "-" + std::to_string(vi + 2) +
                             ": dependent trilinear constraints (degenerate camera or point configuration)";
            return result;
          }
          ws.inv_diag[i] = 1.0 / std::sqrt(s);
          band(i, i) = std::sqrt(s);
        } else {
          band(i, j) = s * ws.inv_diag[j];
        }
      }
    }
    // Solve K y = s in place, then Δ = Gᵀy.
    for (int i = 0; i < n; ++i) {
      double s = ws.rhs(i);
      for (int k = std::max(0, i - kHalfBandwidth); k < i; ++k) s -= band(i, k) * ws.rhs(k);
      ws.rhs(i) = s * ws.inv_diag[i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = ws.rhs(i);
      for (int k = i + 1; k <= std::min(n - 1, i + kHalfBandwidth); ++k) s -= band(k, i) * ws.rhs(k);
      ws.rhs(i) = s * ws.inv_diag[i];
    }
    ws.tilde.setZero();
    for (int i = 0; i < n; ++i) ws.tilde.segment<6>(2 * ws.row_view[i]) += ws.rhs(i) * ws.rows[i].transpose();
    for (int k = 0; k < m; ++k) ws.hat[k].head<2>() = problem.points[k].head<2>() - ws.tilde.segment<2>(2 * k);
    e = ws.tilde.squaredNorm();
    if (!std::isfinite(e)) break;
    if (std::abs(e - e_prev) <= kRelativeTolerance * e + kAbsoluteTolerance) {
      converged = true;
      break;
    }
    e_prev = e;
  }
  if (!converged) {
    result.status = PointTriangulationStatus::kFailed;
    result.message = std::isfinite(e) ? "trifocal correction did not converge in " + std::to_string(kMaxIterations) +
                                            " iterations"
                                      : "trifocal correction diverged";
    return result;
  }
  FinishPointTriangulation(views, problem, LinearPointInNorm(problem, ws.hat), &result);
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
