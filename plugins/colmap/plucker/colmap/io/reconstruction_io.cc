#include "plucker/colmap/io/reconstruction_io.h"

#include <filesystem>
#include <vector>

#include "plucker/colmap/io/atomic_directory.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_io_text.h"
#include "plucker/colmap/io/reconstruction_io_binary.h"
#include "plucker/colmap/io/reconstruction_io_text.h"
#include "plucker/colmap/io/segment_samples_text.h"

namespace plucker {
namespace colmap {
namespace {

namespace fs = std::filesystem;

std::string Join(const std::string& directory, const std::string& name) {
  return (fs::path(directory) / name).string();
}

bool IsFile(const std::string& path) {
  std::error_code ignored;
  return fs::is_regular_file(path, ignored);
}

bool HasModelFiles(const std::string& directory, const char* extension) {
  for (const char* name : {"cameras", "images", "points3D"}) {
    if (!IsFile(Join(directory, std::string(name) + "." + extension))) return false;
  }
  return true;
}

}  // namespace

bool ParseModelFormat(const std::string& name, ModelFormat* format) {
  if (name == "txt") {
    *format = ModelFormat::kText;
    return true;
  }
  if (name == "bin") {
    *format = ModelFormat::kBinary;
    return true;
  }
  return false;
}

const char* ModelFormatName(ModelFormat format) { return format == ModelFormat::kText ? "txt" : "bin"; }

Status ReadModel(const std::string& directory, Reconstruction* reconstruction, ModelReadInfo* info) {
  ModelReadInfo read_info;
  if (HasModelFiles(directory, "bin")) {
    read_info.format = ModelFormat::kBinary;
  } else if (HasModelFiles(directory, "txt")) {
    read_info.format = ModelFormat::kText;
  } else {
    return Status::Error(directory + ": not a COLMAP model (needs cameras, images and points3D, all .bin or all .txt)");
  }
  const std::string extension = ModelFormatName(read_info.format);
  const std::string cameras = Join(directory, "cameras." + extension);
  const std::string images = Join(directory, "images." + extension);
  const std::string points3D = Join(directory, "points3D." + extension);

  Reconstruction model;
  Status status =
      read_info.format == ModelFormat::kBinary ? ReadCamerasBinary(cameras, &model) : ReadCamerasText(cameras, &model);
  if (!status.ok()) return status;
  status = read_info.format == ModelFormat::kBinary ? ReadImagesBinary(images, &model) : ReadImagesText(images, &model);
  if (!status.ok()) return status;
  status = read_info.format == ModelFormat::kBinary ? ReadPoints3DBinary(points3D, &model)
                                                    : ReadPoints3DText(points3D, &model);
  if (!status.ok()) return status;

  const std::string lines2D = Join(directory, "lines2D.txt");
  const std::string lines3D = Join(directory, "lines3D.txt");
  if (IsFile(lines2D)) {
    read_info.has_line_files = true;
    status = ReadLines2DText(lines2D, &model);
    if (!status.ok()) return status;
    const std::string samples = Join(directory, kSegmentSamplesFileName);
    if (IsFile(samples)) {
      status = ReadSegmentSamplesText(samples, &model);
      if (!status.ok()) return status;
    }
  }
  if (IsFile(lines3D)) {
    read_info.has_line_files = true;
    status = ReadLines3DText(lines3D, &model);
  } else {
    // Without lines3D.txt no segment may claim a 3D line.
    status = internal::CheckSegmentReferences(model, lines2D, lines3D);
  }
  if (!status.ok()) return status;

  for (const char* name : {"rigs.txt", "rigs.bin", "frames.txt", "frames.bin"}) {
    if (IsFile(Join(directory, name))) read_info.has_rig_or_frame_files = true;
  }
  *reconstruction = std::move(model);
  if (info != nullptr) *info = read_info;
  return Status::Ok();
}

const std::vector<std::string> kSupersededFiles = {"cameras.txt",
                                                   "images.txt",
                                                   "points3D.txt",
                                                   "cameras.bin",
                                                   "images.bin",
                                                   "points3D.bin",
                                                   "rigs.txt",
                                                   "rigs.bin",
                                                   "frames.txt",
                                                   "frames.bin",
                                                   "lines2D.txt",
                                                   "lines3D.txt",
                                                   "lines2D_descriptors.bin",
                                                   "lines2D_samples.txt",
                                                   "image_maps.txt",
                                                   "evaluation.json",
                                                   "line_matches.txt"};

Status CheckWritable(const Reconstruction& reconstruction, ModelFormat format) {
  const Status status = ValidateReconstruction(reconstruction);
  if (!status.ok()) return status;
  if (format == ModelFormat::kText) {
    for (const auto& [image_id, image] : reconstruction.images) {
      if (!internal::IsSingleField(image.name)) {
        return Status::Error("image " + std::to_string(image_id) + ": name '" + image.name +
                             "' contains whitespace, which COLMAP's text layout cannot hold (images.txt separates "
                             "its fields by spaces): write the binary layout (--format bin) or rename the image");
      }
    }
  }
  return Status::Ok();
}

Status WriteModel(const std::string& directory, const Reconstruction& reconstruction, ModelFormat format,
                  const LineDescriptors* descriptors, const std::vector<FileContents>& extra_files) {
  const Status status = CheckWritable(reconstruction, format);
  if (!status.ok()) return Status::Error("refusing to write " + directory + ": " + status.message());
  const bool binary = format == ModelFormat::kBinary;
  const std::string extension = ModelFormatName(format);
  DirectoryContents contents;
  contents.files.push_back(
      {"cameras." + extension, binary ? CamerasBinary(reconstruction) : CamerasText(reconstruction)});
  contents.files.push_back({"images." + extension, binary ? ImagesBinary(reconstruction) : ImagesText(reconstruction)});
  contents.files.push_back(
      {"points3D." + extension, binary ? Points3DBinary(reconstruction) : Points3DText(reconstruction)});
  contents.files.push_back({"lines2D.txt", Lines2DText(reconstruction)});
  contents.files.push_back({"lines3D.txt", Lines3DText(reconstruction)});
  if (HasSegmentSamples(reconstruction)) {
    contents.files.push_back({kSegmentSamplesFileName, SegmentSamplesText(reconstruction)});
  }
  if (descriptors != nullptr) {
    std::string bytes;
    const Status described = LineDescriptorsBinary(reconstruction, *descriptors, &bytes);
    if (!described.ok()) {
      return Status::Error(Join(directory, kLineDescriptorsFileName) + ": refusing to write: " + described.message());
    }
    contents.files.push_back({kLineDescriptorsFileName, std::move(bytes)});
  }
  contents.files.insert(contents.files.end(), extra_files.begin(), extra_files.end());
  contents.superseded = kSupersededFiles;
  return WriteDirectoryAtomically(directory, contents);
}

}  // namespace colmap
}  // namespace plucker
