#include "plucker/colmap/io/line_io_text.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

// The model's images without its lines: what the line readers read into.
Reconstruction ImagesOnly(const Reconstruction& model) {
  Reconstruction images_only = model;
  images_only.segments2D.clear();
  images_only.lines3D.clear();
  return images_only;
}

Status ReadLines(const ScratchDirectory& dir, Reconstruction* model) {
  Status status = ReadLines2DText(dir.File("lines2D.txt"), model);
  if (status.ok()) status = ReadLines3DText(dir.File("lines3D.txt"), model);
  return status;
}

TEST(LineIoText, RoundTripIsBitExact) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  ASSERT_TRUE(ValidateReconstruction(model).ok()) << ValidateReconstruction(model).message();
  WriteFile(dir.File("lines2D.txt"), Lines2DText(model));
  WriteFile(dir.File("lines3D.txt"), Lines3DText(model));
  Reconstruction read = ImagesOnly(model);
  const Status status = ReadLines(dir, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(read.segments2D.size(), model.segments2D.size());
  EXPECT_EQ(read.lines3D.size(), 3u);
  EXPECT_TRUE(read.segments2D == model.segments2D);
  EXPECT_TRUE(read.lines3D == model.lines3D);
  EXPECT_EQ(Lines2DText(read), ReadFile(dir.File("lines2D.txt")));
  EXPECT_EQ(Lines3DText(read), ReadFile(dir.File("lines3D.txt")));
}

TEST(LineIoText, HeadersStateTheColumns) {
  Reconstruction model;
  model.images[1].image_id = 1;
  model.segments2D[{1, 0}] = LineSegment2D{1, 0, {0.5, 0.5}, {10.25, 3.0}, kInvalidLine3DId, {}};
  const std::string lines2D = Lines2DText(model);
  EXPECT_EQ(lines2D.rfind("# 2D line segment list with one line of data per segment:\n"
                          "#   IMAGE_ID, SEGMENT_ID, X1, Y1, X2, Y2, LINE3D_ID\n",
                          0),
            0u);
  EXPECT_NE(lines2D.find("\n1 0 0.5 0.5 10.25 3 -1\n"), std::string::npos) << lines2D;
  EXPECT_NE(Lines3DText(model).find(
                "#   LINE3D_ID, MX, MY, MZ, DX, DY, DZ, P1X, P1Y, P1Z, P2X, P2Y, P2Z, ERROR, TRACK[] as (IMAGE_ID, "
                "SEGMENT_ID)\n"),
            std::string::npos);
}

class LineIoTextBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    model_.images[1].image_id = 1;
    model_.images[2].image_id = 2;
    model_.segments2D[{1, 0}] = LineSegment2D{1, 0, {0.5, 0.5}, {10.0, 3.0}, 7, {}};
    model_.segments2D[{2, 4}] = LineSegment2D{2, 4, {1.5, 2.5}, {11.0, 4.0}, 7, {}};
    model_.segments2D[{2, 5}] = LineSegment2D{2, 5, {1.5, 2.5}, {11.0, 4.0}, kInvalidLine3DId, {}};
    Line3D line;
    line.line3D_id = 7;
    line.p1 = {0.0, 0.0, 1.0};
    line.p2 = {1.0, 0.0, 1.0};
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
    line.error = 0.5;
    line.track = {{1, 0}, {2, 4}};
    model_.lines3D[7] = line;
    lines2D_ = Lines2DText(model_);
    lines3D_ = Lines3DText(model_);
  }
  // Reads lines2D / lines3D with one data row replaced; returns the error message.
  std::string Read(const std::string& lines2D, const std::string& lines3D) {
    WriteFile(dir_.File("lines2D.txt"), lines2D);
    WriteFile(dir_.File("lines3D.txt"), lines3D);
    Reconstruction model = ImagesOnly(model_);
    const Status status = ReadLines(dir_, &model);
    EXPECT_FALSE(status.ok());
    return status.message();
  }
  static std::string Replace(std::string text, const std::string& prefix, const std::string& row) {
    const size_t at = text.find("\n" + prefix);
    EXPECT_NE(at, std::string::npos);
    text.replace(at + 1, text.find('\n', at + 1) - at - 1, row);
    return text;
  }

  ScratchDirectory dir_;
  Reconstruction model_;
  std::string lines2D_;
  std::string lines3D_;
};

TEST_F(LineIoTextBadInput, ValidFilesRead) {
  WriteFile(dir_.File("lines2D.txt"), lines2D_);
  WriteFile(dir_.File("lines3D.txt"), lines3D_);
  Reconstruction model = ImagesOnly(model_);
  const Status status = ReadLines(dir_, &model);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(model == model_);
}

