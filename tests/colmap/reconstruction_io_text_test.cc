#include "plucker/colmap/io/reconstruction_io_text.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

// Reads cameras, images and points3D in order, stopping at the first error.
Status ReadAll(const ScratchDirectory& dir, Reconstruction* model) {
  Status status = ReadCamerasText(dir.File("cameras.txt"), model);
  if (status.ok()) status = ReadImagesText(dir.File("images.txt"), model);
  if (status.ok()) status = ReadPoints3DText(dir.File("points3D.txt"), model);
  return status;
}

void WriteAll(const ScratchDirectory& dir, const Reconstruction& model) {
  WriteFile(dir.File("cameras.txt"), CamerasText(model));
  WriteFile(dir.File("images.txt"), ImagesText(model));
  WriteFile(dir.File("points3D.txt"), Points3DText(model));
}

TEST(ReconstructionIoText, RoundTripIsBitExactForEveryCameraModel) {
  const ScratchDirectory dir;
  Reconstruction model = testing::MakeModelWithEveryCameraModel();
  model.segments2D.clear();
  model.lines3D.clear();
  WriteAll(dir, model);
  Reconstruction read;
  const Status status = ReadAll(dir, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(read.cameras.size(), 11u);
  EXPECT_TRUE(read == model);
  // Writing again gives the same bytes.
  EXPECT_EQ(CamerasText(read), ReadFile(dir.File("cameras.txt")));
  EXPECT_EQ(ImagesText(read), ReadFile(dir.File("images.txt")));
  EXPECT_EQ(Points3DText(read), ReadFile(dir.File("points3D.txt")));
}

TEST(ReconstructionIoText, HeadersAndRowsLookLikeCOLMAPs) {
  Reconstruction model;
  model.cameras[1] = Camera{1, 1, 640, 480, {500.0, 501.5, 320.0, 240.0}};
  Image image;
  image.image_id = 4;
  image.name = "a.jpg";
  image.camera_id = 1;
  image.points2D = {Point2D{{10.5, 20.25}, kInvalidPoint3DId}};
  model.images[4] = image;
  EXPECT_EQ(CamerasText(model),
            "# Camera list with one line of data per camera:\n"
            "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
            "# Number of cameras: 1\n"
            "1 PINHOLE 640 480 500 501.5 320 240\n");
  EXPECT_EQ(ImagesText(model),
            "# Image list with two lines of data per image:\n"
            "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
            "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
            "# Number of images: 1, mean observations per image: 0\n"
            "4 1 0 0 0 0 0 0 1 a.jpg\n"
            "10.5 20.25 -1\n");
  EXPECT_EQ(Points3DText(model),
            "# 3D point list with one line of data per point:\n"
            "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
            "# Number of points: 0, mean track length: 0\n");
  // 17 significant digits, as COLMAP's precision(17).
  model.cameras[1].params[0] = 0.1;
  EXPECT_NE(CamerasText(model).find(" 0.10000000000000001 "), std::string::npos);
}

// A model as COLMAP writes it (from COLMAP's format documentation), with an image without keypoints
// (its POINTS2D line is empty), a trailing space, and CRLF line ends.
TEST(ReconstructionIoText, ReadsCOLMAPWrittenFiles) {
  const ScratchDirectory dir;
  WriteFile(dir.File("cameras.txt"),
            "# Camera list with one line of data per camera:\n"
            "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
            "# Number of cameras: 3\n"
            "1 SIMPLE_PINHOLE 3072 2304 2559.81 1536 1152\n"
            "2 PINHOLE 3072 2304 2560.56 2560.56 1536 1152\n"
            "3 SIMPLE_RADIAL 3072 2304 2559.69 1536 1152 -0.0218531\r\n");
  WriteFile(dir.File("images.txt"),
            "# Image list with two lines of data per image:\n"
            "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
            "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
            "# Number of images: 2, mean observations per image: 0.5\n"
            "1 0.851773 0.0165051 0.503764 -0.142941 -0.737434 1.02973 3.74354 1 P1180141.JPG\n"
            "2362.39 248.498 -1 1784.7 268.254 -1 1784.7 268.254 7 \n"
            "2 0.851773 0.0165051 0.503764 -0.142941 -0.737434 1.02973 3.74354 3 P1180142.JPG\n"
            "\n");
  WriteFile(dir.File("points3D.txt"),
            "# 3D point list with one line of data per point:\n"
            "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
            "# Number of points: 1, mean track length: 1\n"
            "7 0.5 -1.25 3e2 255 128 0 0.75 1 2\n");
  Reconstruction model;
  const Status status = ReadAll(dir, &model);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(model.cameras.size(), 3u);
  EXPECT_EQ(model.cameras.at(3).model_id, SimpleRadialCameraModel::kModelId);
  EXPECT_EQ(model.cameras.at(3).params.back(), -0.0218531);
  ASSERT_EQ(model.images.size(), 2u);
  EXPECT_EQ(model.images.at(1).name, "P1180141.JPG");
  EXPECT_EQ(model.images.at(1).cam_from_world.rotation.w(), 0.851773);
  EXPECT_EQ(model.images.at(1).cam_from_world.translation.z(), 3.74354);
  ASSERT_EQ(model.images.at(1).points2D.size(), 3u);
  EXPECT_FALSE(model.images.at(1).points2D[0].HasPoint3D());
  EXPECT_EQ(model.images.at(1).points2D[2].point3D_id, 7u);
  EXPECT_TRUE(model.images.at(2).points2D.empty());
  EXPECT_EQ(model.points3D.at(7).xyz, Eigen::Vector3d(0.5, -1.25, 300.0));
  EXPECT_EQ(model.points3D.at(7).rgb(1), 128);
  EXPECT_EQ(model.points3D.at(7).track, (std::vector<TrackElement>{{1, 2}}));
}

class ReconstructionIoTextBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    model_.cameras[1] = Camera{1, 1, 640, 480, {500.0, 500.0, 320.0, 240.0}};
    Image image;
    image.image_id = 2;
    image.name = "a.jpg";
    image.camera_id = 1;
    image.points2D = {Point2D{{10.5, 20.25}, 5}, Point2D{{11.5, 21.25}, kInvalidPoint3DId}};
    model_.images[2] = image;
    Point3D point;
    point.point3D_id = 5;
    point.track = {{2, 0}};
    model_.points3D[5] = point;
    WriteAll(dir_, model_);
  }
  // Replaces `file`'s first line that starts with `prefix` and reads the model; returns the message.
  std::string ReadWithLine(const std::string& file, const std::string& prefix, const std::string& replacement) {
    const std::string original = ReadFile(dir_.File(file));
    std::string contents = original;
    const size_t at = contents.find("\n" + prefix);
    EXPECT_NE(at, std::string::npos) << prefix;
    const size_t end = contents.find('\n', at + 1);
    contents.replace(at + 1, end - at - 1, replacement);
    WriteFile(dir_.File(file), contents);
    Reconstruction model;
    const Status status = ReadAll(dir_, &model);
    EXPECT_FALSE(status.ok());
    WriteFile(dir_.File(file), original);
    return status.message();
  }

  ScratchDirectory dir_;
  Reconstruction model_;
};

