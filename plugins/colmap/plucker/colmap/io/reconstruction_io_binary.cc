#include "plucker/colmap/io/reconstruction_io_binary.h"

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

using internal::BinaryFile;

// Smallest possible records, for checking counts before allocating.
constexpr uint64_t kMinCameraBytes = 4 + 4 + 8 + 8 + 3 * 8;  // the smallest model has 3 params
constexpr uint64_t kMinImageBytes = 4 + 7 * 8 + 4 + 1 + 8;   // empty name, no keypoints
constexpr uint64_t kPoint2DBytes = 8 + 8 + 8;
constexpr uint64_t kMinPoint3DBytes = 8 + 3 * 8 + 3 + 8 + 8;  // empty track
constexpr uint64_t kTrackElementBytes = 4 + 4;

void FailIfTrailingBytes(const BinaryFile& file) {
  if (!file.AtEnd()) {
    file.Fail(std::to_string(file.remaining()) + " unexpected bytes after the last record");
  }
}

void ParseCameras(BinaryFile& file, Reconstruction* reconstruction) {
  const uint64_t num_cameras = file.U64("num_cameras");
  file.CheckCount(num_cameras, kMinCameraBytes, "cameras");
  for (uint64_t i = 0; i < num_cameras; ++i) {
    const size_t record_offset = file.offset();
    Camera camera;
    camera.camera_id = file.U32("camera_id");
    const size_t model_offset = file.offset();
    camera.model_id = file.I32("model_id");
    if (!CameraModelExists(camera.model_id)) {
      file.FailAt(model_offset, "camera " + std::to_string(camera.camera_id) + ": unknown camera model id " +
                                    std::to_string(camera.model_id) + " (plucker knows COLMAP 3.8's ids 0-10)");
    }
    camera.width = file.U64("width");
    camera.height = file.U64("height");
    const int num_params = CameraModelNumParams(camera.model_id);
    for (int k = 0; k < num_params; ++k) camera.params.push_back(file.FiniteDouble("camera parameter"));
    if (!reconstruction->cameras.emplace(camera.camera_id, camera).second) {
      file.FailAt(record_offset, "duplicate camera_id " + std::to_string(camera.camera_id));
    }
  }
  FailIfTrailingBytes(file);
}

void ParseImages(BinaryFile& file, Reconstruction* reconstruction) {
  const uint64_t num_images = file.U64("num_images");
  file.CheckCount(num_images, kMinImageBytes, "images");
  for (uint64_t i = 0; i < num_images; ++i) {
    const size_t record_offset = file.offset();
    Image image;
    image.image_id = file.U32("image_id");
    if (reconstruction->images.count(image.image_id) != 0) {
      file.FailAt(record_offset, "duplicate image_id " + std::to_string(image.image_id));
    }
    const size_t pose_offset = file.offset();
    const double qw = file.FiniteDouble("qw");
    const double qx = file.FiniteDouble("qx");
    const double qy = file.FiniteDouble("qy");
    const double qz = file.FiniteDouble("qz");
    image.cam_from_world.rotation = Eigen::Quaterniond(qw, qx, qy, qz);
    if (image.cam_from_world.HasZeroRotation()) file.FailAt(pose_offset, "quaternion is zero");
    const double tx = file.FiniteDouble("tx");
    const double ty = file.FiniteDouble("ty");
    const double tz = file.FiniteDouble("tz");
    image.cam_from_world.translation = {tx, ty, tz};
    const size_t camera_offset = file.offset();
    image.camera_id = file.U32("camera_id");
    if (reconstruction->cameras.count(image.camera_id) == 0) {
      file.FailAt(camera_offset, "image " + std::to_string(image.image_id) + ": camera_id " +
                                     std::to_string(image.camera_id) + " is not in cameras");
    }
    image.name = file.NulTerminatedString("image name");
    const uint64_t num_points2D = file.U64("num_points2D");
    file.CheckCount(num_points2D, kPoint2DBytes, "points2D");
    image.points2D.resize(num_points2D);
    for (Point2D& point : image.points2D) {
      const double x = file.FiniteDouble("point2D x");
      const double y = file.FiniteDouble("point2D y");
      point.xy = {x, y};
      point.point3D_id = file.U64("point3D_id");
    }
    reconstruction->images.emplace(image.image_id, std::move(image));
  }
  FailIfTrailingBytes(file);
}

