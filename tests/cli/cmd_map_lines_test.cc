// `plucker map-lines` and `plucker run --images` on VGG's model house, as a user runs them after COLMAP:
// the files written, the input untouched, the summary, and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

class MapLinesCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef PLUCKER_HAVE_OPENCV
    GTEST_SKIP() << "this build has no map-lines (OpenCV or Ceres missing)";
#endif
    data_ = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    if (!fs::exists(data_ + "/images"))
      GTEST_SKIP() << "VGG model house not found at " << data_ << " (../shared is absent)";
    dir_ = plucker::testing::FreshTestDirectory("plucker_map_lines_cli");
    ASSERT_EQ(RunPlucker("import-vgg --quiet --input " + data_ + " --output " + Path("house")).status, 0);
    // A COLMAP-like model: cameras, images, points (and import-vgg's image maps), no line files.
    fs::create_directories(Path("sparse"));
    for (const char* file : {"cameras.txt", "images.txt", "points3D.txt", "image_maps.txt"}) {
      fs::copy_file(Path("house/input/") + file, Path("sparse/") + file);
    }
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // The candidates the summary says were rejected by polarity ("…, N by polarity; …"), -1 if none said.
  static long long RejectedByPolarity(const std::string& output) {
    const size_t end = output.find(" by polarity;");
    if (end == std::string::npos) return -1;
    const size_t begin = output.rfind(' ', end - 1);
    return std::stoll(output.substr(begin + 1, end - begin - 1));
  }
  // The members the purification pass took ("purity: N members … removed …, M on a parallel track's line
  // removed"): N + M, -1 if the summary has no such line.
  static long long PurifiedMembers(const std::string& output) {
    const size_t line = output.find("purity: ");
    if (line == std::string::npos) return -1;
    const size_t parallel = output.find(" on a parallel track's line removed", line);
    if (parallel == std::string::npos) return -1;
    const long long first = std::stoll(output.substr(line + 8));
    const size_t begin = output.rfind(' ', parallel - 1);
    return first + std::stoll(output.substr(begin + 1, parallel - begin - 1));
  }
  // The members the line map's descriptor test took ("N segments left their track as unlike the rest"),
  // -1 if the summary has no such line (it has one only when the test was on and took or spared some).
  static long long UnlikeMembers(const std::string& output) {
    const size_t end = output.find(" segments left their track as unlike the rest");
    if (end == std::string::npos) return -1;
    const size_t begin = output.rfind(' ', end - 1);
    return std::stoll(output.substr(begin + 1, end - begin - 1));
  }
  std::string data_;
  fs::path dir_;
};

