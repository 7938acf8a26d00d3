#include "plucker/triangulation/point_problem.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "plucker/geometry/projective_camera.h"

namespace plucker {

namespace {

// |X4| below this fraction of |X_{1:3}| in the normalised frame (camera centres at unit mean distance)
// means the rays are parallel to working precision.
constexpr double kInfinityThreshold = 1e-9;
// Centres closer than this (relative to their mean spread) coincide.
constexpr double kCoincidentThreshold = 1e-9;

std::string ViewName(int k) { return "view " + std::to_string(k); }

// The first view k (in order) that repeats an earlier view's image id (ids < 0 are unknown and never
// repeat), with that earlier view j: what a scan of all pairs j < k would find first, in O(M log M)
// (a track seen in every image of a large model is long). False if no image repeats.
bool FirstRepeatedImage(const std::vector<PointObservation>& views, int* j_out, int* k_out) {
  const int m = static_cast<int>(views.size());
  if (m <= 16) {
    for (int k = 1; k < m; ++k) {
      if (views[k].image_id < 0) continue;
      for (int j = 0; j < k; ++j) {
        if (views[j].image_id == views[k].image_id) {
          *j_out = j;
          *k_out = k;
          return true;
        }
      }
    }
    return false;
  }
  thread_local std::vector<std::pair<int, int>> ids;  // (image id, view index)
  ids.clear();
  for (int k = 0; k < m; ++k) {
    if (views[k].image_id >= 0) ids.push_back({views[k].image_id, k});
  }
  std::sort(ids.begin(), ids.end());
  bool found = false;
  for (size_t i = 1; i < ids.size(); ++i) {
    // The second member of a group of equal ids: its first repeat (j = the group's first member).
    if (ids[i].first == ids[i - 1].first && (i < 2 || ids[i - 2].first != ids[i].first)) {
      if (!found || ids[i].second < *k_out) {
        *j_out = ids[i - 1].second;
        *k_out = ids[i].second;
        found = true;
      }
    }
  }
  return found;
}

}  // namespace

PointTriangulationStatus BuildPointProblem(const std::vector<PointObservation>& views, PointProblem* problem,
                                           std::string* message) {
  const int m = static_cast<int>(views.size());
  problem->num_views = m;
  if (m < 2) {
    *message = "a point track needs at least 2 views, got " + std::to_string(m);
    return PointTriangulationStatus::kFailed;
  }
  int repeat_j = -1, repeat_k = m;
  FirstRepeatedImage(views, &repeat_j, &repeat_k);
  for (int k = 0; k < m; ++k) {
    if (!views[k].P.allFinite()) {
      *message = ViewName(k) + ": non-finite camera matrix";
      return PointTriangulationStatus::kFailed;
    }
    if (!views[k].point.allFinite()) {
      *message = ViewName(k) + ": non-finite observation";
      return PointTriangulationStatus::kFailed;
    }
    if (!std::isfinite(views[k].width) || !std::isfinite(views[k].height)) {
      *message = ViewName(k) + ": non-finite image size";
      return PointTriangulationStatus::kFailed;
    }
    if (k == repeat_k) {
      *message = "views " + std::to_string(repeat_j) + " and " + std::to_string(k) + " are the same image (id " +
                 std::to_string(views[k].image_id) + ")";
      return PointTriangulationStatus::kFailed;
    }
  }

  problem->cameras.resize(m);
  problem->points.resize(m);
  problem->image_centers.resize(m);
  problem->camera_centers.resize(m);
  problem->det_sign.resize(m);

  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector4d c = CameraCenterHomogeneous(views[k].P);
    const double det = -c(3);  // the last signed minor of P is −det(M)
    if (!(std::abs(c(3)) > 1e-12 * c.head<3>().norm()) || det == 0.0) {
      *message = ViewName(k) + ": camera centre at infinity or rank-deficient camera matrix";
      return PointTriangulationStatus::kDegenerate;
    }
    problem->camera_centers[k] = c.head<3>() / c(3);
    problem->det_sign[k] = (det > 0.0 ? 1.0 : -1.0) * (views[k].depth_sign < 0.0 ? -1.0 : 1.0);
    centroid += problem->camera_centers[k];
  }
  centroid /= m;
  double spread = 0.0;
  for (int k = 0; k < m; ++k) spread += (problem->camera_centers[k] - centroid).norm();
  spread /= m;
  // Against the centres' magnitude too: with two views the spread is the distance being tested.
  double magnitude = 0.0;
  for (int k = 0; k < m; ++k) magnitude += problem->camera_centers[k].norm();
  const double tolerance = kCoincidentThreshold * std::max(spread, magnitude / m);
  for (int k = 0; k < m; ++k) {
    for (int j = std::max(0, k - 2); j < k; ++j) {
      if (!((problem->camera_centers[k] - problem->camera_centers[j]).norm() > tolerance)) {
        *message = "views " + std::to_string(j) + " and " + std::to_string(k) + " have coincident camera centres";
        return PointTriangulationStatus::kDegenerate;
      }
    }
  }
  problem->scale = spread;
  problem->center = centroid;

  double f0 = 0.0;
  for (int k = 0; k < m; ++k) f0 = std::max(f0, std::max(views[k].width, views[k].height));
  const bool have_size = f0 > 0.0;
  if (!have_size) {
    for (int k = 0; k < m; ++k) f0 = std::max(f0, views[k].point.cwiseAbs().maxCoeff());
    f0 = std::max(f0, 1.0);
  }
  problem->f0 = f0;

