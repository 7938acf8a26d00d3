#include "plucker/formats/vgg_l3d.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "plucker/vgg/vgg_dataset.h"
#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

TEST(VggL3dTest, ReadsAHandWrittenFile) {
  ScratchDirectory dir;
  WriteFile(dir.File("x.l3d"), "0.6475 -0.0498148 -4.2455 -2.17363 0.679516 -6.00542\n1 2 3 4 5 6 7\n");
  formats::LineMapFile map;
  const Status status = ReadVggL3d(dir.File("x.l3d"), &map);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(map.segments.size(), 2u);
  EXPECT_EQ(map.segments[0].p1, Eigen::Vector3d(0.6475, -0.0498148, -4.2455));
  EXPECT_EQ(map.segments[1].p2, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(map.segments[1].id, 2u);
}

TEST(VggL3dTest, BadInputIsNamedByFileAndLine) {
  ScratchDirectory dir;
  const std::string file = dir.File("x.l3d");
  formats::LineMapFile map;
  const std::pair<std::string, std::string> cases[] = {
      {"", file + ": no segments"},
      {"1 2 3 4 5\n", file + ":1: expected at least 6 fields (X0 Y0 Z0 X1 Y1 Z1), found 5"},
      {"1 2 3 4 5 6\n1 2 3 1 2 3\n", file + ":2: the segment's endpoints coincide"},
      {"1 2 3 4 5 six\n", file + ":1: Z1 (field 6): 'six' is not a number"},
  };
  for (const auto& [text, message] : cases) {
    WriteFile(file, text);
    const Status status = ReadVggL3d(file, &map);
    EXPECT_FALSE(status.ok());
    EXPECT_EQ(status.message(), message);
  }
}

TEST(VggL3dTest, HouseL3dIsTheDatasetReadersReferenceLines) {
  const std::string path = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house/3D/house.l3d";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "VGG data not found at " << path << " (../shared is absent)";
  formats::LineMapFile map;
  ASSERT_TRUE(ReadVggL3d(path, &map).ok());
  std::string error;
  const auto data = vgg::ReadVggDataset(std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house", &error);
  ASSERT_TRUE(data) << error;
  ASSERT_EQ(map.segments.size(), data->reference_lines.size());
  for (size_t k = 0; k < map.segments.size(); ++k) {
    EXPECT_EQ(map.segments[k].p1, data->reference_lines[k].head<3>());
    EXPECT_EQ(map.segments[k].p2, data->reference_lines[k].tail<3>());
  }
}

}  // namespace
}  // namespace plucker::formats
