#include "plucker/formats/surface_obj.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;
using Eigen::Vector3d;

Status ReadText(const ScratchDirectory& dir, const std::string& text, SurfaceFile* surface) {
  WriteFile(dir.File("surface.obj"), text);
  return ReadSurfaceObj(dir.File("surface.obj"), surface);
}

TEST(SurfaceObjTest, WrittenMeshesAndCloudsReadBackBitExactly) {
  SurfaceFile mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0.1, 1.0 / 3.0, -1e-300}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {3, 3, 1}};
  SurfaceFile cloud;
  cloud.vertices = {{1.0 / 7.0, -2.5, 1e15}};
  ScratchDirectory dir;
  for (const SurfaceFile* written : {&mesh, &cloud}) {
    SurfaceFile read;
    const Status status = ReadText(dir, SurfaceObj(*written), &read);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(read.vertices, written->vertices);
    EXPECT_EQ(read.triangles, written->triangles);
    EXPECT_TRUE(read.notes.empty());
  }
}

TEST(SurfaceObjTest, ReadsAHandWrittenFileAsTheFormatDescribesIt) {
  // What modelling tools write: comments, groups, normals and texture coordinates, every reference
  // form, a relative index, a quad, a line element and a colour after Z.
  const std::string text =
      "# a mesh\n"
      "mtllib scene.mtl\n"
      "o walls\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 1 0 0.5 0.5 0.5\n"
      "v 0 1 0\n"
      "vn 0 0 1\n"
      "vt 0 0\n"
      "s off\n"
      "f 1/1/1 2//1 3/1\n"
      "f -4 -2 -1\n"
      "f 1 2 3 4\n"
      "l 1 3\n";
  ScratchDirectory dir;
  SurfaceFile surface;
  const Status status = ReadText(dir, text, &surface);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(surface.vertices.size(), 4u);
  EXPECT_EQ(surface.vertices[2], Vector3d(1, 1, 0));
  EXPECT_EQ(surface.triangles, (std::vector<Eigen::Vector3i>{{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(surface.notes,
            (std::vector<std::string>{"1 face with more than 3 corners split into triangles", "1 'l' element skipped",
                                      "1 'mtllib' element skipped", "1 'o' element skipped", "1 's' element skipped",
                                      "1 'vn' element skipped", "1 'vt' element skipped"}));
}

TEST(SurfaceObjTest, BadInputIsNamed) {
  ScratchDirectory dir;
  SurfaceFile surface;
  const std::string file = dir.File("surface.obj");
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"# nothing\nvn 0 0 1\n", file + ": no vertices ('v'): no points"},
      {"v 0 0 0\nv 1 nan 0\n", file + ":2: Y (field 3): 'nan' is not finite"},
      {"v 0 0\n", file + ":1: expected at least 4 fields (v X Y Z), found 3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", file + ":4: expected at least 4 fields (f I J K [...]), found 3"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", file + ":4: vertex reference 0 (OBJ counts vertices from 1)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", file + ":4: vertex reference 'x' is not an integer"},
      {"v 0 0 0\nv 1 0 0\nf 1 2 -3\n", file + ":3: vertex reference -3 reaches before the first vertex"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
       file + ":4: vertex 4 does not exist (the file has 3 vertices: truncated?)"},
  };
  for (const Case& c : cases) {
    const Status status = ReadText(dir, c.text, &surface);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
}

}  // namespace
}  // namespace plucker::formats
