#include "plucker/colmap/io/segment_samples_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "plucker/colmap/io/line_io_text.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

// Two images, three segments, two of them with edge samples (one with a value that needs all 17 digits).
Reconstruction ModelWithSamples() {
  Reconstruction model = testing::MakeModelWithEveryCameraModel();
  int with = 0;
  for (auto& [key, segment] : model.segments2D) {
    if (with == 2) break;
    const Eigen::Vector2d along = segment.p2 - segment.p1;
    segment.samples = {segment.p1 + along / 3.0 + Eigen::Vector2d(0.1, -0.2), segment.p1 + along * (2.0 / 3.0)};
    if (with == 1) segment.samples.push_back(segment.p1 + along * 0.9 + Eigen::Vector2d(1.0 / 3.0, 0.0));
    ++with;
  }
  return model;
}

TEST(SegmentSamplesText, AModelDirectoryKeepsItsSamplesBitExact) {
  const ScratchDirectory dir;
  const Reconstruction model = ModelWithSamples();
  ASSERT_TRUE(HasSegmentSamples(model));
  const Status written = WriteModel(dir.File("model"), model, ModelFormat::kText);
  ASSERT_TRUE(written.ok()) << written.message();
  const std::string file = dir.File("model/lines2D_samples.txt");
  ASSERT_TRUE(std::filesystem::is_regular_file(file));
  Reconstruction read;
  const Status status = ReadModel(dir.File("model"), &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(read.segments2D == model.segments2D);
  EXPECT_EQ(SegmentSamplesText(read), ReadFile(file));
  // lines2D.txt keeps its seven columns.
  EXPECT_EQ(ReadFile(dir.File("model/lines2D.txt")), Lines2DText(model));
}

TEST(SegmentSamplesText, AModelWithoutSamplesHasNoFileAndARewriteDropsAStaleOne) {
  const ScratchDirectory dir;
  Reconstruction model = ModelWithSamples();
  ASSERT_TRUE(WriteModel(dir.File("model"), model, ModelFormat::kText).ok());
  for (auto& [key, segment] : model.segments2D) segment.samples.clear();
  EXPECT_FALSE(HasSegmentSamples(model));
  ASSERT_TRUE(WriteModel(dir.File("model"), model, ModelFormat::kBinary).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.File("model/lines2D_samples.txt")));
  Reconstruction read;
  ASSERT_TRUE(ReadModel(dir.File("model"), &read).ok());
  for (const auto& [key, segment] : read.segments2D) EXPECT_TRUE(segment.samples.empty());
}

TEST(SegmentSamplesText, HeaderStatesTheColumns) {
  Reconstruction model;
  model.images[1].image_id = 1;
  model.segments2D[{1, 0}] = LineSegment2D{1, 0, {0.5, 0.5}, {10.5, 0.5}, kInvalidLine3DId, {{3.5, 0.75}, {7.25, 1}}};
  model.segments2D[{1, 1}] = LineSegment2D{1, 1, {0.5, 0.5}, {0.5, 10.5}, kInvalidLine3DId, {}};
  const std::string text = SegmentSamplesText(model);
  EXPECT_NE(text.find("#   IMAGE_ID, SEGMENT_ID, NUM_SAMPLES, SAMPLES[] as (X, Y)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# Number of segments with samples: 1\n1 0 2 3.5 0.75 7.25 1\n"), std::string::npos) << text;
}

class SegmentSamplesBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    model_.images[1].image_id = 1;
    model_.images[2].image_id = 2;
    model_.segments2D[{1, 0}] = LineSegment2D{1, 0, {0.5, 0.5}, {10.0, 3.0}, kInvalidLine3DId, {}};
    model_.segments2D[{2, 4}] = LineSegment2D{2, 4, {1.5, 2.5}, {11.0, 4.0}, kInvalidLine3DId, {}};
  }
  // Reads a lines2D_samples.txt of these rows (after a comment line); returns the error message, and
  // checks that the model's samples were left as they were.
  std::string Read(const std::string& rows) {
    WriteFile(dir_.File("lines2D_samples.txt"), "# samples\n" + rows);
    Reconstruction model = model_;
    const Status status = ReadSegmentSamplesText(dir_.File("lines2D_samples.txt"), &model);
    EXPECT_FALSE(status.ok());
    EXPECT_TRUE(model == model_);
    return status.message();
  }

  ScratchDirectory dir_;
  Reconstruction model_;
};

