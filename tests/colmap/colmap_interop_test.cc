// Real COLMAP reads and writes what plucker writes and reads: plucker writes a model holding every
// camera model, `colmap model_converter` converts it to the other layout, plucker reads that back and
// compares bit-exactly. Skipped when `colmap` is not on PATH (Debian: apt-get install colmap).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/simulation/model_simulation.h"
#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ScratchDirectory;

bool ColmapOnPath() { return std::system("command -v colmap > /dev/null 2>&1") == 0; }

// COLMAP 3.8 runs headless with Qt's offscreen platform. Returns the exit status.
int ModelConverter(const std::string& input, const std::string& output, const char* type) {
  std::filesystem::create_directories(output);
  const std::string command = "QT_QPA_PLATFORM=offscreen colmap model_converter --input_path '" + input +
                              "' --output_path '" + output + "' --output_type " + type + " > '" + output +
                              "/colmap.log' 2>&1";
  return std::system(command.c_str());
}

// COLMAP normalises quaternions when it reads them; feed it quaternions for which normalising is
// the identity so that the comparison can be bit-exact.
Reconstruction ModelForColmap() {
  Reconstruction model = testing::MakeModelWithEveryCameraModel(3);
  for (auto& [id, image] : model.images) {
    Eigen::Quaterniond& q = image.cam_from_world.rotation;
    for (int i = 0; i < 10 && !(q.normalized().coeffs() == q.coeffs()); ++i) q = q.normalized();
  }
  return model;
}

// The COLMAP part of a model (COLMAP neither reads nor writes the line files).
Reconstruction WithoutLines(Reconstruction model) {
  model.segments2D.clear();
  model.lines3D.clear();
  return model;
}

// `colmap model_analyzer` reads a simulated plucker model (distorted cameras, points with tracks) and
// counts what plucker wrote.
TEST(ColmapModelAnalyzer, CountsWhatPluckerWrote) {
  if (!ColmapOnPath()) GTEST_SKIP() << "colmap is not on PATH: install it (apt-get install colmap) to run this test";
  const ScratchDirectory dir;
  simulation::SimulationOptions options;
  options.camera_model = "OPENCV";
  Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  ASSERT_TRUE(WriteModel(dir.File("model"), reference, ModelFormat::kBinary).ok());
  const std::string log = dir.File("analyzer.log");
  ASSERT_EQ(std::system(("QT_QPA_PLATFORM=offscreen colmap model_analyzer --path '" + dir.File("model") + "' > '" +
                         log + "' 2>&1")
                            .c_str()),
            0)
      << testing::ReadFile(log);
  const std::string out = testing::ReadFile(log);
  size_t observations = 0;
  for (const auto& [id, point] : reference.points3D) observations += point.track.size();
  EXPECT_NE(out.find("Cameras: " + std::to_string(reference.cameras.size())), std::string::npos) << out;
  EXPECT_NE(out.find("Registered images: " + std::to_string(reference.images.size())), std::string::npos) << out;
  EXPECT_NE(out.find("Points: " + std::to_string(reference.points3D.size())), std::string::npos) << out;
  EXPECT_NE(out.find("Observations: " + std::to_string(observations)), std::string::npos) << out;
}

class ColmapInterop : public ::testing::TestWithParam<ModelFormat> {
 protected:
  void SetUp() override {
    if (!ColmapOnPath()) GTEST_SKIP() << "colmap is not on PATH: install it (apt-get install colmap) to run this test";
  }
};

TEST_P(ColmapInterop, ColmapConvertsPluckersModelWithoutChangingIt) {
  const ScratchDirectory dir;
  const ModelFormat written = GetParam();
  const Reconstruction model = WithoutLines(ModelForColmap());
  Status status = WriteModel(dir.File("plucker"), model, written);
  ASSERT_TRUE(status.ok()) << status.message();
  const char* other = written == ModelFormat::kText ? "BIN" : "TXT";
  ASSERT_EQ(ModelConverter(dir.File("plucker"), dir.File("colmap"), other), 0)
      << testing::ReadFile(dir.File("colmap/colmap.log"));
  std::filesystem::remove(dir.File("colmap/colmap.log"));

  Reconstruction read;
  ModelReadInfo info;
  status = ReadModel(dir.File("colmap"), &read, &info);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_NE(info.format, written);
  EXPECT_EQ(read.cameras.size(), 11u);
  for (const auto& [id, camera] : model.cameras) {
    ASSERT_EQ(read.cameras.count(id), 1u);
    EXPECT_TRUE(read.cameras.at(id) == camera) << camera.ModelName();
  }
  for (const auto& [id, image] : model.images) {
    ASSERT_EQ(read.images.count(id), 1u);
    EXPECT_TRUE(read.images.at(id) == image) << image.name;
  }
  for (const auto& [id, point] : model.points3D) {
    ASSERT_EQ(read.points3D.count(id), 1u);
    EXPECT_TRUE(read.points3D.at(id) == point) << id;
  }
  EXPECT_TRUE(read == model);

  // And back through COLMAP to the layout plucker wrote.
  ASSERT_EQ(ModelConverter(dir.File("colmap"), dir.File("back"), written == ModelFormat::kText ? "TXT" : "BIN"), 0);
  std::filesystem::remove(dir.File("back/colmap.log"));
  Reconstruction back;
  status = ReadModel(dir.File("back"), &back);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(back == model);
}

INSTANTIATE_TEST_SUITE_P(BothLayouts, ColmapInterop, ::testing::Values(ModelFormat::kText, ModelFormat::kBinary),
                         [](const ::testing::TestParamInfo<ModelFormat>& param_info) {
                           return std::string(ModelFormatName(param_info.param));
                         });

}  // namespace
}  // namespace colmap
}  // namespace plucker
