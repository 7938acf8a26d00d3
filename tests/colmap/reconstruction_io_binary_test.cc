#include "plucker/colmap/io/reconstruction_io_binary.h"

#include <gtest/gtest.h>

#include <cstring>

#include "plucker/colmap/io/reconstruction_io_text.h"
#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

Status ReadAll(const ScratchDirectory& dir, Reconstruction* model) {
  Status status = ReadCamerasBinary(dir.File("cameras.bin"), model);
  if (status.ok()) status = ReadImagesBinary(dir.File("images.bin"), model);
  if (status.ok()) status = ReadPoints3DBinary(dir.File("points3D.bin"), model);
  return status;
}

void WriteAll(const ScratchDirectory& dir, const Reconstruction& model) {
  WriteFile(dir.File("cameras.bin"), CamerasBinary(model));
  WriteFile(dir.File("images.bin"), ImagesBinary(model));
  WriteFile(dir.File("points3D.bin"), Points3DBinary(model));
}

Reconstruction ModelWithoutLines() {
  Reconstruction model = testing::MakeModelWithEveryCameraModel();
  model.segments2D.clear();
  model.lines3D.clear();
  return model;
}

void PutU64(std::string* bytes, size_t offset, uint64_t value) {
  for (int i = 0; i < 8; ++i) (*bytes)[offset + i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

TEST(ReconstructionIoBinary, RoundTripIsBitExactForEveryCameraModel) {
  const ScratchDirectory dir;
  const Reconstruction model = ModelWithoutLines();
  WriteAll(dir, model);
  Reconstruction read;
  const Status status = ReadAll(dir, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(read == model);
  EXPECT_EQ(CamerasBinary(read), ReadFile(dir.File("cameras.bin")));
  EXPECT_EQ(ImagesBinary(read), ReadFile(dir.File("images.bin")));
  EXPECT_EQ(Points3DBinary(read), ReadFile(dir.File("points3D.bin")));
}

// text → binary → text gives the text bytes back, and binary → text → binary the binary bytes.
TEST(ReconstructionIoBinary, TextAndBinaryRoundTripEachOther) {
  const ScratchDirectory dir;
  const Reconstruction model = ModelWithoutLines();
  WriteFile(dir.File("cameras.txt"), CamerasText(model));
  WriteFile(dir.File("images.txt"), ImagesText(model));
  WriteFile(dir.File("points3D.txt"), Points3DText(model));
  Reconstruction from_text;
  ASSERT_TRUE(ReadCamerasText(dir.File("cameras.txt"), &from_text).ok());
  ASSERT_TRUE(ReadImagesText(dir.File("images.txt"), &from_text).ok());
  ASSERT_TRUE(ReadPoints3DText(dir.File("points3D.txt"), &from_text).ok());
  WriteAll(dir, from_text);
  Reconstruction from_binary;
  const Status status = ReadAll(dir, &from_binary);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(from_binary == model);
  EXPECT_EQ(CamerasText(from_binary), ReadFile(dir.File("cameras.txt")));
  EXPECT_EQ(ImagesText(from_binary), ReadFile(dir.File("images.txt")));
  EXPECT_EQ(Points3DText(from_binary), ReadFile(dir.File("points3D.txt")));
}

// The byte layout, written out by hand (COLMAP 3.8's reconstruction.cc / pycolmap's read_write_model).
TEST(ReconstructionIoBinary, LayoutIsCOLMAPs) {
  Reconstruction model;
  model.cameras[3] = Camera{3, PinholeCameraModel::kModelId, 640, 480, {500.0, 501.0, 320.0, 240.0}};
  Image image;
  image.image_id = 9;
  image.name = "ab";
  image.camera_id = 3;
  image.points2D = {Point2D{{1.5, 2.5}, 4}};
  model.images[9] = image;
  Point3D point;
  point.point3D_id = 4;
  point.rgb = {1, 2, 3};
  point.track = {{9, 0}};
  model.points3D[4] = point;

  const std::string cameras = CamerasBinary(model);
  ASSERT_EQ(cameras.size(), 8u + 4 + 4 + 8 + 8 + 4 * 8);
  EXPECT_EQ(cameras.substr(0, 8), std::string("\x01\0\0\0\0\0\0\0", 8));     // u64 count
  EXPECT_EQ(cameras.substr(8, 4), std::string("\x03\0\0\0", 4));             // u32 camera_id
  EXPECT_EQ(cameras.substr(12, 4), std::string("\x01\0\0\0", 4));            // i32 model_id
  EXPECT_EQ(cameras.substr(16, 8), std::string("\x80\x02\0\0\0\0\0\0", 8));  // u64 width 640
  double fx;
  std::memcpy(&fx, cameras.data() + 32, 8);
  EXPECT_EQ(fx, 500.0);

  const std::string images = ImagesBinary(model);
  ASSERT_EQ(images.size(), 8u + 4 + 7 * 8 + 4 + 3 + 8 + 3 * 8);
  EXPECT_EQ(images.substr(8 + 4 + 56 + 4, 3), std::string("ab\0", 3));
  EXPECT_EQ(images.substr(images.size() - 8, 8), std::string("\x04\0\0\0\0\0\0\0", 8));  // u64 point3D_id

  const std::string points = Points3DBinary(model);
  ASSERT_EQ(points.size(), 8u + 8 + 24 + 3 + 8 + 8 + 8);
  EXPECT_EQ(points.substr(8 + 8 + 24, 3), "\x01\x02\x03");
  EXPECT_EQ(points.substr(points.size() - 8, 8), std::string("\x09\0\0\0\0\0\0\0", 8));  // u32, u32

  // A keypoint without a 3D point is 2^64 - 1.
  model.points3D.clear();
  model.images[9].points2D[0].point3D_id = kInvalidPoint3DId;
  EXPECT_EQ(ImagesBinary(model).substr(images.size() - 8, 8), std::string(8, '\xff'));
}

class ReconstructionIoBinaryBadInput : public ::testing::Test {
 protected:
  void SetUp() override { WriteAll(dir_, ModelWithoutLines()); }
  std::string Bytes(const std::string& file) const { return ReadFile(dir_.File(file)); }
  std::string ReadWith(const std::string& file, const std::string& bytes) {
    WriteFile(dir_.File(file), bytes);
    Reconstruction model;
    const Status status = ReadAll(dir_, &model);
    EXPECT_FALSE(status.ok());
    return status.message();
  }
  ScratchDirectory dir_;
};

TEST_F(ReconstructionIoBinaryBadInput, Truncated) {
  std::string cameras = Bytes("cameras.bin");
  cameras.resize(cameras.size() - 3);
  const std::string message = ReadWith("cameras.bin", cameras);
  EXPECT_NE(message.find("cameras.bin: byte offset " + std::to_string(cameras.size() - 5) +
                         ": file ends inside camera parameter (needs 8 bytes, 5 left)"),
            std::string::npos)
      << message;
  WriteFile(dir_.File("cameras.bin"), CamerasBinary(ModelWithoutLines()));
  // Cut inside the last image: its keypoint count no longer fits.
  std::string images = Bytes("images.bin");
  images.resize(images.size() - 3);
  const std::string keypoints = ReadWith("images.bin", images);
  EXPECT_NE(keypoints.find("images.bin: byte offset "), std::string::npos) << keypoints;
  EXPECT_NE(keypoints.find("count of points2D 6 needs at least 24 bytes each, but only 141 bytes are left"),
            std::string::npos)
      << keypoints;
  const std::string empty = ReadWith("images.bin", "");
  EXPECT_NE(empty.find("images.bin: byte offset 0: file ends inside num_images"), std::string::npos) << empty;
}

TEST_F(ReconstructionIoBinaryBadInput, HugeCountsAreRejectedBeforeAllocating) {
  std::string points = Bytes("points3D.bin");
  PutU64(&points, 0, uint64_t{1} << 61);
  const std::string message = ReadWith("points3D.bin", points);
  EXPECT_NE(message.find("points3D.bin: byte offset 8: count of points3D 2305843009213693952"), std::string::npos)
      << message;
  WriteFile(dir_.File("points3D.bin"), Points3DBinary(ModelWithoutLines()));

  // A keypoint count inside the first image: after u64 count, u32 id, 7 doubles, u32 camera id, name.
  std::string images = Bytes("images.bin");
  const size_t name_end = images.find('\0', 8 + 4 + 56 + 4);
  PutU64(&images, name_end + 1, ~uint64_t{0});
  const std::string keypoints = ReadWith("images.bin", images);
  EXPECT_NE(keypoints.find("images.bin: byte offset " + std::to_string(name_end + 9) + ": count of points2D"),
            std::string::npos)
      << keypoints;
}

TEST_F(ReconstructionIoBinaryBadInput, BadModelId) {
  std::string cameras = Bytes("cameras.bin");
  cameras[12] = 99;  // model_id of the first camera
  const std::string message = ReadWith("cameras.bin", cameras);
  EXPECT_NE(message.find("cameras.bin: byte offset 12: camera "), std::string::npos) << message;
  EXPECT_NE(message.find("unknown camera model id 99"), std::string::npos) << message;
  cameras[12] = '\xff';  // -1 and beyond: negative ids
  cameras[13] = cameras[14] = cameras[15] = '\xff';
  EXPECT_NE(ReadWith("cameras.bin", cameras).find("unknown camera model id -1"), std::string::npos);
}

TEST_F(ReconstructionIoBinaryBadInput, NaN) {
  std::string points = Bytes("points3D.bin");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&points[8 + 8 + 8], &nan, 8);  // y of the first point
  const std::string message = ReadWith("points3D.bin", points);
  EXPECT_NE(message.find("points3D.bin: byte offset 24: y is not finite"), std::string::npos) << message;
}

TEST_F(ReconstructionIoBinaryBadInput, DuplicateId) {
  Reconstruction model = ModelWithoutLines();
  std::string cameras = CamerasBinary(model);
  // Append a copy of the first camera record and bump the count.
  const size_t first_record_size = 4 + 4 + 8 + 8 + 8 * CameraModelNumParams(model.cameras.begin()->second.model_id);
  cameras += cameras.substr(8, first_record_size);
  PutU64(&cameras, 0, model.cameras.size() + 1);
  const std::string message = ReadWith("cameras.bin", cameras);
  EXPECT_NE(message.find("cameras.bin: byte offset " + std::to_string(cameras.size() - first_record_size) +
                         ": duplicate camera_id"),
            std::string::npos)
      << message;
}

TEST_F(ReconstructionIoBinaryBadInput, TrackReferencesMissingImage) {
  Reconstruction model = ModelWithoutLines();
  const image_t image_id = model.points3D.begin()->second.track[0].image_id;
  model.images.erase(image_id);
  for (auto& [id, point] : model.points3D) {
    for (auto& element : point.track) element.image_id = element.image_id == image_id ? 4000 : element.image_id;
  }
  WriteFile(dir_.File("images.bin"), ImagesBinary(model));
  const std::string message = ReadWith("points3D.bin", Points3DBinary(model));
  EXPECT_NE(
      message.find("points3D.bin: byte offset 59: 3D point 1000: track element (4000, 0): image is not in images"),
      std::string::npos)
      << message;
}

TEST_F(ReconstructionIoBinaryBadInput, TrailingBytes) {
  const std::string message = ReadWith("cameras.bin", Bytes("cameras.bin") + "x");
  EXPECT_NE(message.find("1 unexpected bytes after the last record"), std::string::npos) << message;
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
