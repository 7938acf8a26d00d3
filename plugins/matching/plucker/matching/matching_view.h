#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/image_segment_index.h"
#include "plucker/matching/line_matching_options.h"
#include "plucker/types.h"

namespace plucker {
namespace matching {

// One image as line matching sees it: its camera as the pinhole projection P = K·[R | t] of
// model_views.h, and its segments mapped to that pinhole image (so that lens distortion is gone and
// segments are straight), with what every stage needs precomputed.
//
// Conventions: world frame of the model; cam_from_world X_cam = R·X + t; pixels of the pinhole image
// with COLMAP's origin (upper-left corner, first pixel centre at (0.5, 0.5)). A viewing ray of pixel x
// is C + λ·Rᵀ·K⁻¹·(x, 1), so λ is the depth (camera z) of the point it reaches.
struct MatchingSegment {
  colmap::segment_t segment_id = 0;
  Eigen::Vector2d x1 = Eigen::Vector2d::Zero();  // endpoints, pinhole image
  Eigen::Vector2d x2 = Eigen::Vector2d::Zero();
  Eigen::Vector3d line = Eigen::Vector3d::Zero();  // x1 × x2 scaled to a unit normal: lᵀ(x, 1) = signed distance
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();  // unit, x1 → x2
  double length = 0.0;
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // back-projected plane Pᵀl, world, unit normal
  Eigen::Vector3d ray1 = Eigen::Vector3d::Zero();   // Rᵀ·K⁻¹·(x1, 1), world (not unit: depth-scaled)
  Eigen::Vector3d ray2 = Eigen::Vector3d::Zero();
  const colmap::LineDescriptor* descriptor = nullptr;  // when descriptors were given
};

struct MatchingView {
  colmap::image_t image_id = 0;
  Matrix34d P = Matrix34d::Zero();
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double width = 0.0;
  double height = 0.0;
  // The depths at which the model's 3D points seen by this image lie, widened by depth_range_factor
  // (0 and ∞ when the image sees no points or the rule is off): where its lines can be.
  double min_depth = 0.0;
  double max_depth = std::numeric_limits<double>::infinity();
  // How well this camera fits the model's 3D points: the median distance (pinhole pixels) between the
  // points it sees and their observations; −1 when it sees fewer than 10. The gates that adapt to the
  // model's accuracy (ModelAccuracy, line_matching_options.h) are scaled by it.
  double point_error_px = -1.0;
  // Segments at least min_segment_length_px long (in the pinhole image), by ascending SEGMENT_ID.
  std::vector<MatchingSegment> segments;
  ImageSegmentIndex index;  // over `segments`

  double Depth(const Eigen::Vector3d& point) const { return R.row(2).dot(point) + t(2); }
  Eigen::Vector2d Project(const Eigen::Vector3d& point) const { return (P * point.homogeneous()).hnormalized(); }
};

// The views of every image of the model, by ascending IMAGE_ID. `descriptors` may be null; when given
// it must hold exactly one descriptor per segment of lines2D (colmap::CheckLineDescriptors,
// plucker/colmap/io/line_descriptors_io.h).
// False with a message naming the image or camera at fault (a camera the model does not hold, invalid
// parameters, a non-finite pose or endpoint).
bool BuildMatchingViews(const colmap::Reconstruction& model, const colmap::LineDescriptors* descriptors,
                        const LineMatchingOptions& options, std::vector<MatchingView>* views, std::string* error);

// A segment of `view` from its endpoints in the view's pinhole image: the direction, line, plane and rays
// every stage reads (and no descriptor). BuildMatchingViews makes each segment with it, and a view rebuilt
// from its endpoints elsewhere (a cluster worker, plucker/steps/map_lines_tasks.h) does too, so that both
// hold the same numbers bit for bit. Requires length(x1, x2) > 0 and the view's P, K, R set.
MatchingSegment MakeMatchingSegment(const MatchingView& view, colmap::segment_t segment_id, const Eigen::Vector2d& x1,
                                    const Eigen::Vector2d& x2);

// Builds view->index over view->segments (after the last segment is added).
void IndexMatchingView(MatchingView* view);

// The fundamental matrix that maps pixels of `from` to epipolar lines of `to` (pinhole images):
// l_to = F·(x_from, 1).
Eigen::Matrix3d FundamentalMatrix(const MatchingView& from, const MatchingView& to);

}  // namespace matching
}  // namespace plucker
