#include "plucker/colmap/io/reconstruction_io_text.h"

#include <limits>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

using internal::AppendDouble;
using internal::AppendUnsigned;
using internal::Fields;
using internal::kMaxU32;
using internal::kMaxU64;
using internal::TextFile;

void ParseCameras(TextFile& file, Reconstruction* reconstruction) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    fields.RequireAtLeast(4, "CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]");
    Camera camera;
    camera.camera_id = static_cast<camera_t>(fields.Unsigned(0, "CAMERA_ID", kMaxU32));
    const std::string model_name(fields[1]);
    camera.model_id = CameraModelNameToId(model_name);
    if (camera.model_id == kInvalidCameraModelId) {
      fields.Fail("unknown camera model '" + model_name + "' (plucker knows COLMAP 3.8's 11 models)");
    }
    camera.width = fields.Unsigned(2, "WIDTH", kMaxU64);
    camera.height = fields.Unsigned(3, "HEIGHT", kMaxU64);
    const size_t num_params = static_cast<size_t>(CameraModelNumParams(camera.model_id));
    if (fields.size() != 4 + num_params) {
      fields.Fail("camera model " + model_name + " takes " + std::to_string(num_params) + " parameters (" +
                  CameraModelParamsInfo(camera.model_id) + "), found " + std::to_string(fields.size() - 4));
    }
    for (size_t i = 0; i < num_params; ++i) camera.params.push_back(fields.Double(4 + i, "PARAMS[]"));
    if (!reconstruction->cameras.emplace(camera.camera_id, camera).second) {
      fields.Fail("duplicate CAMERA_ID " + std::to_string(camera.camera_id));
    }
  }
}

void ParseImages(TextFile& file, Reconstruction* reconstruction) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    if (fields.size() > 10) {
      fields.Fail("expected 10 fields (IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME), found " +
                  std::to_string(fields.size()) + " (image names cannot contain spaces)");
    }
    fields.RequireExactly(10, "IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME");
    Image image;
    image.image_id = static_cast<image_t>(fields.Unsigned(0, "IMAGE_ID", kMaxU32));
    const double qw = fields.Double(1, "QW");
    const double qx = fields.Double(2, "QX");
    const double qy = fields.Double(3, "QY");
    const double qz = fields.Double(4, "QZ");
    image.cam_from_world.rotation = Eigen::Quaterniond(qw, qx, qy, qz);
    if (image.cam_from_world.HasZeroRotation()) fields.Fail("quaternion (QW, QX, QY, QZ) is zero");
    image.cam_from_world.translation = {fields.Double(5, "TX"), fields.Double(6, "TY"), fields.Double(7, "TZ")};
    image.camera_id = static_cast<camera_t>(fields.Unsigned(8, "CAMERA_ID", kMaxU32));
    if (reconstruction->cameras.count(image.camera_id) == 0) {
      fields.Fail("CAMERA_ID " + std::to_string(image.camera_id) + " is not in cameras");
    }
    image.name = std::string(fields[9]);
    if (reconstruction->images.count(image.image_id) != 0) {
      fields.Fail("duplicate IMAGE_ID " + std::to_string(image.image_id));
    }

    // The keypoint line follows unconditionally, even when empty. At the end of the file it may be
    // missing altogether; COLMAP and pycolmap read that as "no keypoints", and so do we.
    std::string_view points_line;
    if (!file.NextLine(&points_line)) points_line = {};
    const Fields points(file, points_line);
    if (points.size() % 3 != 0) {
      points.Fail("POINTS2D[] of image " + std::to_string(image.image_id) +
                  " must be triples (X, Y, POINT3D_ID), found " + std::to_string(points.size()) + " fields");
    }
    image.points2D.resize(points.size() / 3);
    for (size_t i = 0; i < image.points2D.size(); ++i) {
      Point2D& point = image.points2D[i];
      point.xy = {points.Double(3 * i, "X"), points.Double(3 * i + 1, "Y")};
      point.point3D_id = points.IdOrNone(3 * i + 2, "POINT3D_ID", kMaxU64, kInvalidPoint3DId);
    }
    reconstruction->images.emplace(image.image_id, std::move(image));
  }
}

void ParsePoints3D(TextFile& file, Reconstruction* reconstruction) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    fields.RequireAtLeast(8, "POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[]");
    if ((fields.size() - 8) % 2 != 0) {
      fields.Fail("TRACK[] must be pairs (IMAGE_ID, POINT2D_IDX), found " + std::to_string(fields.size() - 8) +
                  " fields");
    }
    Point3D point;
    point.point3D_id = fields.Unsigned(0, "POINT3D_ID", kMaxU64 - 1);
    point.xyz = {fields.Double(1, "X"), fields.Double(2, "Y"), fields.Double(3, "Z")};
    point.rgb = {static_cast<uint8_t>(fields.Unsigned(4, "R", 255)), static_cast<uint8_t>(fields.Unsigned(5, "G", 255)),
                 static_cast<uint8_t>(fields.Unsigned(6, "B", 255))};
    point.error = fields.Double(7, "ERROR");
    if (reconstruction->points3D.count(point.point3D_id) != 0) {
      fields.Fail("duplicate POINT3D_ID " + std::to_string(point.point3D_id));
    }
    point.track.reserve((fields.size() - 8) / 2);
    for (size_t i = 8; i < fields.size(); i += 2) {
      TrackElement element;
      element.image_id = static_cast<image_t>(fields.Unsigned(i, "IMAGE_ID", kMaxU32));
      element.point2D_idx = static_cast<point2D_t>(fields.Unsigned(i + 1, "POINT2D_IDX", kMaxU32));
      const auto image = reconstruction->images.find(element.image_id);
      if (image == reconstruction->images.end()) {
        fields.Fail("track refers to IMAGE_ID " + std::to_string(element.image_id) + ", which is not in images");
      }
      if (element.point2D_idx >= image->second.points2D.size()) {
        fields.Fail("track refers to POINT2D_IDX " + std::to_string(element.point2D_idx) + " of image " +
                    std::to_string(element.image_id) + ", which has " + std::to_string(image->second.points2D.size()) +
                    " keypoints");
      }
      if (image->second.points2D[element.point2D_idx].point3D_id != point.point3D_id) {
        fields.Fail("track lists keypoint " + std::to_string(element.point2D_idx) + " of image " +
                    std::to_string(element.image_id) + ", whose POINT3D_ID is not " + std::to_string(point.point3D_id));
      }
      point.track.push_back(element);
    }
    TrackElement duplicate;
    if (internal::FindDuplicate(point.track, &duplicate)) {
      fields.Fail("track lists (" + std::to_string(duplicate.image_id) + ", " + std::to_string(duplicate.point2D_idx) +
                  ") twice");
    }
    reconstruction->points3D.emplace(point.point3D_id, std::move(point));
  }
}

}  // namespace