  for (int k = 0; k < m; ++k) {
    const Eigen::Vector2d c = (have_size && views[k].width > 0.0 && views[k].height > 0.0)
                                  ? Eigen::Vector2d(0.5 * views[k].width, 0.5 * views[k].height)
                                  : Eigen::Vector2d::Zero();
    problem->image_centers[k] = c;
    // N·P·T spelled out: P·T = [spread·M | M·centroid + p4], then N shifts and scales the first rows.
    const Matrix34d& q = views[k].P;
    Matrix34d p;
    p.leftCols<3>() = spread * q.leftCols<3>();
    p.col(3) = q.leftCols<3>() * centroid + q.col(3);
    p.row(0) = (p.row(0) - c(0) * p.row(2)) / f0;
    p.row(1) = (p.row(1) - c(1) * p.row(2)) / f0;
    problem->cameras[k] = p / p.norm();
    problem->points[k] = Eigen::Vector3d((views[k].point(0) - c(0)) / f0, (views[k].point(1) - c(1)) / f0, 1.0);
  }
  message->clear();
  return PointTriangulationStatus::kOk;
}

namespace {

Eigen::Matrix4d NormalMatrix(const PointProblem& problem, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  for (int k = 0; k < problem.num_views; ++k) {
    const Matrix34d& p = problem.cameras[k];
    const Eigen::RowVector4d r1 = points[k](0) * p.row(2) - points[k](2) * p.row(0);
    const Eigen::RowVector4d r2 = points[k](1) * p.row(2) - points[k](2) * p.row(1);
    ata.noalias() += r1.transpose() * r1;
    ata.noalias() += r2.transpose() * r2;
  }
  return ata;
}

// Determinant of s without row `row` and column `col`.
double Minor3(const Eigen::Matrix4d& s, int row, int col) {
  int r[3], c[3];
  for (int i = 0, a = 0, b = 0; i < 4; ++i) {
    if (i != row) r[a++] = i;
    if (i != col) c[b++] = i;
  }
  return s(r[0], c[0]) * (s(r[1], c[1]) * s(r[2], c[2]) - s(r[1], c[2]) * s(r[2], c[1])) -
         s(r[0], c[1]) * (s(r[1], c[0]) * s(r[2], c[2]) - s(r[1], c[2]) * s(r[2], c[0])) +
         s(r[0], c[2]) * (s(r[1], c[0]) * s(r[2], c[1]) - s(r[1], c[1]) * s(r[2], c[0]));
}

}  // namespace

Eigen::Vector4d LinearPointInNorm(const PointProblem& problem, const std::vector<Eigen::Vector3d>& points) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(NormalMatrix(problem, points));
  return eig.eigenvectors().col(0);
}

Eigen::Vector4d ConsistentPointInNorm(const PointProblem& problem, const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Matrix4d ata = NormalMatrix(problem, points);
  int best = 0;
  double best_value = -1.0;
  for (int i = 0; i < 4; ++i) {
    const double value = Minor3(ata, i, i);
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  Eigen::Vector4d v;
  for (int j = 0; j < 4; ++j) v(j) = (((best + j) % 2 == 0) ? 1.0 : -1.0) * Minor3(ata, best, j);
  const double norm = v.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return LinearPointInNorm(problem, points);
  return v / norm;
}

void FinishPointTriangulation(const std::vector<PointObservation>& views, const PointProblem& problem,
                              const Eigen::Vector4d& point_in_norm, PointTriangulation* result) {
  const int m = problem.num_views;
  result->f0 = problem.f0;
  if (!point_in_norm.allFinite() || point_in_norm.norm() == 0.0) {
    result->status = PointTriangulationStatus::kFailed;
    result->message = "the solver returned a non-finite point";
    return;
  }
  Eigen::Vector4d world;
  world << problem.scale * point_in_norm.head<3>() + problem.center * point_in_norm(3), point_in_norm(3);
  result->point_homogeneous = world.normalized();
  if (!(std::abs(point_in_norm(3)) > kInfinityThreshold * point_in_norm.head<3>().norm())) {
    result->status = PointTriangulationStatus::kAtInfinity;
    result->message = "the rays are parallel: the point is at infinity (X4 ≈ 0)";
    return;
  }
  const Eigen::Vector3d x = point_in_norm.head<3>() / point_in_norm(3) * problem.scale + problem.center;
  result->point = x;

  result->reprojection_errors.resize(m);
  result->behind_camera.assign(m, false);
  result->squared_error = 0.0;
  std::string behind;
  // Unit rays in a small fixed buffer for typical M; pairwise angles need them all.
  double min_cos = 1.0;
  thread_local std::vector<Eigen::Vector3d> rays;
  rays.resize(m);
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d h = views[k].P * x.homogeneous();
    const double e = (h.hnormalized() - views[k].point).norm();
    result->reprojection_errors[k] = e;
    result->squared_error += e * e;
    // HZ §6.2.3: depth ∝ sign(det M)·w for a finite point with X4 = 1 (det_sign includes depth_sign).
    if (problem.det_sign[k] * h(2) <= 0.0) {
      result->behind_camera[k] = true;
      behind += (behind.empty() ? "" : ", ") + std::to_string(k);
    }
    rays[k] = (x - problem.camera_centers[k]).normalized();
    for (int j = 0; j < k; ++j) min_cos = std::min(min_cos, rays[k].dot(rays[j]));
  }
  result->triangulation_angle = std::acos(std::clamp(min_cos, -1.0, 1.0));
  if (!std::isfinite(result->squared_error)) {
    result->status = PointTriangulationStatus::kFailed;
    result->message = "non-finite reprojection error";
    return;
  }
  if (!behind.empty()) {
    result->status = PointTriangulationStatus::kBehindCamera;
    result->message = "the point is behind the camera of view(s) " + behind;
    return;
  }
  result->status = PointTriangulationStatus::kOk;
  result->message.clear();
}

}  // namespace plucker
