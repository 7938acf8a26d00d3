#include "plucker/formats/line_map_obj.h"

#include <gtest/gtest.h>

#include "plucker/simulation/model_simulation.h"
#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

Status ReadObjFromText(const ScratchDirectory& dir, const std::string& text, LineMapFile* map) {
  WriteFile(dir.File("map.obj"), text);
  return ReadLineMapObj(dir.File("map.obj"), map);
}

TEST(LineMapObjTest, ReadsAHandWrittenFileAsTheFormatDescribesIt) {
  // As LIMAP's save_obj writes (vertices, then one 'l' per segment), plus what other writers add:
  // comments, a colour after Z, a polyline, a relative index, "I/T" references, a face, a stray vertex.
  const std::string text =
      "# a line map\n"
      "o lines\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 2 0 0.5 0.5 0.5\n"
      "v 1 2 3\n"
      "v 9 9 9\n"
      "vt 0 0\n"
      "l 1 2\n"
      "l 2/1 3 4\n"
      "l -2 -1\n"
      "f 1 2 3\n";
  ScratchDirectory dir;
  LineMapFile map;
  const Status status = ReadObjFromText(dir, text, &map);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(map.segments.size(), 4u);
  EXPECT_EQ(map.segments[0].p1, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(map.segments[0].p2, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(map.segments[1].p2, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(map.segments[2].p1, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(map.segments[2].p2, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(map.segments[3].p1, Eigen::Vector3d(1, 2, 3));  // -2 from vertex 5: vertex 4
  EXPECT_EQ(map.segments[3].p2, Eigen::Vector3d(9, 9, 9));
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(map.segments[k].id, k + 1);
  EXPECT_TRUE(map.points.empty());
  EXPECT_EQ(map.notes.size(), 3u);  // f, o, vt
}

TEST(LineMapObjTest, RoundTripIsBitExact) {
  simulation::SimulationOptions options;
  colmap::Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  const LineMapFile written = LineMapOf(reference, /*with_points=*/true);
  ScratchDirectory dir;
  LineMapFile read;
  ASSERT_TRUE(ReadObjFromText(dir, LineMapObj(written), &read).ok());
  ASSERT_EQ(read.segments.size(), written.segments.size());
  for (size_t k = 0; k < read.segments.size(); ++k) {
    EXPECT_EQ(read.segments[k].p1, written.segments[k].p1);
    EXPECT_EQ(read.segments[k].p2, written.segments[k].p2);
  }
  EXPECT_EQ(read.points, written.points);
  colmap::Reconstruction model;
  ASSERT_TRUE(LineMapModel(read, "map.obj", &model).ok());
  EXPECT_EQ(model.lines3D.size(), reference.lines3D.size());
}

TEST(LineMapObjTest, BadInputIsNamedByFileAndLine) {
  ScratchDirectory dir;
  LineMapFile map;
  const std::string file = dir.File("map.obj");
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"v 0 0 0\nv 1 0 0\n", file + ": no line elements ('l'): not a line map"},
      {"", file + ": no line elements ('l'): not a line map (no vertices either)"},
      {"v 0 0 0\nv 1 0 0\nl 1 3\n", file + ":3: vertex 3 does not exist (the file has 2 vertices: truncated?)"},
      {"v 0 0 0\nv 1 nan 0\nl 1 2\n", file + ":2: Y (field 3): 'nan' is not finite"},
      {"v 0 0\nl 1 2\n", file + ":1: expected at least 4 fields (v X Y Z), found 3"},
      {"v 0 0 0\nv 1 0 0\nl 1 x\n", file + ":3: vertex reference 'x' is not an integer"},
      {"v 0 0 0\nv 1 0 0\nl 0 1\n", file + ":3: vertex reference 0 (OBJ counts vertices from 1)"},
      {"v 0 0 0\nv 0 0 0\nl 1 2\n", file + ":3: vertices 1 and 2 coincide: a segment needs two distinct endpoints"},
      {"v 0 0 0\nl -2 1\n", file + ":2: vertex reference -2 reaches before the first vertex"},
      {"v 0 0 0\nv 1 0 0\nl 1\n", file + ":3: expected at least 3 fields (l I J [K ...]), found 2"},
  };
  for (const Case& c : cases) {
    const Status status = ReadObjFromText(dir, c.text, &map);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
  const Status missing = ReadLineMapObj(dir.File("absent.obj"), &map);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("absent.obj"), std::string::npos);
}

}  // namespace
}  // namespace plucker::formats
