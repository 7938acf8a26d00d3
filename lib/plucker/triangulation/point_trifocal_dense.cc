#include "plucker/triangulation/point_trifocal_dense.h"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "plucker/triangulation/point_problem.h"
#include "plucker/triangulation/point_two_view.h"
#include "plucker/triangulation/trifocal_tensor.h"

namespace plucker {

namespace {

// Floor for noise-free input, where E sits at rounding level (scaled units: 1 ≈ the image size).
constexpr double kDenseAbsoluteTolerance = 1e-26;

}  // namespace

PointTriangulation TriangulatePointTrifocalDense(const std::vector<PointObservation>& views,
                                                 std::vector<Eigen::Vector2d>* corrected) {
  PointProblem problem;
  PointTriangulation result;
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  const int m = problem.num_views;
  if (m == 2) return TriangulatePointTwoView(views, problem, corrected);
  const int triples = m - 2;
  const int rank = 2 * m - 3;

  std::vector<TrifocalTensor> tensors(triples);
  for (int t = 0; t < triples; ++t) {
    tensors[t] = TrifocalTensorFromCameras(problem.cameras[t], problem.cameras[t + 1], problem.cameras[t + 2]);
  }
  std::vector<Eigen::Vector3d> hat = problem.points;
  Eigen::VectorXd tilde = Eigen::VectorXd::Zero(2 * m);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(9 * triples, 2 * m);
  Eigen::VectorXd values(9 * triples);
  TrilinearValues f;
  TrilinearJacobian block;
  double e_prev = std::numeric_limits<double>::infinity();
  double e = 0.0;
  int iteration = 0;
  bool converged = false;
  while (iteration < kCorrectionMaxIterations) {
    ++iteration;
    for (int t = 0; t < triples; ++t) {
      LinearizeTrilinear(tensors[t], hat[t], hat[t + 1], hat[t + 2], &f, &block);
      values.segment<9>(9 * t) = f;
      jac.block<9, 6>(9 * t, 2 * t) = block;
    }
    const Eigen::VectorXd rhs = values + jac * tilde;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& sigma = svd.singularValues();
    if (!(sigma(rank - 1) > 1e-12 * sigma(0))) {
      result.status = PointTriangulationStatus::kDegenerate;
      result.message = "the trilinear constraints have rank below 2M - 3";
      return result;
    }
    tilde = svd.matrixV().leftCols(rank) *
            ((svd.matrixU().leftCols(rank).transpose() * rhs).cwiseQuotient(sigma.head(rank)));
    for (int k = 0; k < m; ++k) hat[k].head<2>() = problem.points[k].head<2>() - tilde.segment<2>(2 * k);
    e = tilde.squaredNorm();
    if (!std::isfinite(e)) break;
    if (CorrectionConverged(e, e_prev, kDenseAbsoluteTolerance)) {
      converged = true;
      break;
    }
    e_prev = e;
  }
  if (!converged) {
    result.status = PointTriangulationStatus::kFailed;
    result.message = "dense trifocal correction did not converge";
    return result;
  }
  FinishPointTriangulation(views, problem, ConsistentPointInNorm(problem, hat), &result);
  result.iterations = iteration;
  result.scaled_error = e;
  if (corrected != nullptr) {
    corrected->resize(m);
    for (int k = 0; k < m; ++k) (*corrected)[k] = hat[k].head<2>() * problem.f0 + problem.image_centers[k];
  }
  return result;
}

PointTriangulation TriangulatePointTrifocalDense(const std::vector<PointObservation>& views) {
  return TriangulatePointTrifocalDense(views, nullptr);
}

}  // namespace plucker
