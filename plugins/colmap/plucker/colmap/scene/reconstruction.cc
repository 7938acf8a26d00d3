#include "plucker/colmap/scene/reconstruction.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

std::string SegmentName(image_t image_id, segment_t segment_id) {
  return "segment (" + std::to_string(image_id) + ", " + std::to_string(segment_id) + ")";
}

}  // namespace

namespace internal {

bool FindDuplicate(const std::vector<TrackElement>& track, TrackElement* duplicate) {
  if (track.size() < 2) return false;
  std::vector<std::pair<image_t, point2D_t>> sorted;
  sorted.reserve(track.size());
  for (const TrackElement& element : track) sorted.emplace_back(element.image_id, element.point2D_idx);
  std::sort(sorted.begin(), sorted.end());
  const auto it = std::adjacent_find(sorted.begin(), sorted.end());
  if (it == sorted.end()) return false;
  *duplicate = TrackElement{it->first, it->second};
  return true;
}

Status CheckPoints2DReferences(const Reconstruction& reconstruction, const std::string& images_path,
                               const std::string& points3D_path) {
  // The readers checked every track element: its keypoint exists and names the point, and no element
  // repeats. So a point's track lists every keypoint that names it exactly when the counts agree.
  // One hash lookup per keypoint (a std::map lookup per keypoint missed the cache ~log N times and
  // was the largest single cost of reading a large model).
  std::unordered_map<point3D_t, size_t> num_naming;
  num_naming.reserve(reconstruction.points3D.size());
  for (const auto& [point3D_id, point3D] : reconstruction.points3D) num_naming.emplace(point3D_id, 0);
  for (const auto& [image_id, image] : reconstruction.images) {
    for (size_t idx = 0; idx < image.points2D.size(); ++idx) {
      const point3D_t point3D_id = image.points2D[idx].point3D_id;
      if (point3D_id == kInvalidPoint3DId) continue;
      const auto naming = num_naming.find(point3D_id);
      if (naming == num_naming.end()) {
        return Status::Error(images_path + ": image " + std::to_string(image_id) + ", point2D " + std::to_string(idx) +
                             ": POINT3D_ID " + std::to_string(point3D_id) + " is not in " + points3D_path);
      }
      ++naming->second;
    }
  }
  for (const auto& [point3D_id, point3D] : reconstruction.points3D) {
    if (num_naming.at(point3D_id) == point3D.track.size()) continue;
    // Error path only: find a keypoint that names the point but is not in its track.
    std::set<std::pair<image_t, point2D_t>> listed;
    for (const TrackElement& element : point3D.track) listed.emplace(element.image_id, element.point2D_idx);
    for (const auto& [image_id, image] : reconstruction.images) {
      for (size_t idx = 0; idx < image.points2D.size(); ++idx) {
        if (image.points2D[idx].point3D_id == point3D_id &&
            listed.count({image_id, static_cast<point2D_t>(idx)}) == 0) {
          return Status::Error(images_path + ": image " + std::to_string(image_id) + ", point2D " +
                               std::to_string(idx) + ": POINT3D_ID " + std::to_string(point3D_id) +
                               " but the track of that point in " + points3D_path + " does not list it");
        }
      }
    }
    return Status::Error(points3D_path + ": 3D point " + std::to_string(point3D_id) +
                         ": track does not match the keypoints that name it");
  }
  return Status::Ok();
}

Status CheckSegmentReferences(const Reconstruction& reconstruction, const std::string& lines2D_path,
                              const std::string& lines3D_path) {
  // A sorted vector and a hash set instead of a std::set node per track element (millions of them on
  // large models).
  std::vector<LineTrackElement> observed;
  std::unordered_set<line3D_t> line_ids;
  line_ids.reserve(reconstruction.lines3D.size());
  for (const auto& [line3D_id, line3D] : reconstruction.lines3D) {
    observed.insert(observed.end(), line3D.track.begin(), line3D.track.end());
    line_ids.insert(line3D_id);
  }
  std::sort(observed.begin(), observed.end());
  for (const auto& [key, segment] : reconstruction.segments2D) {
    // A LINE3D_ID without a lines3D row is a track not triangulated yet (an input model): valid.
    if (!segment.HasLine3D() || line_ids.count(segment.line3D_id) == 0) continue;
    if (!std::binary_search(observed.begin(), observed.end(), LineTrackElement{key.first, key.second})) {
      return Status::Error(lines2D_path + ": " + SegmentName(key.first, key.second) + ": LINE3D_ID " +
                           std::to_string(segment.line3D_id) + " but the track of that line in " + lines3D_path +
                           " does not list it");
    }
  }
  return Status::Ok();
}

}  // namespace internal

