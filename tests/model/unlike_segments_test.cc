#include "plucker/model/unlike_segments.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "plucker/simulation/model_simulation.h"

namespace plucker::model {
namespace {

// A descriptor of zeros with bits [from, to) set: two such descriptors with disjoint ranges are
// |range a| + |range b| apart, which the expectations below are worked out from.
colmap::LineDescriptor FlippedBits(int from, int to) {
  colmap::LineDescriptor d{};
  for (int bit = from; bit < to; ++bit) d[bit / 8] |= static_cast<uint8_t>(1u << (bit % 8));
  return d;
}

// One track, member k in image k + 1 (segment 0) with bits `ranges[k]` set. The model has no images:
// the geometry cannot vouch for any member (LeaveOneOutResidual is NaN), so appearance alone decides.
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

// A simulated model without noise (PINHOLE: the pinhole image is the image) and its first line's track,
// whose members each have one descriptor, all alike (zeros).
struct GeometricTrack {
  colmap::Reconstruction model;
  colmap::LineDescriptors descriptors;
  std::vector<SegmentKey> track;

  GeometricTrack() {
    simulation::SimulationOptions options;
    options.views = 8;
    options.lines = 10;
    options.noise_px = 0.0;
    std::string error;
    colmap::Reconstruction reference;
    EXPECT_TRUE(simulation::SimulateModels(options, &model, &reference, &error)) << error;
    colmap::line3D_t first = colmap::kInvalidLine3DId;
    for (const auto& [key, segment] : model.segments2D) {
      if (segment.HasLine3D() && (first == colmap::kInvalidLine3DId || segment.line3D_id < first))
        first = segment.line3D_id;
    }
    for (const auto& [key, segment] : model.segments2D) {
      if (segment.line3D_id == first) {
        track.push_back(key);
        descriptors[key.first][key.second] = colmap::LineDescriptor{};
      }
    }
    model.lines3D.clear();  // as the line map hands it over (DropLineOutliers clears them)
  }
  // Moves both endpoints of `key` by `px` along the segment's normal.
  void Shift(const SegmentKey& key, double px) {
    colmap::LineSegment2D& s = model.segments2D.at(key);
    const Eigen::Vector2d d = (s.p2 - s.p1).normalized();
    const Eigen::Vector2d normal(-d.y(), d.x());
    s.p1 += px * normal;
    s.p2 += px * normal;
  }
  bool InTrack(const SegmentKey& key) const { return model.segments2D.at(key).HasLine3D(); }
};

TEST(UnlikeSegmentsTest, LeaveOneOutResidualIsTheMissOfTheOthersLine) {
  GeometricTrack t;
  ASSERT_GE(t.track.size(), 4u);
  const ImageProjections projections = MakeImageProjections(t.model);
  // The others are exact, so their line is the true one and the shifted member misses it by the shift.
  t.Shift(t.track[0], 2.5);
  EXPECT_NEAR(LeaveOneOutResidual(t.model, projections, t.track, t.track[0]), 2.5, 1e-6);
  // A member not in the model, or a track with no other image: unknown.
  EXPECT_TRUE(std::isnan(LeaveOneOutResidual(t.model, projections, t.track, {999, 0})));
  EXPECT_TRUE(std::isnan(LeaveOneOutResidual(t.model, projections, {t.track[1]}, t.track[1])));
}

TEST(UnlikeSegmentsTest, AnUnlikeMemberStaysWhenTheGeometryVouchesForIt) {
  // Every member but the unlike one is 0.5 px off the line, alternately to either side; the unlike one
  // is on it, so the others' line misses it less than it misses the median member.
  GeometricTrack stays;
  for (size_t k = 1; k < stays.track.size(); ++k) stays.Shift(stays.track[k], k % 2 ? 0.5 : -0.5);
  std::fill(stays.descriptors[stays.track[0].first][stays.track[0].second].begin(),
            stays.descriptors[stays.track[0].first][stays.track[0].second].begin() + 8, uint8_t{0xFF});  // 64 bits
  EXPECT_EQ(DropUnlikeSegments(stays.descriptors, 10, 3, &stays.model).segments_dropped, 0);
  EXPECT_TRUE(stays.InTrack(stays.track[0]));
  // The same member 2 px off the line leaves.
  GeometricTrack leaves;
  for (size_t k = 1; k < leaves.track.size(); ++k) leaves.Shift(leaves.track[k], k % 2 ? 0.5 : -0.5);
  leaves.Shift(leaves.track[0], 2.0);
  leaves.descriptors = stays.descriptors;
  EXPECT_EQ(DropUnlikeSegments(leaves.descriptors, 10, 3, &leaves.model).segments_dropped, 1);
  EXPECT_FALSE(leaves.InTrack(leaves.track[0]));
  for (size_t k = 1; k < leaves.track.size(); ++k) EXPECT_TRUE(leaves.InTrack(leaves.track[k])) << k;
}

}  // namespace
}  // namespace plucker::model
