#include "plucker/opencv/image_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <new>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "plucker/opencv/image_header.h"

namespace plucker::opencv {

namespace fs = std::filesystem;

namespace {

std::string SizeText(uint64_t width, uint64_t height) {
  return std::to_string(width) + " x " + std::to_string(height) + " px";
}

// Step 1: a regular file, or what it is instead.
Status CheckRegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec.value() == ELOOP) return Status::Error("a symlink loop, not an image");
  if (status.type() == fs::file_type::not_found || (ec && ec.value() == ENOENT)) {
    return Status::Error(fs::is_symlink(fs::symlink_status(path, ec)) ? "a dangling symlink" : "no such file");
  }
  if (ec) return Status::Error("cannot be examined: " + ec.message());
  switch (status.type()) {
    case fs::file_type::regular: return Status::Ok();
    case fs::file_type::directory: return Status::Error("a directory, not an image");
    case fs::file_type::fifo: return Status::Error("a FIFO, not an image (not opened: reading it could block)");
    case fs::file_type::character: return Status::Error("a character device, not an image");
    case fs::file_type::block: return Status::Error("a block device, not an image");
    case fs::file_type::socket: return Status::Error("a socket, not an image");
    default: return Status::Error("not a regular file");
  }
}

Status ReadBytes(const std::string& path, uint64_t max_bytes, std::string* bytes) {
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return Status::Error("cannot be read: " + ec.message());
  if (size == 0) return Status::Error("an empty file");
  if (size > max_bytes) {
    return Status::Error("a file of " + std::to_string(size) + " bytes, above the limit of " +
                         std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  bytes->resize(static_cast<size_t>(size));
  if (!in.read(bytes->data(), static_cast<std::streamsize>(size))) return Status::Error("cannot be read");
  return Status::Ok();
}

Status CheckSize(uint64_t width, uint64_t height, const ImageReadOptions& options, const char* whose) {
  if (width == 0 || height == 0)
    return Status::Error(std::string(whose) + " an empty size, " + SizeText(width, height));
  if (width > options.max_pixels / height) {
    return Status::Error(std::string(whose) + " " + SizeText(width, height) + ", above the limit of " +
                         std::to_string(options.max_pixels) + " pixels");
  }
  const bool expected = options.expected_width != 0 && options.expected_height != 0;
  if (expected && (width != options.expected_width || height != options.expected_height)) {
    return Status::Error(std::string(whose) + " " + SizeText(width, height) + ", but its " +
                         (options.camera.empty() ? std::string("camera") : options.camera) + " is " +
                         SizeText(options.expected_width, options.expected_height));
  }
  return Status::Ok();
}

// Step 3, with OpenCV's exceptions (its own pixel limit, corrupt data) and allocation failures caught.
Status Decode(const std::string& bytes, bool colour, cv::Mat* image) {
  const int flags = (colour ? cv::IMREAD_COLOR : cv::IMREAD_GRAYSCALE) | cv::IMREAD_IGNORE_ORIENTATION;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    *image = cv::imdecode(buffer, flags);
  } catch (const cv::Exception& e) {
    return Status::Error("OpenCV cannot decode it: " + e.msg);
  } catch (const std::bad_alloc&) {
    return Status::Error("not enough memory to decode it");
  }
  if (image->empty()) return Status::Error("OpenCV cannot decode it");
  return Status::Ok();
}

}  // namespace

ImageReadOptions CameraImageReadOptions(const colmap::Camera& camera) {
  ImageReadOptions options;
  options.expected_width = camera.width;
  options.expected_height = camera.height;
  options.camera = "camera " + std::to_string(camera.camera_id);
  return options;
}

Status ReadImageFile(const std::string& path, const ImageReadOptions& options, cv::Mat* image) {
  *image = cv::Mat();
  std::string bytes;
  if (Status status = ReadImageFileBytes(path, options, &bytes); !status.ok()) return status;
  return DecodeImageFileBytes(bytes, options, image);
}

Status ReadImageFileBytes(const std::string& path, const ImageReadOptions& options, std::string* bytes) {
  bytes->clear();
  if (Status status = CheckRegularFile(path); !status.ok()) return status;
  return ReadBytes(path, options.max_file_bytes, bytes);
}

Status DecodeImageFileBytes(const std::string& bytes, const ImageReadOptions& options, cv::Mat* image) {
  *image = cv::Mat();
  if (bytes.size() > static_cast<size_t>(INT32_MAX)) return Status::Error("too large for OpenCV to decode");
  ImageHeader header;
  std::string error;
  switch (ParseImageHeader(bytes, &header, &error)) {
    case HeaderResult::kMalformed: return Status::Error("a broken image header: " + error);
    case HeaderResult::kParsed:
      if (header.width != 0 && header.height != 0) {
        if (Status status = CheckSize(header.width, header.height, options, "its header says"); !status.ok()) {
          return status;
        }
      }
      if (header.truncated) return Status::Error("truncated: " + header.why);
      break;
    case HeaderResult::kUnknownFormat: break;
  }
  if (Status status = Decode(bytes, options.colour, image); !status.ok()) return status;
  if (Status status =
          CheckSize(static_cast<uint64_t>(image->cols), static_cast<uint64_t>(image->rows), options, "the image is");
      !status.ok()) {
    *image = cv::Mat();
    return status;
  }
  return Status::Ok();
}

}  // namespace plucker::opencv
