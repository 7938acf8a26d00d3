// map-lines as a cluster runs it (map_lines_job.h, map_lines_tasks.h), in one process: every task through
// its bytes, results added in a shuffled order, shipped images; the map must be MapLines' bit for bit.
// On VGG's model house (skipped when ../shared is absent); corrupt and foreign task bytes are refused.
#include "plucker/steps/map_lines_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/vgg/vgg_dataset.h"
#include "plucker/vgg/vgg_import.h"

#include "support/test_directory.h"

namespace plucker::steps {
namespace {

namespace fs = std::filesystem;

class MapLinesJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    if (!fs::exists(data_ + "/images"))
      GTEST_SKIP() << "VGG model house not found at " << data_ << " (../shared is absent)";
    std::string error;
    const auto dataset = vgg::ReadVggDataset(data_, &error);
    ASSERT_TRUE(dataset) << error;
    vgg::VggImport imported;
    ASSERT_TRUE(vgg::ImportVgg(*dataset, &imported, &error)) << error;
    model_ = imported.input;
    model_.segments2D.clear();
    model_.lines3D.clear();
    maps_ = imported.image_maps;
    options_.map.num_threads = 1;
    options_.detection.num_threads = 1;
  }

  // The job with each task through bytes, results added in the order `seed` shuffles them into.
  Status RunJob(const std::string& images, bool ship, unsigned seed, colmap::Reconstruction* model,
                colmap::LineDescriptors* descriptors, MapLinesReport* report) {
    if (Status status = MapLinesJob::Check(images, options_); !status.ok()) return status;
    MapLinesJob job(model_, images, maps_, options_);
    std::mt19937 random(seed);
    std::vector<colmap::image_t> ids = job.ImageIds();
    std::shuffle(ids.begin(), ids.end(), random);
    for (colmap::image_t id : ids) {
      std::string task, result;
      EXPECT_TRUE(job.DetectionTask(id, ship, &task).ok());
      EXPECT_TRUE(RunDetectionTask(task, &result).ok());
      EXPECT_TRUE(job.AddDetection(result).ok());
    }
    if (Status status = job.PrepareMatching(); !status.ok()) return status;
    ids = job.MatchingImageIds();
    std::shuffle(ids.begin(), ids.end(), random);
    for (colmap::image_t id : ids) {
      std::string task, result;
      EXPECT_TRUE(job.MatchingTask(id, &task).ok());
      EXPECT_TRUE(RunMatchingTask(task, &result).ok());
      EXPECT_TRUE(job.AddMatching(result).ok());
    }
    return job.Finish(model, descriptors, report);
  }

  std::string data_;
  colmap::Reconstruction model_;
  colmap::ImageMaps maps_;
  MapLinesOptions options_;
};

void ExpectSameMap(const colmap::Reconstruction& a, const colmap::LineDescriptors& da, const MapLinesReport& ra,
                   const colmap::Reconstruction& b, const colmap::LineDescriptors& db, const MapLinesReport& rb) {
  EXPECT_EQ(a, b);  // segments, their LINE3D_IDs and the lines, bit for bit
  EXPECT_EQ(da, db);
  EXPECT_EQ(colmap::LineMatchesText(ra.map.matching.matches), colmap::LineMatchesText(rb.map.matching.matches));
  EXPECT_EQ(ra.warnings, rb.warnings);
  EXPECT_EQ(ra.map.lines, rb.map.lines);
}

TEST_F(MapLinesJobTest, TasksInAnyOrderGiveMapLinesMap) {
  colmap::Reconstruction expected = model_;
  colmap::LineDescriptors expected_descriptors;
  MapLinesReport expected_report;
  ASSERT_TRUE(MapLines(&expected, data_ + "/images", maps_, options_, &expected_descriptors, &expected_report).ok());
  ASSERT_GT(expected_report.map.lines, 100);
  for (const bool ship : {false, true}) {
    for (const unsigned seed : {1u, 2u}) {
      colmap::Reconstruction model;
      colmap::LineDescriptors descriptors;
      MapLinesReport report;
      const Status status = RunJob(data_ + "/images", ship, seed, &model, &descriptors, &report);
      ASSERT_TRUE(status.ok()) << status.message();
      ExpectSameMap(model, descriptors, report, expected, expected_descriptors, expected_report);
    }
  }
}

TEST_F(MapLinesJobTest, AnUndecodableImageIsNamedAndSkippedAsMapLinesSkipsItAndSamplesCross) {
  const fs::path scratch = plucker::testing::FreshTestDirectory("plucker_map_lines_job");
  const fs::path images = scratch / "images";
  fs::create_directories(images);
  for (const auto& [id, image] : model_.images) fs::copy_file(data_ + "/images/" + image.name, images / image.name);
  const std::string broken = model_.images.at(3).name;
  std::ofstream(images / broken, std::ios::binary | std::ios::trunc) << "not an image";
  options_.detection.edge_samples = 3;  // the samples cross the task bytes too
  colmap::Reconstruction expected = model_;
  colmap::LineDescriptors expected_descriptors;
  MapLinesReport expected_report;
  ASSERT_TRUE(MapLines(&expected, images.string(), maps_, options_, &expected_descriptors, &expected_report).ok());
  size_t samples = 0;
  for (const auto& [key, segment] : expected.segments2D) samples += segment.samples.size();
  EXPECT_GT(samples, expected.segments2D.size());
  for (const bool ship : {false, true}) {
    colmap::Reconstruction model;
    colmap::LineDescriptors descriptors;
    MapLinesReport report;
    const Status status = RunJob(images.string(), ship, 3, &model, &descriptors, &report);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(report.detection.images_skipped, 1);
    ASSERT_FALSE(report.warnings.empty());
    EXPECT_NE(report.warnings.front().find(broken), std::string::npos) << report.warnings.front();
    ExpectSameMap(model, descriptors, report, expected, expected_descriptors, expected_report);
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
}

TEST_F(MapLinesJobTest, CorruptOrForeignTaskBytesAreRefused) {
  MapLinesJob job(model_, data_ + "/images", maps_, options_);
  std::string task, result;
  ASSERT_TRUE(job.DetectionTask(model_.images.begin()->first, false, &task).ok());
  // Cut short anywhere: an error, never a crash or a result.
  for (size_t size : {size_t{0}, size_t{10}, task.size() / 2, task.size() - 1}) {
    const Status status = RunDetectionTask(task.substr(0, size), &result);
    EXPECT_FALSE(status.ok()) << size;
  }
  // Another build's task (its version differs): named as such.
  std::string foreign = task;
  const size_t version = foreign.find("task ") + 5;  // "plucker detection task VERSION ..."
  ASSERT_LT(version, 40u);
  foreign[version] = foreign[version] == '9' ? '8' : '9';
  const Status status = RunDetectionTask(foreign, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("another plucker build"), std::string::npos) << status.message();
  // A matching result before matching is prepared, a detection result that is not one.
  EXPECT_FALSE(job.AddMatching("x").ok());
  EXPECT_FALSE(job.AddDetection(task).ok());
  EXPECT_FALSE(job.PrepareMatching().ok());  // no detection yet: names the image
}

}  // namespace
}  // namespace plucker::steps
