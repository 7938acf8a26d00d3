// The files beside a model that describe its segments (lines2D_descriptors.bin, line_matches.txt) and
// its image maps go through every subcommand that keeps the segments (triangulate, refine, convert,
// run on a model with tracks) unchanged, byte for byte; a stale evaluation.json does not go through a
// step that changes the model. Run as a user would, through the command line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

class ModelCompanionsCliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = FreshTestDirectory("plucker_model_companions"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // A model with line tracks, descriptors for each of its segments, the matches its tracks came
  // from, an image map and an evaluation.json: simulate → match-lines → triangulate, then the
  // descriptors, the map and the evaluation written beside it (as detect-lines / import-vgg / run would).
  void MakeModel(const std::string& name) {
    const std::string sim = Path(name + "_sim"), matched = Path(name + "_matched"), lines = Path(name + "_lines");
    ASSERT_EQ(RunPlucker("simulate --quiet --views 6 --lines 30 --output " + sim).status, 0);
    const CommandResult match = RunPlucker("match-lines --input " + sim + "/input --output " + matched);
    ASSERT_EQ(match.status, 0) << match.output;
    const CommandResult tri = RunPlucker("triangulate --quiet --input " + matched + " --output " + lines);
    ASSERT_EQ(tri.status, 0) << tri.output;
    colmap::Reconstruction model;
    ASSERT_TRUE(colmap::ReadModel(lines, &model).ok());
    ASSERT_FALSE(model.lines3D.empty());
    colmap::LineDescriptors descriptors;
    int k = 0;
    for (const auto& [key, segment] : model.segments2D) {
      colmap::LineDescriptor d{};
      for (size_t i = 0; i < d.size(); ++i) d[i] = static_cast<uint8_t>(k * 7 + i * 13);
      descriptors[key.first][key.second] = d;
      ++k;
    }
    colmap::ImageMaps maps;
    maps[model.images.begin()->first].model_from_original << 1, 0.25, -3, 0, 1, 2;
    const std::vector<colmap::FileContents> extra = {
        {colmap::kLineMatchesFileName, ReadWholeFile(lines + "/line_matches.txt")},
        {colmap::kImageMapsFileName, colmap::ImageMapsText(maps)},
        {"evaluation.json", "{\"stale\": true}\n"}};
    const Status written = colmap::WriteModel(Path(name), model, colmap::ModelFormat::kText, &descriptors, extra);
    ASSERT_TRUE(written.ok()) << written.message();
  }

  // The companions of `from` are in `to`, byte for byte, and read back against `to`'s model.
  void ExpectCarried(const std::string& from, const std::string& to) {
    for (const std::string name : {"lines2D_descriptors.bin", "line_matches.txt", "image_maps.txt"}) {
      ASSERT_TRUE(fs::exists(Path(to + "/" + name))) << to << " lacks " << name;
      EXPECT_EQ(ReadWholeFile(Path(to + "/" + name)), ReadWholeFile(Path(from + "/" + name))) << to << "/" << name;
    }
    colmap::Reconstruction model;
    ASSERT_TRUE(colmap::ReadModel(Path(to), &model).ok());
    colmap::LineDescriptors descriptors;
    Status status = colmap::ReadLineDescriptorsBinary(Path(to + "/lines2D_descriptors.bin"), model, &descriptors);
    EXPECT_TRUE(status.ok()) << status.message();
    colmap::LineMatches matches;
    status = colmap::ReadLineMatches(Path(to + "/line_matches.txt"), model, &matches);
    EXPECT_TRUE(status.ok()) << status.message();
    EXPECT_FALSE(matches.empty());
  }

  fs::path dir_;
};

TEST_F(ModelCompanionsCliTest, RefineCarriesDescriptorsMatchesAndImageMaps) {
  MakeModel("model");
  const CommandResult run = RunPlucker("refine --quiet --input " + Path("model") + " --output " + Path("refined"));
  ASSERT_EQ(run.status, 0) << run.output;
  ExpectCarried("model", "refined");
  // The refinement moved the lines: the input's evaluation describes another model.
  EXPECT_NE(ReadWholeFile(Path("refined/lines3D.txt")), ReadWholeFile(Path("model/lines3D.txt")));
  EXPECT_FALSE(fs::exists(Path("refined/evaluation.json")));
}

TEST_F(ModelCompanionsCliTest, RefineWithOutlierFilteringCarriesThemToo) {
  MakeModel("model");
  const CommandResult run = RunPlucker("refine --quiet --filter-outliers --filter-sigmas 1 --input " + Path("model") +
                                       " --output " + Path("refined"));
  ASSERT_EQ(run.status, 0) << run.output;
  ExpectCarried("model", "refined");
}

TEST_F(ModelCompanionsCliTest, TriangulateConvertAndRunCarryThem) {
  MakeModel("model");
  CommandResult run = RunPlucker("triangulate --quiet --input " + Path("model") + " --output " + Path("tri"));
  ASSERT_EQ(run.status, 0) << run.output;
  ExpectCarried("model", "tri");
  EXPECT_FALSE(fs::exists(Path("tri/evaluation.json")));

  run = RunPlucker("convert --format bin --input " + Path("model") + " --output " + Path("bin"));
  ASSERT_EQ(run.status, 0) << run.output;
  ExpectCarried("model", "bin");
  // The values are kept bit-exactly: the evaluation still describes the model.
  EXPECT_EQ(ReadWholeFile(Path("bin/evaluation.json")), ReadWholeFile(Path("model/evaluation.json")));

  // run on a model with tracks (no reference beside it: no evaluation of its own).
  run = RunPlucker("run --quiet --input " + Path("model") + " --output " + Path("run"));
  ASSERT_EQ(run.status, 0) << run.output;
  ExpectCarried("model", "run");
  EXPECT_FALSE(fs::exists(Path("run/evaluation.json")));
}

TEST_F(ModelCompanionsCliTest, BrokenCompanionsAreRefusedBeforeAnyWork) {
  MakeModel("model");
  std::ofstream(Path("model/line_matches.txt"), std::ios::app) << "999999 0 1000000 0 1 2 0.5 10 -1 -1\n";
  CommandResult run = RunPlucker("refine --quiet --input " + Path("model") + " --output " + Path("refined"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("line_matches.txt"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("refined")));

  MakeModel("model2");
  std::ofstream(Path("model2/lines2D_descriptors.bin"), std::ios::app) << "junk";
  run = RunPlucker("triangulate --quiet --input " + Path("model2") + " --output " + Path("tri"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("lines2D_descriptors.bin"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("tri")));
}

}  // namespace
}  // namespace plucker::testing