Status ReadCamerasText(const std::string& path, Reconstruction* reconstruction) {
  return internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseCameras(file, reconstruction);
  });
}

Status ReadImagesText(const std::string& path, Reconstruction* reconstruction) {
  return internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseImages(file, reconstruction);
  });
}

Status ReadPoints3DText(const std::string& path, Reconstruction* reconstruction) {
  const Status status = internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParsePoints3D(file, reconstruction);
  });
  if (!status.ok()) return status;
  return internal::CheckPoints2DReferences(*reconstruction, internal::SiblingPath(path, "images.txt"), path);
}

std::string CamerasText(const Reconstruction& reconstruction) {
  std::string out;
  out += "# Camera list with one line of data per camera:\n";
  out += "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n";
  out += "# Number of cameras: ";
  AppendUnsigned(reconstruction.cameras.size(), &out);
  out += "\n";
  for (const auto& [camera_id, camera] : reconstruction.cameras) {
    AppendUnsigned(camera_id, &out);
    out += " " + camera.ModelName() + " ";
    AppendUnsigned(camera.width, &out);
    out += " ";
    AppendUnsigned(camera.height, &out);
    for (double p : camera.params) {
      out += " ";
      AppendDouble(p, &out);
    }
    out += "\n";
  }
  return out;
}

std::string ImagesText(const Reconstruction& reconstruction) {
  size_t num_observations = 0;
  for (const auto& [image_id, image] : reconstruction.images) {
    for (const Point2D& point : image.points2D) num_observations += point.HasPoint3D() ? 1 : 0;
  }
  const double mean_observations =
      reconstruction.images.empty() ? 0.0 : static_cast<double>(num_observations) / reconstruction.images.size();
  std::string out;
  out += "# Image list with two lines of data per image:\n";
  out += "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n";
  out += "#   POINTS2D[] as (X, Y, POINT3D_ID)\n";
  out += "# Number of images: ";
  AppendUnsigned(reconstruction.images.size(), &out);
  out += ", mean observations per image: ";
  AppendDouble(mean_observations, &out);
  out += "\n";
  for (const auto& [image_id, image] : reconstruction.images) {
    const Eigen::Quaterniond& q = image.cam_from_world.rotation;
    const Eigen::Vector3d& t = image.cam_from_world.translation;
    AppendUnsigned(image_id, &out);
    for (double value : {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()}) {
      out += " ";
      AppendDouble(value, &out);
    }
    out += " ";
    AppendUnsigned(image.camera_id, &out);
    out += " " + image.name + "\n";
    bool first = true;
    for (const Point2D& point : image.points2D) {
      if (!first) out += " ";
      first = false;
      AppendDouble(point.xy.x(), &out);
      out += " ";
      AppendDouble(point.xy.y(), &out);
      out += " ";
      if (point.HasPoint3D()) {
        AppendUnsigned(point.point3D_id, &out);
      } else {
        out += "-1";
      }
    }
    out += "\n";
  }
  return out;
}

std::string Points3DText(const Reconstruction& reconstruction) {
  size_t track_sum = 0;
  for (const auto& [point3D_id, point] : reconstruction.points3D) track_sum += point.track.size();
  const double mean_track_length =
      reconstruction.points3D.empty() ? 0.0 : static_cast<double>(track_sum) / reconstruction.points3D.size();
  std::string out;
  out += "# 3D point list with one line of data per point:\n";
  out += "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n";
  out += "# Number of points: ";
  AppendUnsigned(reconstruction.points3D.size(), &out);
  out += ", mean track length: ";
  AppendDouble(mean_track_length, &out);
  out += "\n";
  for (const auto& [point3D_id, point] : reconstruction.points3D) {
    AppendUnsigned(point3D_id, &out);
    for (int k = 0; k < 3; ++k) {
      out += " ";
      AppendDouble(point.xyz(k), &out);
    }
    for (int k = 0; k < 3; ++k) {
      out += " ";
      AppendUnsigned(point.rgb(k), &out);
    }
    out += " ";
    AppendDouble(point.error, &out);
    for (const TrackElement& element : point.track) {
      out += " ";
      AppendUnsigned(element.image_id, &out);
      out += " ";
      AppendUnsigned(element.point2D_idx, &out);
    }
    out += "\n";
  }
  return out;
}

}  // namespace colmap
}  // namespace plucker