TEST_F(ReconstructionIoTextBadInput, ValidFilesRead) {
  Reconstruction model;
  const Status status = ReadAll(dir_, &model);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(model == model_);
}

TEST_F(ReconstructionIoTextBadInput, NonNumericField) {
  const std::string message = ReadWithLine("cameras.txt", "1 PINHOLE", "1 PINHOLE 640 480 500 abc 320 240");
  EXPECT_NE(message.find("cameras.txt:4: "), std::string::npos) << message;
  EXPECT_NE(message.find("'abc' is not a number"), std::string::npos) << message;
}

TEST_F(ReconstructionIoTextBadInput, MissingFields) {
  const std::string message = ReadWithLine("cameras.txt", "1 PINHOLE", "1 PINHOLE 640");
  EXPECT_NE(message.find("cameras.txt:4: expected at least 4 fields"), std::string::npos) << message;
  const std::string params = ReadWithLine("cameras.txt", "1 PINHOLE", "1 PINHOLE 640 480 500 500 320");
  EXPECT_NE(params.find("cameras.txt:4: camera model PINHOLE takes 4 parameters"), std::string::npos) << params;
}

TEST_F(ReconstructionIoTextBadInput, UnknownCameraModel) {
  const std::string message = ReadWithLine("cameras.txt", "1 PINHOLE", "1 RAD_TAN_THIN_PRISM_FISHEYE 640 480 1 2 3");
  EXPECT_NE(message.find("cameras.txt:4: unknown camera model 'RAD_TAN_THIN_PRISM_FISHEYE'"), std::string::npos)
      << message;
}

TEST_F(ReconstructionIoTextBadInput, NaNAndInf) {
  const std::string nan = ReadWithLine("images.txt", "2 1 0", "2 nan 0 0 0 0 0 0 1 a.jpg");
  EXPECT_NE(nan.find("images.txt:5: QW (field 2): 'nan' is not finite"), std::string::npos) << nan;
  const std::string inf = ReadWithLine("points3D.txt", "5 0", "5 0 inf 0 0 0 0 -1 2 0");
  EXPECT_NE(inf.find("points3D.txt:4: Y (field 3): 'inf' is not finite"), std::string::npos) << inf;
}

