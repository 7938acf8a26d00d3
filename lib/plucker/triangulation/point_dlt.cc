#include "plucker/triangulation/point_dlt.h"

#include "plucker/triangulation/point_problem.h"

namespace plucker {

PointTriangulation TriangulatePointDlt(const std::vector<PointObservation>& views) {
  thread_local PointProblem problem;
  PointTriangulation result;
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  FinishPointTriangulation(views, problem, LinearPointInNorm(problem, problem.points), &result);
  result.scaled_error = result.squared_error / (problem.f0 * problem.f0);
  return result;
}

}  // namespace plucker
