#include "plucker/formats/limap_tracks.h"

#include <gtest/gtest.h>

#include "support/colmap_test_util.h"

namespace plucker::formats {
namespace {

using colmap::testing::ScratchDirectory;
using colmap::testing::WriteFile;

Status ReadTracksFromText(const ScratchDirectory& dir, const std::string& text, LineMapFile* map) {
  WriteFile(dir.File("alltracks.txt"), text);
  return ReadLimapTracks(dir.File("alltracks.txt"), map);
}

// Written by hand from the format (limap/util/io.py save_txt_linetracks): the count, then per track
// "id n_lines n_images", start, end (10 decimals, padded by the writer's line continuation), the
// supports' image ids and their line ids.
const char kTwoTracks[] =
    "2\n"
    "0 4 4\n"
    "0.1000000000                   -2.5000000000                   3.0000000000\n"
    "1.1000000000                   -2.5000000000                   3.0000000000\n"
    "0 3 5 8 \n"
    "12 7 40 2 \n"
    "1 5 4\n"
    "-1.0000000000 0.0000000000 10.0000000000\n"
    "-1.0000000000 2.0000000000 10.0000000000\n"
    "1 1 2 6 9 \n"
    "3 4 5 6 1 \n";

TEST(LimapTracksTest, ReadsAHandWrittenFile) {
  ScratchDirectory dir;
  LineMapFile map;
  const Status status = ReadTracksFromText(dir, kTwoTracks, &map);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(map.segments.size(), 2u);
  EXPECT_EQ(map.segments[0].id, 0u);
  EXPECT_EQ(map.segments[0].p1, Eigen::Vector3d(0.1, -2.5, 3.0));
  EXPECT_EQ(map.segments[0].p2, Eigen::Vector3d(1.1, -2.5, 3.0));
  EXPECT_EQ(map.segments[0].track_length, 4);
  EXPECT_EQ(map.segments[1].id, 1u);
  EXPECT_EQ(map.segments[1].track_length, 5);
  EXPECT_EQ(map.segments[1].p2, Eigen::Vector3d(-1, 2, 10));
  colmap::Reconstruction model;
  ASSERT_TRUE(LineMapModel(map, "alltracks.txt", &model).ok());
  EXPECT_EQ(model.lines3D.size(), 2u);
  EXPECT_TRUE(model.lines3D.at(0).track.empty());
}

TEST(LimapTracksTest, BadInputIsNamedByFileAndLine) {
  ScratchDirectory dir;
  LineMapFile map;
  const std::string file = dir.File("alltracks.txt");
  const std::string full = kTwoTracks;
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {"", file + ": file ends inside the header (truncated?)"},
      {full.substr(0, full.rfind("1 1 2 6 9")), file + ": file ends inside track 1 of 2 (truncated?)"},
      {"3" + full.substr(1), file + ": file ends inside track 2 of 3 (truncated?)"},
      {"1\n0 2 2\n0 0 0\n1 0 0\n4 5\n1\n",
       file + ":6: expected 2 fields (LINE_ID per 2D support (N_LINES of them)), found 1"},
      {"1\n0 2 2\n0 0 0\n1 0 0\n4 4\n1 2\n", file + ":5: the supports are in 1 distinct images, N_IMAGES says 2"},
      {"1\n0 2 1\n0 0 0\n0 0 0\n4 4\n1 2\n", file + ":4: the track's start and end coincide: no direction"},
      {"1\n0 2 1\n0 inf 0\n1 0 0\n4 4\n1 2\n", file + ":3: Y (field 2): 'inf' is not finite"},
      {"1\n0 0 0\n", file + ":2: N_LINES 0 and N_IMAGES 0 do not make a track (need 1 ≤ N_IMAGES ≤ N_LINES)"},
      {"0\n", file + ": no tracks (the file says 0)"},
      {full + "7\n", file + ":12: data after the last of the 2 tracks"},
      {"2\n0 4 4\n0 0 0\n1 0 0\n1 2 3 4\n1 1 1 1\n0 1 1\n0 0 0\n1 0 0\n1\n1\n", file + ":7: TRACK_ID 0 appears twice"},
  };
  for (const Case& c : cases) {
    const Status status = ReadTracksFromText(dir, c.text, &map);
    EXPECT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message(), c.message);
  }
}

}  // namespace
}  // namespace plucker::formats