TEST_F(MapLinesCliTest, WritesTheMapAndLeavesTheInputAlone) {
  const std::string before = ReadWholeFile(Path("sparse/images.txt"));
  const CommandResult run =
      RunPlucker("map-lines --input " + Path("sparse") + " --images " + data_ + "/images --output " + Path("map"));
  ASSERT_EQ(run.status, 0) << run.output;
  for (const char* part : {"detection: 10 images", "line matching:", "candidates:", "tracks:", "line reprojection RMS",
                           "segments per image"}) {
    EXPECT_NE(run.output.find(part), std::string::npos) << part << "\n" << run.output;
  }
  EXPECT_EQ(RejectedByPolarity(run.output), 0) << "map-lines matches either orientation by default\n" << run.output;
  EXPECT_GT(PurifiedMembers(run.output), 0) << "map-lines purifies its tracks\n" << run.output;
  EXPECT_GT(UnlikeMembers(run.output), 0) << "map-lines applies the descriptor test\n" << run.output;
  EXPECT_EQ(ReadWholeFile(Path("sparse/images.txt")), before);
  EXPECT_FALSE(fs::exists(Path("sparse/lines2D.txt")));
  colmap::Reconstruction map;
  ASSERT_TRUE(colmap::ReadModel(Path("map"), &map).ok());
  EXPECT_GT(map.lines3D.size(), 100u);
  colmap::LineDescriptors descriptors;
  EXPECT_TRUE(colmap::ReadLineDescriptorsBinary(Path("map/lines2D_descriptors.bin"), map, &descriptors).ok());
  colmap::LineMatches matches;
  EXPECT_TRUE(colmap::ReadLineMatches(Path("map/line_matches.txt"), map, &matches).ok());
  EXPECT_TRUE(fs::exists(Path("map/image_maps.txt")));
  // The map is an input for the other subcommands: match-lines reads its segments and descriptors.
  const CommandResult again = RunPlucker("match-lines --quiet --input " + Path("map") + " --output " + Path("again"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(fs::exists(Path("again/lines2D_descriptors.bin")));
}

TEST_F(MapLinesCliTest, RunWithImagesMapsTheLinesFirst) {
  // run evaluates against the reference beside its input: the import's layout.
  fs::create_directories(Path("case/input"));
  fs::copy(Path("house/reference"), Path("case/reference"));
  for (const char* file : {"cameras.txt", "images.txt", "points3D.txt", "image_maps.txt"}) {
    fs::copy_file(Path("sparse/") + file, Path("case/input/") + file);
  }
  const CommandResult run =
      RunPlucker("run --input " + Path("case/input") + " --images " + data_ + "/images --output " + Path("case/out"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("line map:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("matched by geometry"), std::string::npos) << run.output;
  colmap::Reconstruction out;
  ASSERT_TRUE(colmap::ReadModel(Path("case/out"), &out).ok());
  EXPECT_GT(out.lines3D.size(), 100u);
  EXPECT_TRUE(fs::exists(Path("case/out/evaluation.json")));
  EXPECT_TRUE(fs::exists(Path("case/out/line_matches.txt")));
  // run matches the detected segments by orientation (RunOptions::polarity_with_images) unless told not to.
  EXPECT_GT(RejectedByPolarity(run.output), 0) << run.output;
  const auto run_with = [&](const std::string& flags, const std::string& output) {
    return RunPlucker("run --no-refine --input " + Path("case/input") + " --images " + data_ + "/images " + flags +
                      " --output " + Path(output));
  };
  const CommandResult either = run_with("--no-polarity", "either");
  ASSERT_EQ(either.status, 0) << either.output;
  EXPECT_EQ(RejectedByPolarity(either.output), 0) << either.output;
  // ...and without the purification pass (RunOptions::purify_with_images) unless told to purify, which
  // map-lines always does.
  EXPECT_EQ(PurifiedMembers(run.output), 0) << run.output;
  const CommandResult purified = run_with("--purify", "purified");
  ASSERT_EQ(purified.status, 0) << purified.output;
  EXPECT_GT(PurifiedMembers(purified.output), 0) << purified.output;
  // The line map's descriptor test likewise: off in run --images, on with --purify or when its margin is
  // given, which map-lines applies by default.
  EXPECT_EQ(UnlikeMembers(run.output), -1) << run.output;
  EXPECT_GT(UnlikeMembers(purified.output), 0) << purified.output;
  const CommandResult margin = run_with("--descriptor-margin 20", "margin");
  ASSERT_EQ(margin.status, 0) << margin.output;
  EXPECT_GT(UnlikeMembers(margin.output), 0) << margin.output;
  EXPECT_EQ(PurifiedMembers(margin.output), 0) << margin.output;
  // An input with tracks: --images is noted and not used.
  const CommandResult tracked = RunPlucker("run --no-refine --input " + Path("house/input") + " --images " + data_ +
                                           "/images --output " + Path("t"));
  EXPECT_EQ(tracked.status, 0) << tracked.output;
  EXPECT_NE(tracked.output.find("--images is not used"), std::string::npos) << tracked.output;
}

TEST_F(MapLinesCliTest, BadInputIsNamed) {
  // No images folder.
  CommandResult run =
      RunPlucker("map-lines --input " + Path("sparse") + " --images " + Path("nowhere") + " --output " + Path("a"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("nowhere")), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("a/lines3D.txt")));
  // A descriptor file that does not match lines2D.txt: match-lines names it and the segment.
  ASSERT_EQ(
      RunPlucker("map-lines --quiet --input " + Path("sparse") + " --images " + data_ + "/images --output " + Path("m"))
          .status,
      0);
  colmap::Reconstruction map;
  ASSERT_TRUE(colmap::ReadModel(Path("m"), &map).ok());
  map.segments2D.erase(std::prev(map.segments2D.end()));  // one segment fewer than descriptors
  map.lines3D.clear();
  for (auto& [key, segment] : map.segments2D) segment.line3D_id = colmap::kInvalidLine3DId;
  fs::create_directories(Path("edited"));
  ASSERT_TRUE(colmap::WriteModel(Path("edited"), map, colmap::ModelFormat::kText).ok());
  fs::copy_file(Path("m/lines2D_descriptors.bin"), Path("edited/lines2D_descriptors.bin"));
  run = RunPlucker("match-lines --input " + Path("edited") + " --output " + Path("b"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("lines2D_descriptors.bin"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("image 10"), std::string::npos) << run.output;
  // ... and --no-descriptors matches without it.
  run = RunPlucker("match-lines --quiet --no-descriptors --input " + Path("edited") + " --output " + Path("c"));
  EXPECT_EQ(run.status, 0) << run.output;
}

}  // namespace
}  // namespace plucker::testing
