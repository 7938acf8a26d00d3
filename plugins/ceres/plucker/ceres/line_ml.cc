#include "plucker/ceres/line_ml.h"

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/line_opta.h"

namespace plucker {

LineMlResult RefineLineMl(const std::vector<LineObservation>& views, const LineMlOptions& options) {
  LineMlResult result;
  AlgebraicLineProblem problem;
  result.start.status = BuildAlgebraicLineProblem(views, options.triangulation, &problem, &result.start.message);
  if (result.start.status != TriangulationStatus::kOk) {
    result.triangulation = result.start;
    return result;
  }
  result.start = TriangulateLineOpta(views, options.triangulation);  // the two-view solution with two views
  if (result.start.ok() && options.start.has_value()) {
    result.start = MakeLineTriangulation(problem, problem.ToNormalized(*options.start).coords());
  }
  result.triangulation = result.start;
  if (!result.start.ok()) return result;

  // Frame: X_world = scale·(X_anchor + anchor_origin) + center, X_norm = X_anchor + anchor_origin.
  const PluckerLine start_in_norm = problem.ToNormalized(result.start.line);
  const LineAnchor anchor = MakeLineAnchor(start_in_norm, 1.0);
  const PluckerLine start_in_anchor = LineInAnchorFrame(start_in_norm, anchor);
  Eigen::Matrix4d world_from_anchor = Eigen::Matrix4d::Identity();
  world_from_anchor.topLeftCorner<3, 3>() *= problem.scale;
  world_from_anchor.topRightCorner<3, 1>() = problem.scale * anchor.origin + problem.center;

  double x[kOrthonormalLineAmbientSize];
  if (!PluckerToOrthonormal(start_in_anchor.coords(), x)) return result;
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ceres_problem.AddParameterBlock(x, kOrthonormalLineAmbientSize, new OrthonormalLineManifold);
  for (const LineObservation& view : views) {
    const Matrix36d line_projection = LineProjectionMatrix(view.P * world_from_anchor);
    for (const Eigen::Vector2d& point : view.points) {
      ceres_problem.AddResidualBlock(GeneralCameraLineCost::Create(line_projection, point), nullptr, x);
      ++result.num_residuals;
    }
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &ceres_problem, &summary);
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.initial_cost;
  if (!summary.IsSolutionUsable() || !(summary.final_cost <= summary.initial_cost)) return result;

  const PluckerLine refined_in_norm = LineInWorldFrame(PluckerLine(OrthonormalToPluckerVector(x)), anchor);
  LineTriangulation refined = MakeLineTriangulation(problem, refined_in_norm.coords());
  if (!refined.ok()) return result;
  refined.iterations = static_cast<int>(summary.iterations.size()) - 1;
  refined.note = result.start.note;
  result.final_cost = summary.final_cost;
  result.triangulation = refined;
  return result;
}

LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views) {
  return RefineLineMl(views).triangulation;
}

LineTriangulator FindLineTriangulatorWithCeres(const std::string& name) {
  if (name == "ml") return &TriangulateLineMl;
  return FindLineTriangulator(name);
}

std::vector<std::string> LineTriangulatorNamesWithCeres() {
  std::vector<std::string> names = LineTriangulatorNames();
  names.push_back("ml");
  return names;
}

}  // namespace plucker
