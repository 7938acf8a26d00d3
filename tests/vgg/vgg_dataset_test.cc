#include "plucker/vgg/vgg_dataset.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace plucker::vgg {
namespace {

namespace fs = std::filesystem;

// Model House rewritten in the variant layout of the other VGG sets (Merton, Library, Wadham): camera
// matrices in 2D/, no file-name prefix, views numbered from 001. Both must read the same.
TEST(VggDatasetTest, VariantLayoutReadsLikeTheStandardOne) {
  const std::string dir = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(dir)) GTEST_SKIP() << "VGG data not found at " << dir << " (../shared is absent)";
  std::string error;
  const auto standard = ReadVggDataset(dir, &error);
  ASSERT_TRUE(standard) << error;

  const fs::path variant = fs::temp_directory_path() / ("plucker_vgg_variant_" + std::to_string(::getpid()));
  fs::remove_all(variant);
  fs::create_directories(variant / "2D");
  fs::create_directories(variant / "3D");
  for (size_t v = 0; v < standard->views.size(); ++v) {
    char from[32], to[32];
    std::snprintf(from, sizeof(from), "house.%03zu.", v);
    std::snprintf(to, sizeof(to), "%03zu.", v + 1);
    fs::copy_file(dir + "/3D/" + from + "P", variant / "2D" / (std::string(to) + "P"));
    fs::copy_file(dir + "/2D/" + from + "lines", variant / "2D" / (std::string(to) + "lines"));
    fs::copy_file(dir + "/2D/" + from + "corners", variant / "2D" / (std::string(to) + "corners"));
  }
  fs::copy_file(dir + "/2D/house.nview-lines", variant / "2D" / "nview-lines");
  fs::copy_file(dir + "/2D/house.nview-corners", variant / "2D" / "nview-corners");
  fs::copy_file(dir + "/3D/house.l3d", variant / "3D" / "l3d");
  fs::copy_file(dir + "/3D/house.p3d", variant / "3D" / "p3d");

  const auto read = ReadVggDataset(variant.string(), &error);
  ASSERT_TRUE(read) << error;
  ASSERT_EQ(read->views.size(), standard->views.size());
  for (size_t v = 0; v < read->views.size(); ++v) {
    EXPECT_EQ(read->views[v].P, standard->views[v].P) << v;
    EXPECT_EQ(read->views[v].segments, standard->views[v].segments) << v;
    EXPECT_EQ(read->views[v].corners, standard->views[v].corners) << v;
  }
  EXPECT_EQ(read->line_tracks, standard->line_tracks);
  EXPECT_EQ(read->point_tracks, standard->point_tracks);
  EXPECT_EQ(read->reference_lines, standard->reference_lines);
  EXPECT_EQ(read->reference_points, standard->reference_points);
  EXPECT_EQ(read->views[0].image_name, "001.pgm");
  fs::remove_all(variant);
}

TEST(VggDatasetTest, MissingCamerasAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("plucker_vgg_nocams_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "2D");
  { std::FILE* f = std::fopen((dir / "2D" / "nview-lines").c_str(), "w"); std::fclose(f); }
  std::string error;
  EXPECT_FALSE(ReadVggDataset(dir.string(), &error));
  EXPECT_NE(error.find("no camera files"), std::string::npos) << error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plucker::vgg
