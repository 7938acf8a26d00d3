// map-lines on VGG's model house, scored against VGG's own line tracks (issue 11's bar), and on bad
// input (no images folder, images that do not decode or have the wrong size, a model without points).
#include "plucker/steps/map_lines.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "plucker/evaluation/segment_transfer.h"
#include "plucker/matching/line_matching_options.h"
#include "plucker/vgg/vgg_dataset.h"
#include "plucker/vgg/vgg_import.h"

#include "support/test_directory.h"

namespace plucker::steps {
namespace {

namespace fs = std::filesystem;

class MapLinesHouseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    if (!fs::exists(data_ + "/images"))
      GTEST_SKIP() << "VGG model house not found at " << data_ << " (../shared is absent)";
    std::string error;
    const auto dataset = vgg::ReadVggDataset(data_, &error);
    ASSERT_TRUE(dataset) << error;
    ASSERT_TRUE(vgg::ImportVgg(*dataset, &imported_, &error)) << error;
    // What a user has after COLMAP: cameras, posed images, points; no lines.
    model_ = imported_.input;
    model_.segments2D.clear();
    model_.lines3D.clear();
    scratch_ = plucker::testing::FreshTestDirectory("plucker_map_lines");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(scratch_, ec);
  }

  std::string data_;
  vgg::VggImport imported_;
  colmap::Reconstruction model_;
  fs::path scratch_;
};

// Issue 11's targets on the house: track precision ≥ 0.90, pairwise precision ≥ 0.93, ≥ 24 of VGG's 26
// reference lines recovered, final line reprojection RMS ≤ 0.6 px (measured: docs/results.md, docs/line_matching.md).
TEST_F(MapLinesHouseTest, TracksAgreeWithVggs) {
  colmap::Reconstruction model = model_;
  MapLinesReport report;
  colmap::LineDescriptors descriptors;
  const Status status =
      MapLines(&model, data_ + "/images", imported_.image_maps, MapLinesOptions(), &descriptors, &report);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  EXPECT_EQ(report.detection.images_detected, 10);
  EXPECT_EQ(descriptors.size(), 10u);
  EXPECT_EQ(model.points3D, model_.points3D);
  const evaluation::SegmentLabels labels =
      evaluation::LabelSegmentsOnReference(imported_.input, imported_.reference.lines3D, model);
  ASSERT_EQ(labels.lines.size(), 26u);  // VGG's 30 rows with the duplicates merged
  const evaluation::TrackScore score = evaluation::ScoreLineTracks(model, labels, &report.map.matching.matches);
  EXPECT_GE(score.TrackPrecision(), 0.90) << score.Summary();
  EXPECT_GE(score.PairPrecision(), 0.93) << score.Summary();
  EXPECT_GE(score.recovered, 24) << score.Summary();
  EXPECT_LE(report.map.rms_px, 0.6) << report.Summary();
  EXPECT_GT(report.map.lines, 100);
  // Issue 20 on VGG's cameras: 24 VGG lines the majority of a pure track (the target; 25 since
  // the plane angle went to 1°, 23 at 2°), and pure tracks not below the 0.875 of the 2° matcher (the
  // issue's 0.90 is not reached: 31 / 35 = 0.886 measured on 2026-12-25; docs/line_matching.md).
  // The house run is the same for any thread count, so these floors do not flake.
  EXPECT_GE(score.PureFraction(), 0.875) << score.Summary();
  EXPECT_GE(score.pure_recovered, 24) << score.Summary();
}

TEST_F(MapLinesHouseTest, SameMapForAnyThreadCount) {
  MapLinesOptions one;
  one.map.num_threads = 1;
  one.detection.num_threads = 1;
  MapLinesOptions three = one;
  three.map.num_threads = 3;
  three.detection.num_threads = 3;
  colmap::Reconstruction a = model_, b = model_;
  MapLinesReport report;
  ASSERT_TRUE(MapLines(&a, data_ + "/images", imported_.image_maps, one, nullptr, &report).ok());
  ASSERT_TRUE(MapLines(&b, data_ + "/images", imported_.image_maps, three, nullptr, &report).ok());
  EXPECT_EQ(a.segments2D, b.segments2D);
  EXPECT_EQ(a.lines3D, b.lines3D);
}

