#include "plucker/formats/surface_ply.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;
using Eigen::Vector3d;

Status ReadText(const ScratchDirectory& dir, const std::string& text, SurfaceFile* surface) {
  WriteFile(dir.File("surface.ply"), text);
  return ReadSurfacePly(dir.File("surface.ply"), surface);
}

void F32(std::string* out, float v) { out->append(reinterpret_cast<const char*>(&v), 4); }
void I32(std::string* out, int32_t v) { out->append(reinterpret_cast<const char*>(&v), 4); }

TEST(SurfacePlyTest, WrittenMeshesAndCloudsReadBackBitExactly) {
  SurfaceFile mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0.1, 1.0 / 3.0, -1e-300}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 3, 1}};  // the last one degenerate: kept
  SurfaceFile cloud;
  cloud.vertices = {{1.0 / 7.0, -2.5, 1e15}, {0, 0, 0}};
  ScratchDirectory dir;
  for (const SurfaceFile* written : {&mesh, &cloud}) {
    const std::string text = SurfacePly(*written);
    EXPECT_EQ(text.find("element face") != std::string::npos, !written->triangles.empty());
    SurfaceFile read;
    const Status status = ReadText(dir, text, &read);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(read.vertices, written->vertices);
    EXPECT_EQ(read.triangles, written->triangles);
    EXPECT_TRUE(read.notes.empty());
  }
}

TEST(SurfacePlyTest, ReadsHandWrittenBinaryCloudsAndMeshes) {
  // A scanner's cloud: float coordinates between other properties, a list among them.
  std::string cloud =
      "ply\nformat binary_little_endian 1.0\ncomment scanner\nelement vertex 2\nproperty float intensity\n"
      "property float x\nproperty float y\nproperty list uchar float extra\nproperty float z\nend_header\n";
  const float records[2][4] = {{0.5f, 1, 2, 3}, {0.5f, -1, -2.5f, 7}};
  for (const float* v : records) {
    F32(&cloud, v[0]), F32(&cloud, v[1]), F32(&cloud, v[2]);
    cloud += '\1';
    F32(&cloud, 9.0f);
    F32(&cloud, v[3]);
  }
  ScratchDirectory dir;
  SurfaceFile read;
  Status status = ReadText(dir, cloud, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(read.vertices.size(), 2u);
  EXPECT_EQ(read.vertices[1], Vector3d(-1, -2.5, 7));
  EXPECT_TRUE(read.triangles.empty());
  // A mesh: faces before vertices, a quad (fanned), the vertex_index spelling, an edge element (skipped).
  std::string mesh =
      "ply\nformat binary_little_endian 1.0\nelement face 2\nproperty uchar flags\n"
      "property list uchar int vertex_index\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  mesh += '\0';
  mesh += '\3';
  I32(&mesh, 0), I32(&mesh, 1), I32(&mesh, 2);
  mesh += '\0';
  mesh += '\4';
  I32(&mesh, 0), I32(&mesh, 2), I32(&mesh, 3), I32(&mesh, 4);
  for (int v = 0; v < 5; ++v) F32(&mesh, v), F32(&mesh, v * v), F32(&mesh, 0);
  I32(&mesh, 0), I32(&mesh, 1);
  status = ReadText(dir, mesh, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(read.vertices.size(), 5u);
  EXPECT_EQ(read.vertices[4], Vector3d(4, 16, 0));
  EXPECT_EQ(read.triangles, (std::vector<Eigen::Vector3i>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
  EXPECT_EQ(read.notes, (std::vector<std::string>{"1 face with more than 3 corners split into triangles",
                                                  "1 'edge' record skipped"}));
  // One byte short: named by its offset and record.
  status = ReadText(dir, mesh.substr(0, mesh.size() - 1), &read);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find(": byte offset "), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("file ends inside edge 0 vertex2 (truncated?)"), std::string::npos)
      << status.message();
}

TEST(SurfacePlyTest, BadInputIsNamed) {
  ScratchDirectory dir;
  SurfaceFile surface;
  const std::string file = dir.File("surface.ply");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"solid x\n", file + ":1: not a PLY file (it must begin with the line 'ply')"},
      {"ply\nformat binary_big_endian 1.0\nend_header\n",
       file + ":2: binary_big_endian PLY is not supported (ascii and binary_little_endian are)"},
      {"ply\nformat ascii 1.0\nelement vertex 2\n", file + ":3: the header has no 'end_header' (truncated?)"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nend_header\n0 0\n",
       file + ": no 'vertex' element with x, y, z"},
      {"ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double y\nproperty double z\n"
       "end_header\n",
       file + ": the vertex element is empty: no points"},
      {header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", file + ":11: vertex 1 y: 'nan' is not finite"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", file + ":13: file ends inside face 0 vertex_indices (truncated?)"},
      {header + "0 0 0\n1 0 0\n0 1\n", file + ":12: file ends inside vertex 2 z (truncated?)"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n",
       file + ":14: data after the last element (the header's counts are wrong)"},
      {header + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", file + ":13: face 0 has 2 corners; a face needs 3 or more"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", file + ": face 0 refers to vertex 3, but there are 3"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", file + ": face 0 refers to vertex -1, but there are 3"},
      {header + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", file + ":13: face 0 vertex_indices: '1.5' is not an integer"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
       "element face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       file + ": face vertex_indices is a list of floating-point values, not vertex indices"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
       "element face 1\nproperty int material\nend_header\n0 0 0\n1 0 0\n0 1 0\n3\n",
       file + ": the face element has no list property vertex_indices (or vertex_index)"},
      {"ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n\1\2\3",
       file + ": element vertex claims 1000 records, more than the file's remaining bytes (truncated or corrupt)"},
  };
  for (const Case& c : cases) {
    const Status status = ReadText(dir, c.text, &surface);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
  // Binary infinity: named by offset.
  std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  const size_t body = binary.size();
  F32(&binary, 0), F32(&binary, std::numeric_limits<float>::infinity()), F32(&binary, 0);
  const Status status = ReadText(dir, binary, &surface);
  EXPECT_EQ(status.message(), file + ": byte offset " + std::to_string(body + 4) + ": vertex 0 y is not finite");
  EXPECT_FALSE(ReadSurfacePly(dir.File("missing.ply"), &surface).ok());
}

}  // namespace
}  // namespace plucker::formats
