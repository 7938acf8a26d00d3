#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "plucker/colmap/scene/image.h"
#include "plucker/geometry/plucker_line.h"

namespace plucker {
namespace colmap {

using segment_t = uint32_t;  // id of a 2D segment, unique within its image
using line3D_t = uint64_t;   // id of a 3D line

// "In no track": -1 in lines2D.txt.
constexpr line3D_t kInvalidLine3DId = std::numeric_limits<line3D_t>::max();

// One detected 2D line segment (a row of lines2D.txt). Endpoints in pixels, same origin as COLMAP:
// upper-left corner of the image, first pixel centre at (0.5, 0.5).
struct LineSegment2D {
  image_t image_id = 0;
  segment_t segment_id = 0;
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d p2 = Eigen::Vector2d::Zero();
  line3D_t line3D_id = kInvalidLine3DId;
  // Optional: points of the image of the line strictly between p1 and p2, in pixels, in order from p1.
  // In a distorting camera the image of a 3D line is a curve and the segment's chord is not; these
  // samples show the curve (plumb-line evidence for the distortion: bundle_adjustment_options.h,
  // use_segment_samples). Stored in lines2D_samples.txt (io/segment_samples_text.h); the detector makes
  // them on request (edge_samples), and so does the simulator (segment_samples).
  std::vector<Eigen::Vector2d> samples;

  bool HasLine3D() const { return line3D_id != kInvalidLine3DId; }
  bool operator==(const LineSegment2D& other) const {
    return image_id == other.image_id && segment_id == other.segment_id && p1 == other.p1 && p2 == other.p2 &&
           line3D_id == other.line3D_id && samples == other.samples;
  }
};

// One observation of a 3D line: segment `segment_id` of image `image_id`.
struct LineTrackElement {
  image_t image_id = 0;
  segment_t segment_id = 0;
  bool operator==(const LineTrackElement& other) const {
    return image_id == other.image_id && segment_id == other.segment_id;
  }
  bool operator<(const LineTrackElement& other) const {
    return image_id != other.image_id ? image_id < other.image_id : segment_id < other.segment_id;
  }
};

// A triangulated 3D line (a row of lines3D.txt), world frame. `line` holds the unit-norm Plücker
// coordinates (moment; direction), see plucker/geometry/plucker_line.h; p1, p2 are the endpoints of the
// 3D segment; error is the mean endpoint-to-line reprojection distance over the track, in pixels.
// The track is the set of segments whose LINE3D_ID is this line's id.
struct Line3D {
  line3D_t line3D_id = 0;
  PluckerLine line;
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  double error = 0.0;
  std::vector<LineTrackElement> track;

  bool operator==(const Line3D& other) const {
    return line3D_id == other.line3D_id && line.coords() == other.line.coords() && p1 == other.p1 && p2 == other.p2 &&
           error == other.error && track == other.track;
  }
};

}  // namespace colmap
}  // namespace plucker