TEST_F(ReconstructionIoTextBadInput, QuaternionsWhoseNormOverflowsOrUnderflowsGiveTheirRotation) {
  // QW = QX = 1e300: |q| overflows to inf, and a plain normalisation gave the identity.
  const Eigen::Matrix3d expected = Eigen::Quaterniond(1.0, 1.0, 0.0, 0.0).normalized().toRotationMatrix();
  for (const char* q : {"1e300 1e300 0 0", "1e-300 1e-300 0 0", "4.9e-324 4.9e-324 0 0"}) {
    std::string contents = ReadFile(dir_.File("images.txt"));
    const size_t at = contents.find("\n2 1 0 0 0");
    ASSERT_NE(at, std::string::npos);
    contents.replace(at + 3, 7, q);
    WriteFile(dir_.File("images.txt"), contents);
    Reconstruction model;
    const Status status = ReadAll(dir_, &model);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_LT((model.images.at(2).cam_from_world.RotationMatrix() - expected).norm(), 1e-15) << q;
    WriteAll(dir_, model_);
  }
  const std::string zero = ReadWithLine("images.txt", "2 1 0", "2 0 0 0 0 0 0 0 1 a.jpg");
  EXPECT_NE(zero.find("images.txt:5: quaternion (QW, QX, QY, QZ) is zero"), std::string::npos) << zero;
}

TEST_F(ReconstructionIoTextBadInput, DuplicateId) {
  std::string contents = ReadFile(dir_.File("cameras.txt"));
  contents += "1 SIMPLE_PINHOLE 640 480 500 320 240\n";
  WriteFile(dir_.File("cameras.txt"), contents);
  Reconstruction model;
  const Status status = ReadAll(dir_, &model);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cameras.txt:5: duplicate CAMERA_ID 1"), std::string::npos) << status.message();
}

TEST_F(ReconstructionIoTextBadInput, TrackReferencesMissingImageOrKeypoint) {
  const std::string image = ReadWithLine("points3D.txt", "5 0", "5 0 0 0 0 0 0 -1 9 0");
  EXPECT_NE(image.find("points3D.txt:4: track refers to IMAGE_ID 9, which is not in images"), std::string::npos)
      << image;
  const std::string keypoint = ReadWithLine("points3D.txt", "5 0", "5 0 0 0 0 0 0 -1 2 7");
  EXPECT_NE(keypoint.find("points3D.txt:4: track refers to POINT2D_IDX 7 of image 2"), std::string::npos) << keypoint;
}

TEST_F(ReconstructionIoTextBadInput, TrackListsAnElementTwiceOrLeavesOneOut) {
  const std::string twice = ReadWithLine("points3D.txt", "5 0", "5 0 0 0 0 0 0 -1 2 0 2 0");
  EXPECT_NE(twice.find("points3D.txt:4: track lists (2, 0) twice"), std::string::npos) << twice;
  const std::string left_out = ReadWithLine("points3D.txt", "5 0", "5 0 0 0 0 0 0 -1");
  EXPECT_NE(left_out.find("images.txt: image 2, point2D 0: POINT3D_ID 5 but the track of that point in"),
            std::string::npos)
      << left_out;
}

TEST_F(ReconstructionIoTextBadInput, KeypointReferencesMissingPoint) {
  const std::string message = ReadWithLine("images.txt", "10.5", "10.5 20.25 5 11.5 21.25 6");
  EXPECT_NE(message.find("images.txt: image 2, point2D 1: POINT3D_ID 6 is not in"), std::string::npos) << message;
}

TEST_F(ReconstructionIoTextBadInput, ImageWithUnknownCameraOrSpaceInName) {
  const std::string camera = ReadWithLine("images.txt", "2 1 0", "2 1 0 0 0 0 0 0 3 a.jpg");
  EXPECT_NE(camera.find("images.txt:5: CAMERA_ID 3 is not in cameras"), std::string::npos) << camera;
  const std::string name = ReadWithLine("images.txt", "2 1 0", "2 1 0 0 0 0 0 0 1 my image.jpg");
  EXPECT_NE(name.find("images.txt:5: expected 10 fields"), std::string::npos) << name;
  EXPECT_NE(name.find("cannot contain spaces"), std::string::npos) << name;
}

TEST_F(ReconstructionIoTextBadInput, OddTriplesAndAMissingLastPointsLine) {
  const std::string odd = ReadWithLine("images.txt", "10.5", "10.5 20.25 5 11.5");
  EXPECT_NE(odd.find("images.txt:6: POINTS2D[] of image 2 must be triples"), std::string::npos) << odd;
  // Like COLMAP, an image line at the very end without its POINTS2D line has no keypoints.
  std::string contents = ReadFile(dir_.File("images.txt"));
  contents += "3 1 0 0 0 0 0 0 1 b.jpg";
  WriteFile(dir_.File("images.txt"), contents);
  Reconstruction model;
  const Status status = ReadAll(dir_, &model);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(model.images.at(3).points2D.empty());
}

TEST_F(ReconstructionIoTextBadInput, MissingFileIsNamed) {
  Reconstruction model;
  const Status status = ReadCamerasText(dir_.File("nope.txt"), &model);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("nope.txt: cannot open"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