TEST_F(SegmentSamplesBadInput, ValidRowsRead) {
  WriteFile(dir_.File("lines2D_samples.txt"), "1 0 1 5 1.5\n2 4 2 4 3 7 3.5\n");
  Reconstruction model = model_;
  const Status status = ReadSegmentSamplesText(dir_.File("lines2D_samples.txt"), &model);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(model.segments2D.at({1, 0}).samples, (std::vector<Eigen::Vector2d>{{5.0, 1.5}}));
  EXPECT_EQ(model.segments2D.at({2, 4}).samples, (std::vector<Eigen::Vector2d>{{4.0, 3.0}, {7.0, 3.5}}));
}

TEST_F(SegmentSamplesBadInput, ErrorsNameTheFileLineAndSegment) {
  const std::string unknown = Read("1 0 1 5 1.5\n2 3 1 5 1.5\n");
  EXPECT_NE(unknown.find("lines2D_samples.txt:3: segment 3 of image 2 is not in the model's lines2D"),
            std::string::npos)
      << unknown;
  const std::string twice = Read("2 4 1 5 3\n2 4 1 6 3\n");
  EXPECT_NE(twice.find("lines2D_samples.txt:3: segment 4 of image 2 is listed twice"), std::string::npos) << twice;
  const std::string short_row = Read("1 0 2 5 1.5 7\n");
  EXPECT_NE(short_row.find("lines2D_samples.txt:2: segment 0 of image 1: NUM_SAMPLES 2 needs 4 coordinates, found 3"),
            std::string::npos)
      << short_row;
  const std::string none = Read("1 0 0\n");
  EXPECT_NE(none.find("NUM_SAMPLES must be at least 1"), std::string::npos) << none;
  const std::string nan = Read("1 0 1 NaN 1.5\n");
  EXPECT_NE(nan.find("lines2D_samples.txt:2: X (field 4): 'NaN' is not finite"), std::string::npos) << nan;
  const std::string huge = Read("1 0 99999999999 5 1.5\n");
  EXPECT_NE(huge.find("lines2D_samples.txt:2: NUM_SAMPLES"), std::string::npos) << huge;
  const std::string fields = Read("1 0\n");
  EXPECT_NE(fields.find("lines2D_samples.txt:2:"), std::string::npos) << fields;
}

TEST(SegmentSamplesText, AModelDirectoryWithABadFileDoesNotRead) {
  const ScratchDirectory dir;
  ASSERT_TRUE(WriteModel(dir.File("model"), ModelWithSamples(), ModelFormat::kText).ok());
  WriteFile(dir.File("model/lines2D_samples.txt"), "1 999999 1 5 1.5\n");
  Reconstruction read;
  const Status status = ReadModel(dir.File("model"), &read);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("lines2D_samples.txt:1: segment 999999 of image 1 is not in the model's lines2D"),
            std::string::npos)
      << status.message();
  EXPECT_TRUE(read.images.empty());
}

TEST(SegmentSamplesChecks, ANonFiniteSampleIsNamedAndNotWritten) {
  Reconstruction model = ModelWithSamples();
  auto& [key, segment] = *model.segments2D.begin();
  segment.samples.back().y() = std::nan("");
  const std::string name = "segment (" + std::to_string(key.first) + ", " + std::to_string(key.second) + ")";
  const Status status = ValidateReconstruction(model);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(name + ": edge sample 1 is not finite"), std::string::npos) << status.message();
  const ScratchDirectory dir;
  EXPECT_FALSE(WriteModel(dir.File("model"), model, ModelFormat::kText).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.File("model")));
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
