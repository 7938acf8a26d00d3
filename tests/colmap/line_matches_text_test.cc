#include "plucker/colmap/io/line_matches_text.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ScratchDirectory;
using testing::WriteFile;

// Matches between the test model's segments, with full-precision scores.
LineMatches SomeMatches(const Reconstruction& model) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  LineMatches matches;
  for (auto a = model.segments2D.begin(); a != model.segments2D.end(); ++a) {
    for (auto b = std::next(a); b != model.segments2D.end(); ++b) {
      if (a->first.first >= b->first.first) continue;
      LineMatch m;
      m.image_id1 = a->first.first;
      m.segment_id1 = a->first.second;
      m.image_id2 = b->first.first;
      m.segment_id2 = b->first.second;
      m.score = 10.0 * unit(rng);
      m.support_views = static_cast<int>(matches.size() % 7);
      m.overlap = unit(rng);
      m.plane_angle_deg = 90.0 * unit(rng);
      m.descriptor_distance = matches.size() % 3 == 0 ? -1 : static_cast<int>(matches.size() % 257);
      m.line3D_id = matches.size() % 2 == 0 ? kInvalidLine3DId : matches.size();
      matches.push_back(m);
    }
  }
  return matches;
}

TEST(LineMatchesText, RoundTripIsBitExact) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  const LineMatches matches = SomeMatches(model);
  ASSERT_GT(matches.size(), 3u);
  ASSERT_TRUE(WriteLineMatches(dir.path(), matches).ok());
  LineMatches read;
  const Status status = ReadLineMatches(dir.File(kLineMatchesFileName), model, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(read, matches);
  // The header documents every column.
  const std::string text = LineMatchesText(matches);
  for (const char* column : {"IMAGE_ID1", "SEGMENT_ID1", "IMAGE_ID2", "SEGMENT_ID2", "SCORE", "SUPPORT_VIEWS",
                             "OVERLAP", "PLANE_ANGLE_DEG", "DESCRIPTOR_DISTANCE", "LINE3D_ID"}) {
    EXPECT_NE(text.find(column), std::string::npos) << column;
  }
}

TEST(LineMatchesText, BadRowsNameTheFileAndLine) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  const auto first = model.segments2D.begin()->first;
  const auto last = model.segments2D.rbegin()->first;
  const std::string good = std::to_string(first.first) + " " + std::to_string(first.second) + " " +
                           std::to_string(last.first) + " " + std::to_string(last.second);
  const std::string path = dir.File(kLineMatchesFileName);
  struct Case {
    std::string row;
    std::string message;
  };
  const std::vector<Case> cases = {
      {good + " 1 2 0.5 10 -1", "10"},  // too few fields
      {good + " nan 2 0.5 10 -1 -1", "SCORE"},
      {good + " 1 2 1.5 10 -1 -1", "OVERLAP in [0, 1]"},
      {good + " 1 2 0.5 10 300 -1", "DESCRIPTOR_DISTANCE"},
      {std::to_string(last.first) + " " + std::to_string(last.second) + " " + std::to_string(first.first) + " " +
           std::to_string(first.second) + " 1 2 0.5 10 -1 -1",
       "IMAGE_ID1 must be less than IMAGE_ID2"},
      {std::to_string(first.first) + " 99999 " + std::to_string(last.first) + " 0 1 2 0.5 10 -1 -1",
       "segment 99999 of image " + std::to_string(first.first)},
  };
  for (const Case& c : cases) {
    WriteFile(path, "# header\n" + good + " 1 2 0.5 10 -1 -1\n" + c.row + "\n");
    LineMatches read = {LineMatch()};
    const Status status = ReadLineMatches(path, model, &read);
    ASSERT_FALSE(status.ok()) << c.row;
    EXPECT_NE(status.message().find(path + ":3"), std::string::npos) << status.message();
    EXPECT_NE(status.message().find(c.message), std::string::npos) << status.message();
    EXPECT_EQ(read.size(), 1u);  // untouched
  }
}

TEST(LineMatchesText, NonFiniteValuesAreNotWritten) {
  const ScratchDirectory dir;
  LineMatches matches(1);
  matches[0].score = std::numeric_limits<double>::quiet_NaN();
  const Status status = WriteLineMatches(dir.path(), matches);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("non-finite"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.File(kLineMatchesFileName)));
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
