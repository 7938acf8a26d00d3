#include "plucker/formats/line_map_ply.h"

#include <gtest/gtest.h>

#include <cstring>

#include "plucker/simulation/model_simulation.h"
#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

Status ReadPlyFromText(const ScratchDirectory& dir, const std::string& text, LineMapFile* map) {
  WriteFile(dir.File("map.ply"), text);
  return ReadLineMapPly(dir.File("map.ply"), map);
}

TEST(LineMapPlyTest, WrittenFileHasTheDescribedHeaderAndReadsBack) {
  simulation::SimulationOptions options;
  colmap::Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  const LineMapFile written = LineMapOf(reference, /*with_points=*/true);
  std::string text;
  ASSERT_TRUE(LineMapPly(written, &text).ok());
  const std::string expected_header =
      "element vertex " + std::to_string(2 * written.segments.size() + written.points.size()) +
      "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nelement edge " +
      std::to_string(written.segments.size()) +
      "\nproperty int vertex1\nproperty int vertex2\nproperty uint line3d_id\nproperty uint track_length\n"
      "property double error\nend_header\n";
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(text.find(expected_header), std::string::npos);
  ScratchDirectory dir;
  LineMapFile read;
  const Status status = ReadPlyFromText(dir, text, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(read.segments.size(), written.segments.size());
  for (size_t k = 0; k < read.segments.size(); ++k) {
    EXPECT_EQ(read.segments[k].id, written.segments[k].id);
    EXPECT_EQ(read.segments[k].p1, written.segments[k].p1);
    EXPECT_EQ(read.segments[k].p2, written.segments[k].p2);
    EXPECT_EQ(read.segments[k].track_length, written.segments[k].track_length);
    EXPECT_GT(read.segments[k].track_length, 1);
    EXPECT_EQ(read.segments[k].error, written.segments[k].error);
  }
  EXPECT_EQ(read.points, written.points);
}

TEST(LineMapPlyTest, ReadsAHandWrittenBinaryFileWithExtraElementsAndProperties) {
  // Binary little-endian, as CloudCompare/MeshLab write: float coordinates, an extra vertex property,
  // a face element with a list (skipped), edges before faces, no line3d_id (ids 1, 2, ...).
  std::string text =
      "ply\nformat binary_little_endian 1.0\ncomment hand-made\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nproperty float intensity\nelement edge 2\nproperty int vertex1\n"
      "property int vertex2\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto f32 = [&](float v) { text.append(reinterpret_cast<const char*>(&v), 4); };
  auto i32 = [&](int32_t v) { text.append(reinterpret_cast<const char*>(&v), 4); };
  const float xyz[3][3] = {{0, 0, 0}, {1.5f, 0, 0}, {1.5f, 2, -1}};
  for (const auto& v : xyz) f32(v[0]), f32(v[1]), f32(v[2]), f32(7.0f);
  i32(0), i32(1), i32(1), i32(2);
  text += '\3';
  i32(0), i32(1), i32(2);
  ScratchDirectory dir;
  LineMapFile map;
  const Status status = ReadPlyFromText(dir, text, &map);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(map.segments.size(), 2u);
  EXPECT_EQ(map.segments[1].id, 2u);
  EXPECT_EQ(map.segments[1].p1, Eigen::Vector3d(1.5, 0, 0));
  EXPECT_EQ(map.segments[1].p2, Eigen::Vector3d(1.5, 2, -1));
  EXPECT_EQ(map.segments[0].track_length, 0);
  EXPECT_EQ(map.segments[0].error, -1.0);
  // Truncated by one byte: named by offset.
  const Status truncated = ReadPlyFromText(dir, text.substr(0, text.size() - 1), &map);
  EXPECT_FALSE(truncated.ok());
  EXPECT_NE(truncated.message().find("file ends inside face 0 vertex_indices (truncated?)"), std::string::npos)
      << truncated.message();
}

TEST(LineMapPlyTest, BadInputIsNamed) {
  ScratchDirectory dir;
  LineMapFile map;
  const std::string file = dir.File("map.ply");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"solid x\n", file + ":1: not a PLY file (it must begin with the line 'ply')"},
      {"ply\nformat binary_big_endian 1.0\nend_header\n",
       file + ":2: binary_big_endian PLY is not supported (ascii and binary_little_endian are)"},
      {"ply\nformat ascii 1.0\nelement vertex 2\n", file + ":3: the header has no 'end_header' (truncated?)"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double "
       "z\nend_header\n0 0 0\n",
       file + ": no 'edge' element with vertex1, vertex2: not a line map"},
      {header + "0 0 0\n1 0 0\n0\n", file + ":13: file ends inside edge 0 vertex2 (truncated?)"},
      {header + "0 0 0\n1 nan 0\n0 1\n", file + ":12: vertex 1 y: 'nan' is not finite"},
      {header + "0 0 0\n1 0 0\n0 2\n", file + ": edge 0 refers to vertex 2, but there are 2"},
      {header + "0 0 0\n1 0 0\n0 1.5\n", file + ":13: edge 0 vertex2: '1.5' is not an integer"},
      {header + "0 0 0\n0 0 0\n0 1\n", file + ": edge 0: its two vertices coincide"},
      {header + "0 0 0\n1 0 0\n0 1\n7\n", file + ":14: data after the last element (the header's counts are wrong)"},
      {"ply\nformat ascii 1.0\nelement vertex 2\nproperty quad x\nend_header\n",
       file + ":4: unknown property type 'quad'"},
  };
  for (const Case& c : cases) {
    const Status status = ReadPlyFromText(dir, c.text, &map);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
  LineMapFile too_big;
  too_big.segments.push_back({uint64_t{1} << 33, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0, -1.0});
  std::string text;
  EXPECT_FALSE(LineMapPly(too_big, &text).ok());
}

}  // namespace
}  // namespace plucker::formats
