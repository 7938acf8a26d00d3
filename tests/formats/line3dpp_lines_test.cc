#include "plucker/formats/line3dpp_lines.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

Status ReadLine3DppFromText(const ScratchDirectory& dir, const std::string& text, LineMapFile* map) {
  WriteFile(dir.File("Line3D++.txt"), text);
  return ReadLine3DppText(dir.File("Line3D++.txt"), map);
}

// Written by hand from Line3D::save3DLinesAsTXT: per line, the number of collinear 3D segments and
// their endpoints, the number of 2D residuals and for each its camera id, segment id and 2D endpoints;
// values separated by single spaces with a trailing one, std::ostream's default 6 significant digits.
const char kTwoLines[] =
    "1 0.5 1 -2 0.5 1 2.5 3 0 12 10.5 20 110.25 30.5 4 3 200 210 300 215 7 0 5 5 50 60 \n"
    "2 0 0 1 1 0 1 1.5 0 1 3 0 1 2 1 4 1 2 3 4 2 1 2 3 4 5 \n";

TEST(Line3DppLinesTest, ReadsAHandWrittenFile) {
  ScratchDirectory dir;
  LineMapFile map;
  const Status status = ReadLine3DppFromText(dir, kTwoLines, &map);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(map.segments.size(), 3u);  // 1 + 2 collinear segments
  EXPECT_EQ(map.segments[0].p1, Eigen::Vector3d(0.5, 1, -2));
  EXPECT_EQ(map.segments[0].p2, Eigen::Vector3d(0.5, 1, 2.5));
  EXPECT_EQ(map.segments[0].track_length, 3);
  EXPECT_EQ(map.segments[1].p2, Eigen::Vector3d(1, 0, 1));
  EXPECT_EQ(map.segments[2].p1, Eigen::Vector3d(1.5, 0, 1));
  EXPECT_EQ(map.segments[2].p2, Eigen::Vector3d(3, 0, 1));
  EXPECT_EQ(map.segments[2].track_length, 2);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(map.segments[k].id, k + 1);
}

TEST(Line3DppLinesTest, BadInputIsNamedByFileAndLine) {
  ScratchDirectory dir;
  LineMapFile map;
  const std::string file = dir.File("Line3D++.txt");
  const std::string columns = "(N, N × (P1X P1Y P1Z P2X P2Y P2Z), M, M × (CAM_ID SEG_ID X1 Y1 X2 Y2))";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"", file + ": no 3D lines"},
      {"1 0 0 0 1 1 1 1 3 0 1 2 3\n", file + ":1: expected 14 fields " + columns + ", found 13"},
      {"2 0 0 0 1 1 1\n", file + ":1: expected at least 14 fields " + columns + ", found 7"},
      {"0 0\n", file + ":1: N = 0: a line without 3D segments"},
      {"1 0 0 0 0 0 0 0\n", file + ":1: 3D segment 1: its endpoints coincide"},
      {"1 0 0 0 1 x 1 0\n", file + ":1: P2Y (field 6): 'x' is not a number"},
      {"1 0 0 0 1 1 1 1 -3 0 1 2 3 4\n", file + ":1: CAM_ID (field 9): '-3' is not a non-negative integer"},
      {std::string(kTwoLines) + "1 0 0 0 1 1 1 1 3 0 1 2 3 nan\n",
       file + ":3: 2D endpoint (field 14): 'nan' is not finite"},
  };
  for (const Case& c : cases) {
    const Status status = ReadLine3DppFromText(dir, c.text, &map);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
}

}  // namespace
}  // namespace plucker::formats
