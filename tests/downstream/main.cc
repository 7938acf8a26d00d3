// A downstream pipeline with its own ceres::Problem adds one plucker line (orthonormal manifold) and a
// few line reprojection residuals, solves, and checks that the line comes back. Exit code 0 on success.
#include <ceres/ceres.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/geometry/plucker_line.h"

int main() {
  using plucker::colmap::PinholeCameraModel;
  // The pipeline's own parameter blocks: four posed pinhole cameras on a circle, looking at the origin.
  struct Pose {
    double rotation[4];  // cam_from_world, w x y z
    double translation[3];
  };
  std::vector<Pose> poses(4);
  double intrinsics[4] = {500.0, 500.0, 320.0, 240.0};
  for (int i = 0; i < 4; ++i) {
    const double angle = 0.4 * i;
    // Rotation about the world y axis by −angle, camera 6 units away.
    poses[i] = {{std::cos(-angle / 2), 0.0, std::sin(-angle / 2), 0.0}, {0.0, 0.0, 6.0}};
  }
  // The true line and its observed segments (endpoints projected, plus a little noise).
  const Eigen::Vector3d a(-1.0, 0.3, 0.2), b(1.0, -0.2, -0.4);
  const plucker::PluckerLine truth = plucker::PluckerLine::FromPoints(a, b).Normalized();
  auto project = [&](const Pose& pose, const Eigen::Vector3d& x) {
    double p[3];
    ceres::UnitQuaternionRotatePoint(pose.rotation, x.data(), p);
    for (int k = 0; k < 3; ++k) p[k] += pose.translation[k];
    double u, v;
    PinholeCameraModel::ImgFromCam(intrinsics, p[0], p[1], p[2], &u, &v);
    return Eigen::Vector2d(u, v);
  };

  ceres::Problem problem;
  // plucker's line block: start from a perturbed line.
  const plucker::PluckerLine start =
      plucker::PluckerLine::FromPoints(a + Eigen::Vector3d(0.05, -0.03, 0.02), b + Eigen::Vector3d(-0.04, 0.05, 0.03));
  double line[plucker::kOrthonormalLineAmbientSize];
  if (!plucker::PluckerToOrthonormal(start.coords(), line)) return 1;
  problem.AddParameterBlock(line, plucker::kOrthonormalLineAmbientSize, new plucker::OrthonormalLineManifold);
  for (Pose& pose : poses) {
    const Eigen::Vector2d p1 = project(pose, a) + Eigen::Vector2d(0.2, -0.1);
    const Eigen::Vector2d p2 = project(pose, b) + Eigen::Vector2d(-0.1, 0.15);
    problem.AddResidualBlock(plucker::LineReprojectionCost<PinholeCameraModel>::Create(p1, p2), nullptr, pose.rotation,
                             pose.translation, line, intrinsics);
    problem.SetParameterBlockConstant(pose.rotation);
    problem.SetParameterBlockConstant(pose.translation);
  }
  problem.SetParameterBlockConstant(intrinsics);

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const plucker::PluckerLine refined(plucker::OrthonormalToPluckerVector(line));
  const double angle = plucker::LineAngle(refined, truth);
  const double distance = (refined.PointClosestToOrigin() - truth.PointClosestToOrigin()).norm();
  std::printf("downstream: cost %.3e -> %.3e, angle to truth %.2e rad, offset %.2e\n", summary.initial_cost,
              summary.final_cost, angle, distance);
  return summary.IsSolutionUsable() && angle < 1e-2 && distance < 1e-2 && summary.final_cost < summary.initial_cost ? 0
                                                                                                                    : 1;
}
