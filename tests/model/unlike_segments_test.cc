#include "plucker/model/unlike_segments.h"

#include <gtest/gtest.h>

#include <vector>

namespace plucker::model {
namespace {

// A descriptor of zeros with bits [from, to) set: two such descriptors with disjoint ranges are
// |range a| + |range b| apart, which the expectations below are worked out from.
colmap::LineDescriptor FlippedBits(int from, int to) {
  colmap::LineDescriptor d{};
  for (int bit = from; bit < to; ++bit) d[bit / 8] |= static_cast<uint8_t>(1u << (bit % 8));
  return d;
}

// One track, member k in image k + 1 (segment 0) with bits `ranges[k]` set.
struct UnlikeTrack {
  colmap::Reconstruction model;
  colmap::LineDescriptors descriptors;

  explicit UnlikeTrack(const std::vector<std::pair<int, int>>& ranges) {
    for (size_t k = 0; k < ranges.size(); ++k) {
      colmap::LineSegment2D s;
      s.image_id = static_cast<colmap::image_t>(k + 1);
      s.segment_id = 0;
      s.line3D_id = 7;
      model.segments2D[{s.image_id, 0}] = s;
      descriptors[s.image_id][0] = FlippedBits(ranges[k].first, ranges[k].second);
    }
  }
  bool InTrack(colmap::image_t image) const { return model.segments2D.at({image, 0}).HasLine3D(); }
};

// Five alike members (0, 2, 4, 6 and 8 bits set, disjoint) and one with 60 bits: nearest distances 2, 2,
// 4, 6, 8 and 60, median 6 (the fourth of six).
const std::vector<std::pair<int, int>> kRanges = {{0, 0}, {0, 2}, {2, 6}, {6, 12}, {12, 20}, {100, 160}};

TEST(UnlikeSegmentsTest, NearestDistanceIsToAnotherImagesMember) {
  UnlikeTrack t(kRanges);
  std::vector<SegmentKey> track;
  for (const auto& [key, s] : t.model.segments2D) track.push_back(key);
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {1, 0}), 2);
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {4, 0}), 6);
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {6, 0}), 60);
  // A second segment in image 1 that equals image 1's own descriptor is not "another image's".
  t.descriptors[1][1] = t.descriptors[1][0];
  track.push_back({1, 1});
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {1, 0}), 2);
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {2, 0}), 2);
  // Without a descriptor of its own: unknown.
  EXPECT_EQ(NearestOtherImageDistance(t.descriptors, track, {9, 0}), -1);
}

TEST(UnlikeSegmentsTest, TheMemberBeyondTheMedianByTheMarginLeaves) {
  UnlikeTrack t(kRanges);
  const UnlikeSegmentsReport report = DropUnlikeSegments(t.descriptors, 10, 3, &t.model);
  EXPECT_EQ(report.segments_dropped, 1);
  EXPECT_EQ(report.tracks_left_whole, 0);
  EXPECT_FALSE(t.InTrack(6));
  for (colmap::image_t image = 1; image <= 5; ++image) EXPECT_TRUE(t.InTrack(image)) << image;
}

TEST(UnlikeSegmentsTest, TheMarginIsStrict) {
  UnlikeTrack at(kRanges);  // 60 = 6 + 54: not beyond
  EXPECT_EQ(DropUnlikeSegments(at.descriptors, 54, 3, &at.model).segments_dropped, 0);
  EXPECT_TRUE(at.InTrack(6));
  UnlikeTrack beyond(kRanges);
  EXPECT_EQ(DropUnlikeSegments(beyond.descriptors, 53, 3, &beyond.model).segments_dropped, 1);
  EXPECT_FALSE(beyond.InTrack(6));
}

TEST(UnlikeSegmentsTest, NoMarginDropsNothing) {
  UnlikeTrack t(kRanges);
  EXPECT_EQ(DropUnlikeSegments(t.descriptors, 0, 3, &t.model).segments_dropped, 0);
  for (colmap::image_t image = 1; image <= 6; ++image) EXPECT_TRUE(t.InTrack(image));
}

TEST(UnlikeSegmentsTest, ATrackThatWouldBeTooShortIsLeftWhole) {
  // Three alike members and one unlike: dropping it leaves three images, which min_views 4 refuses.
  UnlikeTrack t({{0, 2}, {2, 6}, {6, 12}, {100, 160}});
  const UnlikeSegmentsReport report = DropUnlikeSegments(t.descriptors, 10, 4, &t.model);
  EXPECT_EQ(report.segments_dropped, 0);
  EXPECT_EQ(report.tracks_left_whole, 1);
  EXPECT_TRUE(t.InTrack(4));
  // With min_views 3 it leaves.
  EXPECT_EQ(DropUnlikeSegments(t.descriptors, 10, 3, &t.model).segments_dropped, 1);
  EXPECT_FALSE(t.InTrack(4));
}

TEST(UnlikeSegmentsTest, SegmentsWithoutDescriptorsStay) {
  UnlikeTrack t(kRanges);
  t.descriptors.erase(6);  // the unlike member's descriptor is unknown
  EXPECT_EQ(DropUnlikeSegments(t.descriptors, 10, 3, &t.model).segments_dropped, 0);
  EXPECT_TRUE(t.InTrack(6));
  // Fewer than three members with descriptors: the track is not judged.
  UnlikeTrack few({{0, 2}, {100, 160}, {2, 6}});
  few.descriptors.erase(3);
  EXPECT_EQ(DropUnlikeSegments(few.descriptors, 10, 2, &few.model).segments_dropped, 0);
}

}  // namespace
}  // namespace plucker::model