TEST_F(LineIoTextBadInput, MissingOrNonNumericFieldsAndNaN) {
  const std::string missing = Read(Replace(lines2D_, "2 4 ", "2 4 1.5 2.5 11"), lines3D_);
  EXPECT_NE(missing.find("lines2D.txt:7: expected 7 fields"), std::string::npos) << missing;
  const std::string word = Read(Replace(lines2D_, "2 4 ", "2 4 1.5 2.5 eleven 4 7"), lines3D_);
  EXPECT_NE(word.find("lines2D.txt:7: X2 (field 5): 'eleven' is not a number"), std::string::npos) << word;
  const std::string nan = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 NaN 1 0 2 4"));
  EXPECT_NE(nan.find("lines3D.txt:6: ERROR (field 14): 'NaN' is not finite"), std::string::npos) << nan;
}

TEST_F(LineIoTextBadInput, DuplicateIds) {
  const std::string segment = Read(lines2D_ + "2 5 0 0 1 1 -1\n", lines3D_);
  EXPECT_NE(segment.find("lines2D.txt:9: duplicate SEGMENT_ID 5 in image 2"), std::string::npos) << segment;
  const std::string line = Read(lines2D_, lines3D_ + "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5\n");
  EXPECT_NE(line.find("lines3D.txt:7: duplicate LINE3D_ID 7"), std::string::npos) << line;
}

TEST_F(LineIoTextBadInput, TrackReferencesMissingImageOrSegment) {
  const std::string image = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5 1 0 9 4"));
  EXPECT_NE(image.find("lines3D.txt:6: track element (9, 4): IMAGE_ID is not in the model's images"), std::string::npos)
      << image;
  const std::string segment = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5 1 0 2 3"));
  EXPECT_NE(segment.find("lines3D.txt:6: track element (2, 3): no such segment in lines2D"), std::string::npos)
      << segment;
  const std::string other = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5 1 0 2 4 2 5"));
  EXPECT_NE(other.find("lines3D.txt:6: track element (2, 5): that segment's LINE3D_ID is not 7"), std::string::npos)
      << other;
  const std::string unknown_image = Read(lines2D_ + "3 0 0 0 1 1 -1\n", lines3D_);
  EXPECT_NE(unknown_image.find("lines2D.txt:9: IMAGE_ID 3 is not in the model's images"), std::string::npos)
      << unknown_image;
}

TEST_F(LineIoTextBadInput, SegmentsAndTracksMustAgree) {
  // Segment (2, 4) claims line 7 but the track of 7 leaves it out.
  const std::string left_out = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5 1 0"));
  EXPECT_NE(left_out.find("lines2D.txt: segment (2, 4): LINE3D_ID 7 but the track of that line"), std::string::npos)
      << left_out;
}

TEST_F(LineIoTextBadInput, ALineIdWithoutALines3DRowIsAnUntriangulatedTrack) {
  // Input models carry their correspondences before triangulation: segments share a LINE3D_ID that
  // lines3D.txt does not hold yet. That is valid, not an error.
  WriteFile(dir_.File("lines2D.txt"), Replace(lines2D_, "2 5 ", "2 5 1.5 2.5 11 4 8"));
  WriteFile(dir_.File("lines3D.txt"), lines3D_);
  Reconstruction model = ImagesOnly(model_);
  const Status status = ReadLines(dir_, &model);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(model.segments2D.at({2, 5}).line3D_id, 8u);
  EXPECT_EQ(model.lines3D.count(8), 0u);
}

TEST_F(LineIoTextBadInput, PluckerCoordinatesMustBeAUnitLine) {
  const std::string norm = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 2 0 0 0 0 0 1 0.5 1 0 2 4"));
  EXPECT_NE(norm.find("lines3D.txt:6: Plücker coordinates (M; D) must have unit norm, |(M; D)| = 2"), std::string::npos)
      << norm;
  const std::string zero_direction = Read(lines2D_, Replace(lines3D_, "7 ", "7 1 0 0 0 0 0 0 0 0 0 0 1 0.5 1 0 2 4"));
  EXPECT_NE(zero_direction.find("lines3D.txt:6: direction D is zero"), std::string::npos) << zero_direction;
  const std::string klein = Read(lines2D_, Replace(lines3D_, "7 ", "7 0.6 0 0 0.8 0 0 0 0 0 0 0 1 0.5 1 0 2 4"));
  EXPECT_NE(klein.find("lines3D.txt:6: Plücker coordinates violate the Klein constraint"), std::string::npos) << klein;
  const std::string odd = Read(lines2D_, Replace(lines3D_, "7 ", "7 0 0 0 0 0 1 0 0 0 0 0 1 0.5 1 0 2"));
  EXPECT_NE(odd.find("lines3D.txt:6: TRACK[] must be pairs"), std::string::npos) << odd;
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