Status ValidateReconstruction(const Reconstruction& reconstruction) {
  for (const auto& [camera_id, camera] : reconstruction.cameras) {
    const std::string name = "camera " + std::to_string(camera_id);
    if (camera.camera_id != camera_id) return Status::Error(name + ": camera_id field differs from its key");
    if (!CameraModelExists(camera.model_id)) {
      return Status::Error(name + ": unknown camera model id " + std::to_string(camera.model_id));
    }
    if (!camera.HasValidParams()) {
      return Status::Error(name + ": model " + camera.ModelName() + " takes " +
                           std::to_string(CameraModelNumParams(camera.model_id)) + " parameters, not " +
                           std::to_string(camera.params.size()));
    }
    for (double p : camera.params) {
      if (!std::isfinite(p)) return Status::Error(name + ": parameter is not finite");
    }
  }
  for (const auto& [image_id, image] : reconstruction.images) {
    const std::string name = "image " + std::to_string(image_id);
    if (image.image_id != image_id) return Status::Error(name + ": image_id field differs from its key");
    // Names are NUL-terminated in images.bin; whitespace is a matter of the text layout (CheckWritable).
    if (image.name.empty() || image.name.find('\0') != std::string::npos) {
      return Status::Error(name + ": name is empty or contains a NUL character");
    }
    if (reconstruction.cameras.count(image.camera_id) == 0) {
      return Status::Error(name + ": camera " + std::to_string(image.camera_id) + " does not exist");
    }
    if (!image.cam_from_world.rotation.coeffs().allFinite() || !image.cam_from_world.translation.allFinite() ||
        image.cam_from_world.HasZeroRotation()) {
      return Status::Error(name + ": cam_from_world is not finite or has a zero quaternion");
    }
    for (size_t idx = 0; idx < image.points2D.size(); ++idx) {
      if (!image.points2D[idx].xy.allFinite()) {
        return Status::Error(name + ", point2D " + std::to_string(idx) + ": not finite");
      }
    }
  }
  for (const auto& [point3D_id, point3D] : reconstruction.points3D) {
    const std::string name = "3D point " + std::to_string(point3D_id);
    if (point3D.point3D_id != point3D_id || point3D_id == kInvalidPoint3DId) {
      return Status::Error(name + ": point3D_id field differs from its key or is the reserved value");
    }
    if (!point3D.xyz.allFinite() || !std::isfinite(point3D.error)) return Status::Error(name + ": not finite");
    TrackElement duplicate;
    if (internal::FindDuplicate(point3D.track, &duplicate)) {
      return Status::Error(name + ": track lists (" + std::to_string(duplicate.image_id) + ", " +
                           std::to_string(duplicate.point2D_idx) + ") twice");
    }
    for (const TrackElement& element : point3D.track) {
      const auto image = reconstruction.images.find(element.image_id);
      if (image == reconstruction.images.end()) {
        return Status::Error(name + ": track refers to missing image " + std::to_string(element.image_id));
      }
      if (element.point2D_idx >= image->second.points2D.size() ||
          image->second.points2D[element.point2D_idx].point3D_id != point3D_id) {
        return Status::Error(name + ": track element (" + std::to_string(element.image_id) + ", " +
                             std::to_string(element.point2D_idx) +
                             ") is not a keypoint of that image naming this point");
      }
    }
  }
  Status status = internal::CheckPoints2DReferences(reconstruction, "images", "points3D");
  if (!status.ok()) return status;

  for (const auto& [key, segment] : reconstruction.segments2D) {
    const std::string name = SegmentName(key.first, key.second);
    if (segment.image_id != key.first || segment.segment_id != key.second) {
      return Status::Error(name + ": ids differ from its key");
    }
    if (reconstruction.images.count(segment.image_id) == 0) {
      return Status::Error(name + ": image " + std::to_string(segment.image_id) + " does not exist");
    }
    if (!segment.p1.allFinite() || !segment.p2.allFinite()) return Status::Error(name + ": not finite");
    for (size_t k = 0; k < segment.samples.size(); ++k) {
      if (!segment.samples[k].allFinite()) {
        return Status::Error(name + ": edge sample " + std::to_string(k) + " is not finite");
      }
    }
  }
  for (const auto& [line3D_id, line3D] : reconstruction.lines3D) {
    const std::string name = "3D line " + std::to_string(line3D_id);
    if (line3D.line3D_id != line3D_id || line3D_id == kInvalidLine3DId) {
      return Status::Error(name + ": line3D_id field differs from its key or is the reserved value");
    }
    if (!line3D.line.coords().allFinite() || !line3D.p1.allFinite() || !line3D.p2.allFinite() ||
        !std::isfinite(line3D.error)) {
      return Status::Error(name + ": not finite");
    }
    std::set<LineTrackElement> seen;
    for (const LineTrackElement& element : line3D.track) {
      const auto segment = reconstruction.segments2D.find({element.image_id, element.segment_id});
      if (segment == reconstruction.segments2D.end()) {
        return Status::Error(name + ": track refers to missing " + SegmentName(element.image_id, element.segment_id));
      }
      if (segment->second.line3D_id != line3D_id) {
        return Status::Error(name + ": track lists " + SegmentName(element.image_id, element.segment_id) +
                             ", whose LINE3D_ID is another line");
      }
      if (!seen.insert(element).second) {
        return Status::Error(name + ": track lists " + SegmentName(element.image_id, element.segment_id) + " twice");
      }
    }
  }
  return internal::CheckSegmentReferences(reconstruction, "lines2D", "lines3D");
}

}  // namespace colmap
}  // namespace plucker