void ParsePoints3D(BinaryFile& file, Reconstruction* reconstruction) {
  const uint64_t num_points = file.U64("num_points");
  file.CheckCount(num_points, kMinPoint3DBytes, "points3D");
  for (uint64_t i = 0; i < num_points; ++i) {
    const size_t record_offset = file.offset();
    Point3D point;
    point.point3D_id = file.U64("point3D_id");
    if (point.point3D_id == kInvalidPoint3DId) file.FailAt(record_offset, "point3D_id is the reserved value 2^64-1");
    if (reconstruction->points3D.count(point.point3D_id) != 0) {
      file.FailAt(record_offset, "duplicate point3D_id " + std::to_string(point.point3D_id));
    }
    const double x = file.FiniteDouble("x");
    const double y = file.FiniteDouble("y");
    const double z = file.FiniteDouble("z");
    point.xyz = {x, y, z};
    for (int k = 0; k < 3; ++k) point.rgb(k) = file.U8("rgb");
    point.error = file.FiniteDouble("error");
    const uint64_t track_length = file.U64("track_length");
    file.CheckCount(track_length, kTrackElementBytes, "track elements");
    point.track.reserve(track_length);
    for (uint64_t k = 0; k < track_length; ++k) {
      const size_t element_offset = file.offset();
      TrackElement element;
      element.image_id = file.U32("track image_id");
      element.point2D_idx = file.U32("track point2D_idx");
      const std::string where = "3D point " + std::to_string(point.point3D_id) + ": track element (" +
                                std::to_string(element.image_id) + ", " + std::to_string(element.point2D_idx) + ")";
      const auto image = reconstruction->images.find(element.image_id);
      if (image == reconstruction->images.end()) file.FailAt(element_offset, where + ": image is not in images");
      if (element.point2D_idx >= image->second.points2D.size()) {
        file.FailAt(element_offset,
                    where + ": the image has " + std::to_string(image->second.points2D.size()) + " keypoints");
      }
      if (image->second.points2D[element.point2D_idx].point3D_id != point.point3D_id) {
        file.FailAt(element_offset, where + ": that keypoint names another 3D point");
      }
      point.track.push_back(element);
    }
    TrackElement duplicate;
    if (internal::FindDuplicate(point.track, &duplicate)) {
      file.FailAt(record_offset, "3D point " + std::to_string(point.point3D_id) + ": track lists (" +
                                     std::to_string(duplicate.image_id) + ", " + std::to_string(duplicate.point2D_idx) +
                                     ") twice");
    }
    reconstruction->points3D.emplace(point.point3D_id, std::move(point));
  }
  FailIfTrailingBytes(file);
}

}  // namespace

Status ReadCamerasBinary(const std::string& path, Reconstruction* reconstruction) {
  return internal::CatchFormatErrors(path, [&] {
    BinaryFile file(path);
    ParseCameras(file, reconstruction);
  });
}

Status ReadImagesBinary(const std::string& path, Reconstruction* reconstruction) {
  return internal::CatchFormatErrors(path, [&] {
    BinaryFile file(path);
    ParseImages(file, reconstruction);
  });
}

Status ReadPoints3DBinary(const std::string& path, Reconstruction* reconstruction) {
  const Status status = internal::CatchFormatErrors(path, [&] {
    BinaryFile file(path);
    ParsePoints3D(file, reconstruction);
  });
  if (!status.ok()) return status;
  return internal::CheckPoints2DReferences(*reconstruction, internal::SiblingPath(path, "images.bin"), path);
}

std::string CamerasBinary(const Reconstruction& reconstruction) {
  std::string out;
  internal::AppendU64(reconstruction.cameras.size(), &out);
  for (const auto& [camera_id, camera] : reconstruction.cameras) {
    internal::AppendU32(camera_id, &out);
    internal::AppendI32(camera.model_id, &out);
    internal::AppendU64(camera.width, &out);
    internal::AppendU64(camera.height, &out);
    for (double p : camera.params) internal::AppendDoubleBinary(p, &out);
  }
  return out;
}

std::string ImagesBinary(const Reconstruction& reconstruction) {
  std::string out;
  internal::AppendU64(reconstruction.images.size(), &out);
  for (const auto& [image_id, image] : reconstruction.images) {
    const Eigen::Quaterniond& q = image.cam_from_world.rotation;
    const Eigen::Vector3d& t = image.cam_from_world.translation;
    internal::AppendU32(image_id, &out);
    for (double value : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) internal::AppendDoubleBinary(value, &out);
    internal::AppendU32(image.camera_id, &out);
    out += image.name;
    out.push_back('\0');
    internal::AppendU64(image.points2D.size(), &out);
    for (const Point2D& point : image.points2D) {
      internal::AppendDoubleBinary(point.xy.x(), &out);
      internal::AppendDoubleBinary(point.xy.y(), &out);
      internal::AppendU64(point.point3D_id, &out);
    }
  }
  return out;
}

std::string Points3DBinary(const Reconstruction& reconstruction) {
  std::string out;
  internal::AppendU64(reconstruction.points3D.size(), &out);
  for (const auto& [point3D_id, point] : reconstruction.points3D) {
    internal::AppendU64(point3D_id, &out);
    for (int k = 0; k < 3; ++k) internal::AppendDoubleBinary(point.xyz(k), &out);
    for (int k = 0; k < 3; ++k) internal::AppendU8(point.rgb(k), &out);
    internal::AppendDoubleBinary(point.error, &out);
    internal::AppendU64(point.track.size(), &out);
    for (const TrackElement& element : point.track) {
      internal::AppendU32(element.image_id, &out);
      internal::AppendU32(element.point2D_idx, &out);
    }
  }
  return out;
}

}  // namespace colmap
}  // namespace plucker
