#include "plucker/colmap/io/image_maps.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace plucker::colmap {
namespace {

TEST(ImageMapsTest, RoundTripAndInverse) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "plucker_image_maps";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ImageMaps maps;
  maps[3].model_from_original << 1.0, -0.0123456789012345, 0.25, 0.0, 1.0, -0.5;
  ASSERT_TRUE(WriteImageMaps(dir.string(), maps).ok());
  ImageMaps read;
  ASSERT_TRUE(ReadImageMaps(dir.string(), &read).ok());
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[3].model_from_original, maps[3].model_from_original);  // bit-exact
  const Eigen::Vector2d original(100.0, 200.0);
  const Eigen::Vector2d model =
      maps[3].model_from_original.leftCols<2>() * original + maps[3].model_from_original.col(2);
  EXPECT_LT((read[3].ModelToOriginal(model) - original).norm(), 1e-12);

  std::ofstream(dir / "image_maps.txt") << "# header\n3 1 0 0 0 1\n";
  Status status = ReadImageMaps(dir.string(), &read);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("image_maps.txt:2: expected 6 finite numbers"), std::string::npos)
      << status.message();
  std::ofstream(dir / "image_maps.txt") << "3 1 0 0 0 1 0\n3 1 0 0 0 1 0\n";
  status = ReadImageMaps(dir.string(), &read);
  EXPECT_NE(status.message().find("image_maps.txt:2: duplicate IMAGE_ID 3"), std::string::npos) << status.message();
  std::ofstream(dir / "image_maps.txt") << "3 1 0 0 1 0 nan\n";
  EXPECT_FALSE(ReadImageMaps(dir.string(), &read).ok());
  std::filesystem::remove(dir / "image_maps.txt");
  EXPECT_TRUE(ReadImageMaps(dir.string(), &read).ok());  // absent: identity everywhere
  EXPECT_TRUE(read.empty());
  std::filesystem::remove_all(dir);
}

TEST(ImageMapsTest, ExtraFieldsAndIdsNotInTheModelAreRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "plucker_image_maps_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ImageMaps read;
  std::ofstream(dir / "image_maps.txt") << "# header\n3 1 0 0 0 1 0 7\n";
  Status status = ReadImageMaps(dir.string(), &read);
  EXPECT_NE(status.message().find("image_maps.txt:2: unexpected field '7'"), std::string::npos) << status.message();
  Reconstruction model;
  model.images[3].image_id = 3;
  std::ofstream(dir / "image_maps.txt") << "# header\n3 1 0 0 0 1 0\n8 1 0 0 0 1 0\n";
  EXPECT_TRUE(ReadImageMaps(dir.string(), &read).ok());  // without the model, any id
  status = ReadImageMaps(dir.string(), model, &read);
  EXPECT_NE(status.message().find("image_maps.txt:3: IMAGE_ID 8 is not an image of the model"), std::string::npos)
      << status.message();
  EXPECT_TRUE(read.empty());
  model.images[8].image_id = 8;
  EXPECT_TRUE(ReadImageMaps(dir.string(), model, &read).ok());
  EXPECT_EQ(read.size(), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plucker::colmap
