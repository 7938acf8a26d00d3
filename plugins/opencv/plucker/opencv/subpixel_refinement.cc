#include "plucker/opencv/subpixel_refinement.h"

#include <Eigen/Eigenvalues>
#include <vector>

#include "plucker/opencv/edge_profile.h"

namespace plucker::opencv {
namespace {

constexpr int kMinProfiles = 5;
constexpr int kMaxProfiles = 200;
constexpr double kMaxShiftPx = 1.0;

}  // namespace

bool RefineSegmentToSubpixel(const cv::Mat& gray, ImageSegment* segment) {
  const std::vector<EdgeCrossing> crossings = EdgeCrossings(gray, *segment, kMaxProfiles);
  if (static_cast<int>(crossings.size()) < kMinProfiles) return false;
  const Eigen::Vector2d direction = (segment->p2 - segment->p1).normalized();
  // Total least squares: the line through the centroid along the principal direction.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const EdgeCrossing& c : crossings) centroid += c.point;
  centroid /= static_cast<double>(crossings.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const EdgeCrossing& c : crossings) scatter += (c.point - centroid) * (c.point - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  Eigen::Vector2d fitted = eigen.eigenvectors().col(1);
  if (fitted.dot(direction) < 0.0) fitted = -fitted;
  const Eigen::Vector2d a = centroid + fitted * fitted.dot(segment->p1 - centroid);
  const Eigen::Vector2d b = centroid + fitted * fitted.dot(segment->p2 - centroid);
  if (!a.allFinite() || !b.allFinite() || (a - segment->p1).norm() > kMaxShiftPx ||
      (b - segment->p2).norm() > kMaxShiftPx) {
    return false;
  }
  segment->p1 = a;
  segment->p2 = b;
  return true;
}

}  // namespace plucker::opencv