TEST_F(MapLinesHouseTest, BadImagesAreNamedAndSkipped) {
  // No images folder: nothing to detect, the folder is named, the model untouched.
  colmap::Reconstruction model = model_;
  MapLinesReport report;
  Status status =
      MapLines(&model, (scratch_ / "absent").string(), imported_.image_maps, MapLinesOptions(), nullptr, &report);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find((scratch_ / "absent").string()), std::string::npos) << status.message();
  EXPECT_EQ(model, model_);

  // A copy of the images with one that does not decode and one of the wrong size.
  const fs::path images = scratch_ / "images";
  fs::create_directories(images);
  for (const auto& [id, image] : model_.images) fs::copy_file(data_ + "/images/" + image.name, images / image.name);
  const std::string broken = model_.images.at(2).name, small = model_.images.at(5).name;
  std::ofstream(images / broken, std::ios::binary | std::ios::trunc) << "not an image";
  cv::Mat half;
  cv::resize(cv::imread((images / small).string(), cv::IMREAD_GRAYSCALE), half, cv::Size(), 0.5, 0.5);
  ASSERT_TRUE(cv::imwrite((images / small).string(), half));
  status = MapLines(&model, images.string(), imported_.image_maps, MapLinesOptions(), nullptr, &report);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(report.detection.images_skipped, 2);
  std::string warnings;
  for (const std::string& warning : report.warnings) warnings += warning + "\n";
  EXPECT_NE(warnings.find(broken), std::string::npos) << warnings;
  EXPECT_NE(warnings.find(small), std::string::npos) << warnings;
  for (const auto& [key, segment] : model.segments2D) {
    EXPECT_NE(key.first, 2u);
    EXPECT_NE(key.first, 5u);
  }
  EXPECT_GT(report.map.lines, 50);  // from the other eight
}

TEST_F(MapLinesHouseTest, ModelWithoutPointsFallsBackToFrusta) {
  colmap::Reconstruction model = model_;
  model.points3D.clear();
  for (auto& [id, image] : model.images) image.points2D.clear();
  MapLinesReport report;
  ASSERT_TRUE(MapLines(&model, data_ + "/images", imported_.image_maps, MapLinesOptions(), nullptr, &report).ok());
  bool said = false;
  for (const std::string& warning : report.warnings) said |= warning.find("no 3D points") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_FALSE(report.map.matching.neighbors_from_points);
  EXPECT_GT(report.map.lines, 100);
  EXPECT_LE(report.map.rms_px, 0.6);
}

