#include "plucker/formats/surface_file.h"

#include <gtest/gtest.h>

#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"
#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

TEST(SurfaceFileTest, TheExtensionPicksTheReader) {
  SurfaceFile mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  ScratchDirectory dir;
  WriteFile(dir.File("a.PLY"), SurfacePly(mesh));
  WriteFile(dir.File("b.obj"), SurfaceObj(mesh));
  WriteFile(dir.File("c.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  for (const char* name : {"a.PLY", "b.obj"}) {
    SurfaceFile read;
    const Status status = ReadSurfaceFile(dir.File(name), &read);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(read.vertices, mesh.vertices);
    EXPECT_EQ(read.triangles, mesh.triangles);
  }
  SurfaceFile read;
  const Status status = ReadSurfaceFile(dir.File("c.off"), &read);
  EXPECT_EQ(status.message(),
            dir.File("c.off") + ": not a .ply or .obj file (a point cloud or mesh is read from PLY or OBJ)");
}

}  // namespace
}  // namespace plucker::formats
