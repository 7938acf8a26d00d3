#pragma once

#include <map>
#include <utility>

#include "plucker/colmap/scene/camera.h"
#include "plucker/colmap/scene/image.h"
#include "plucker/colmap/scene/line_track.h"
#include "plucker/colmap/scene/point3d.h"

namespace plucker {
namespace colmap {

// A plucker model: a COLMAP sparse model (cameras, images, points3D) plus line segments and 3D lines.
// Plain maps keyed by id; ordered so that writing is deterministic (ascending ids, as COLMAP 4 writes).
// Each element's own id field must equal its key.
struct Reconstruction {
  std::map<camera_t, Camera> cameras;
  std::map<image_t, Image> images;
  std::map<point3D_t, Point3D> points3D;
  // Keyed by (image id, segment id).
  std::map<std::pair<image_t, segment_t>, LineSegment2D> segments2D;
  std::map<line3D_t, Line3D> lines3D;

  bool operator==(const Reconstruction& other) const {
    return cameras == other.cameras && images == other.images && points3D == other.points3D &&
           segments2D == other.segments2D && lines3D == other.lines3D;
  }
};

}  // namespace colmap
}  // namespace plucker

#include <string>

#include "plucker/base/status.h"

namespace plucker {
namespace colmap {

// Checks what the file formats require, so that a written model reads back: ids match keys; camera
// models are known with the right number of parameters; images name an existing camera and have a
// non-empty name without NUL (the text layout's rule against whitespace is CheckWritable's,
// reconstruction_io.h); all numbers are finite; point and line tracks refer to existing
// images / keypoints / segments that refer back to them (and nothing else does). The message names
// the offending element.
Status ValidateReconstruction(const Reconstruction& reconstruction);

namespace internal {
// True (and the element in `duplicate`) if a track lists an element twice. Sorts a copy: tracks are
// short, and this avoids a node allocation per observation on models with millions of them.
bool FindDuplicate(const std::vector<TrackElement>& track, TrackElement* duplicate);
// After points3D have been read: every keypoint that names a 3D point must be in that point's track.
// `images_path` / `points3D_path` are used in the message.
Status CheckPoints2DReferences(const Reconstruction& reconstruction, const std::string& images_path,
                               const std::string& points3D_path);
// After lines3D have been read: every segment that names a 3D line must be in that line's track.
Status CheckSegmentReferences(const Reconstruction& reconstruction, const std::string& lines2D_path,
                              const std::string& lines3D_path);
}  // namespace internal

}  // namespace colmap
}  // namespace plucker