// Issue 20: map-lines on the cameras users have, COLMAP's (the tutorial's recipe: SIFT with one
// SIMPLE_RADIAL camera, exhaustive matching, mapper), judged with VGG's cameras (segment_transfer.h).
// COLMAP 3.8 is not deterministic even on one thread (its CPU matcher's randomised k-d trees give
// different raw matches on every image pair from run to run), and the figures move with the model:
// member precision after purification 0.90 to 0.97 over twelve models, and 0.88 on CI's
// (docs/line_matching.md). So this test compares the matcher with and without its purification pass on
// the same model, in the same run, rather than against a fixed figure; the fixed figures are asserted
// on VGG's cameras above.
class MapLinesColmapHouseTest : public MapLinesHouseTest {
 protected:
  static void SetUpTestSuite() {
    const std::string images = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house/images";
    if (!fs::exists(images) || std::system("command -v colmap > /dev/null 2>&1") != 0) return;
    // Not FreshTestDirectory: no test is running yet to name it.
    const fs::path work = fs::temp_directory_path() / ("plucker_map_lines_colmap_" + std::to_string(::getpid()));
    fs::remove_all(work);
    const std::string db = (work / "database.db").string(), log = " >> " + (work / "colmap.log").string() + " 2>&1";
    fs::create_directories(work / "sparse");
    const std::string colmap = "QT_QPA_PLATFORM=offscreen colmap ";
    if (std::system((colmap + "feature_extractor --database_path " + db + " --image_path " + images +
                     " --ImageReader.single_camera 1 --ImageReader.camera_model SIMPLE_RADIAL"
                     " --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads 2" +
                     log)
                        .c_str()) != 0 ||
        std::system((colmap + "exhaustive_matcher --database_path " + db +
                     " --SiftMatching.use_gpu 0 --SiftMatching.num_threads 2" + log)
                        .c_str()) != 0 ||
        std::system((colmap + "mapper --database_path " + db + " --image_path " + images + " --output_path " +
                     (work / "sparse").string() + " --Mapper.num_threads 2" + log)
                        .c_str()) != 0) {
      return;
    }
    colmap_model_ = new colmap::Reconstruction;
    if (!colmap::ReadModel((work / "sparse" / "0").string(), colmap_model_).ok()) {
      delete colmap_model_;
      colmap_model_ = nullptr;
    }
    std::error_code ec;
    fs::remove_all(work, ec);
  }
  static void TearDownTestSuite() {
    delete colmap_model_;
    colmap_model_ = nullptr;
  }
  void SetUp() override {
    MapLinesHouseTest::SetUp();
    if (IsSkipped()) return;
    if (!colmap_model_) GTEST_SKIP() << "colmap is not on PATH or did not build a model of the house";
  }
  // map-lines on COLMAP's cameras, scored with VGG's.
  evaluation::TrackScore Score(const MapLinesOptions& options, MapLinesReport* report) {
    colmap::Reconstruction model = *colmap_model_;
    EXPECT_TRUE(MapLines(&model, data_ + "/images", {}, options, nullptr, report).ok());
    colmap::Reconstruction judged;
    colmap::LineMatches matches;
    EXPECT_TRUE(evaluation::TransferTracksByImageName(imported_.input, imported_.image_maps, model,
                                                      &report->map.matching.matches, &judged, &matches)
                    .ok());
    const evaluation::SegmentLabels labels =
        evaluation::LabelSegmentsOnReference(imported_.input, imported_.reference.lines3D, judged);
    return evaluation::ScoreLineTracks(judged, labels, &matches);
  }
  static colmap::Reconstruction* colmap_model_;
};
colmap::Reconstruction* MapLinesColmapHouseTest::colmap_model_ = nullptr;

TEST_F(MapLinesColmapHouseTest, PurificationMakesTracksPurerWithoutLosingLines) {
  // The matcher's pass alone, as on the camera sets its figures below were measured on: the line map's
  // descriptor test (on by default since) is off in both runs, so that it cannot thin either.
  MapLinesOptions after;
  after.map.matching.purity_descriptor_margin = 0;
  MapLinesOptions before = after;
  matching::SwitchOffPurification(&before.map.matching);
  MapLinesReport report_before, report_after;
  const evaluation::TrackScore without = Score(before, &report_before);
  const evaluation::TrackScore with = Score(after, &report_after);
  EXPECT_GE(with.PureFraction(), without.PureFraction()) << with.Summary() << "\n" << without.Summary();
  EXPECT_GT(with.TrackPrecision(), without.TrackPrecision()) << with.Summary() << "\n" << without.Summary();
  // Issue 20: no line lost. The pass takes members out, never a track (test 1's leave-one-out stops at
  // min_track_views + 1 views, its far miss and test 2 at min_track_views), so matching gives as many
  // tracks as without it; and no VGG line the matcher found is lost, nor one that a pure track found.
  // The last two are measured, not guaranteed: a track thinned to three views can lose a labelled
  // member. They held on the 17 camera sets of docs/line_matching.md and failed once, on the COLMAP
  // model of one CI run (25 → 24 lines recovered, pure lines 23 either way). (The map's own line count is
  // not compared: the refinement's outlier drop, after matching, may dissolve a track that the pass
  // thinned to min_track_views + 1 views — one line of 223 on one COLMAP model of three.)
  EXPECT_EQ(report_after.map.matching.tracks.tracks, report_before.map.matching.tracks.tracks)
      << report_after.map.matching.Summary() << report_before.map.matching.Summary();
  EXPECT_GE(with.recovered, without.recovered) << with.Summary() << "\n" << without.Summary();
  EXPECT_GE(with.pure_recovered, without.pure_recovered) << with.Summary() << "\n" << without.Summary();
  EXPECT_GT(report_after.map.matching.purification.outliers_removed, 0) << report_after.map.matching.Summary();
}

}  // namespace
}  // namespace plucker::steps
