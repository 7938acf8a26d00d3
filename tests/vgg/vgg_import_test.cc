#include "plucker/vgg/vgg_import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker::vgg {
namespace {

class VggImportTest : public ::testing::TestWithParam<const char*> {
 protected:
  // Reads and imports the set; false (test skipped or failed) when that is not possible.
  bool Load() {
    const std::string dir = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/" + GetParam();
    if (!std::filesystem::exists(dir)) {
      skipped_ = "VGG data not found at " + dir + " (../shared is absent)";
      return false;
    }
    std::string error;
    auto read = ReadVggDataset(dir, &error);
    EXPECT_TRUE(read) << error;
    if (!read) return false;
    data_ = *read;
    EXPECT_TRUE(ImportVgg(data_, &imported_, &error)) << error;
    return error.empty();
  }
  VggDataset data_;
  VggImport imported_;
  std::string skipped_;
};

#define LOAD_OR_SKIP()                               \
  if (!Load()) {                                     \
    if (!skipped_.empty()) GTEST_SKIP() << skipped_; \
    return;                                          \
  }

// The reference points and line endpoints projected through the imported COLMAP cameras land where
// VGG's own matrices put them, after the same image map (the skew removal) and the half-pixel shift
// from VGG's pixel convention to COLMAP's.
TEST_P(VggImportTest, ImportedCamerasReproduceTheVggProjectionsExactly) {
  LOAD_OR_SKIP();
  const VggDataset* data = &data_;
  const VggImport& imported = imported_;
  ASSERT_EQ(imported.reference.images.size(), data->views.size());
  ASSERT_TRUE(colmap::ValidateReconstruction(imported.reference).ok());
  ASSERT_TRUE(colmap::ValidateReconstruction(imported.input).ok());
  const Eigen::Vector3d mirror = imported.mirrored_world ? Eigen::Vector3d(1, 1, -1) : Eigen::Vector3d(1, 1, 1);
  std::vector<Eigen::Vector3d> scene = data->reference_points;
  for (const auto& s : data->reference_lines) scene.push_back(s.head<3>()), scene.push_back(s.tail<3>());
  double worst = 0.0;
  int in_front = 0;
  for (size_t v = 0; v < data->views.size(); ++v) {
    const colmap::Image& image = imported.reference.images.at(v + 1);
    const colmap::Camera& camera = imported.reference.cameras.at(image.camera_id);
    for (const Eigen::Vector3d& X : scene) {
      const Eigen::Vector2d vgg = ProjectPoint(data->views[v].P, X) + Eigen::Vector2d::Constant(kVggToColmapPixelShift);
      const Eigen::Vector2d expected(vgg.x() - imported.skew_over_fy[v] * vgg.y(), vgg.y());
      const Eigen::Vector3d in_cam = image.cam_from_world * Eigen::Vector3d(mirror.cwiseProduct(X));
      in_front += in_cam.z() > 0.0;
      worst = std::max(worst, (camera.ImgFromCam(in_cam) - expected).norm());
    }
  }
  EXPECT_LT(worst, 1e-6) << "px";
  // The scene is in front of every camera (rotation proper, focal lengths positive).
  EXPECT_EQ(in_front, static_cast<int>(scene.size() * data->views.size()));
  for (const auto& [id, camera] : imported.reference.cameras) {
    EXPECT_GT(camera.params[0], 0.0);
    EXPECT_GT(camera.params[1], 0.0);
  }
  std::cout << GetParam() << ": worst reprojection difference " << worst << " px, mirrored " << imported.mirrored_world
            << "\n";
}

TEST_P(VggImportTest, InputCarriesTracksAndNoReferenceStructure) {
  LOAD_OR_SKIP();
  const VggImport& imported = imported_;
  EXPECT_TRUE(imported.input.lines3D.empty());
  EXPECT_FALSE(imported.reference.lines3D.empty());
  int tracked = 0;
  for (const auto& [key, segment] : imported.input.segments2D) tracked += segment.HasLine3D();
  int expected = 0;
  for (const auto& [id, line] : imported.reference.lines3D) expected += static_cast<int>(line.track.size());
  EXPECT_EQ(tracked, expected);
  // Input points are DLT estimates, not the reference.
  ASSERT_FALSE(imported.input.points3D.empty());
  int differ = 0;
  for (const auto& [id, point] : imported.input.points3D) {
    differ +=
        imported.reference.points3D.count(id) && (imported.reference.points3D.at(id).xyz - point.xyz).norm() > 0.0;
  }
  EXPECT_GT(differ, 0);
}

INSTANTIATE_TEST_SUITE_P(Sets, VggImportTest, ::testing::Values("model_house", "corridor"));

}  // namespace
}  // namespace plucker::vgg
