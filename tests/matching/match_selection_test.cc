#include "plucker/matching/match_selection.h"

#include <gtest/gtest.h>

namespace plucker::matching {
namespace {

MatchingSegment Segment(Eigen::Vector2d x1, Eigen::Vector2d x2) {
  MatchingSegment s;
  s.x1 = x1;
  s.x2 = x2;
  s.length = (x2 - x1).norm();
  s.direction = (x2 - x1) / s.length;
  s.line = x1.homogeneous().cross(x2.homogeneous());
  s.line /= s.line.head<2>().norm();
  return s;
}

// View v: horizontal segments at y = 100, 200, 300. View w: the same, plus at y = 400 a fragment collinear
// with the y = 300 one (x from 300 to 400 instead of 0 to 200).
MatchingView View(bool with_fragment) {
  MatchingView view;
  for (double y : {100.0, 200.0, 300.0}) view.segments.push_back(Segment({0.0, y}, {200.0, y}));
  if (with_fragment) view.segments.push_back(Segment({300.0, 300.5}, {400.0, 300.5}));
  return view;
}

LineCandidate Candidate(int a, int b, double score, double overlap = 1.0, int descriptor_distance = -1) {
  LineCandidate c;
  c.a = a;
  c.b = b;
  c.score = score;
  c.support_views = score > 0.0 ? 1 : 0;
  c.overlap = overlap;
  c.descriptor_distance = descriptor_distance;
  return c;
}

LineMatchingOptions Plain() {
  LineMatchingOptions options;
  options.weight_by_overlap = false;
  options.descriptor_scale = 0.0;
  return options;
}

TEST(MatchSelectionTest, SegmentsCollinear) {
  const MatchingSegment s = Segment({0.0, 0.0}, {100.0, 0.0});
  EXPECT_TRUE(SegmentsCollinear(s, Segment({150.0, 1.0}, {250.0, 1.5}), 2.0, 2.0));
  EXPECT_FALSE(SegmentsCollinear(s, Segment({150.0, 3.0}, {250.0, 3.0}), 2.0, 2.0));  // 3 px off
  EXPECT_FALSE(SegmentsCollinear(s, Segment({0.0, 0.0}, {100.0, 10.0}), 2.0, 20.0));  // 5.7° off
}

TEST(MatchSelectionTest, MutualBestWithMargin) {
  const MatchingView v = View(false), w = View(false);
  const LineMatchingOptions options = Plain();
  SelectionStats stats;
  // a0: b0 (5) well above b1 (1) → kept. a1: b1 (4) with runner-up b2 (3.5) above (1 − 0.25)·4 → refused.
  // a2: its only candidate b2 (3.6), but b2's runner-up a1 (3.5) is within the margin → refused.
  std::vector<LineCandidate> candidates = {Candidate(0, 0, 5.0), Candidate(0, 1, 1.0), Candidate(1, 1, 4.0),
                                           Candidate(1, 2, 3.5), Candidate(2, 2, 3.6)};
  EXPECT_EQ(SelectMatches(v, w, candidates, options, &stats), std::vector<int>({0}));
  EXPECT_EQ(stats.accepted, 1);
  // Without the margin: a0–b0, and for a1 its best b1 (b1's best is a1: 4 > 1), and a2–b2 (b2: 3.6 > 3.5).
  LineMatchingOptions no_margin = options;
  no_margin.uniqueness_margin = 0.0;
  stats = SelectionStats();
  EXPECT_EQ(SelectMatches(v, w, candidates, no_margin, &stats), std::vector<int>({0, 2, 4}));
  // Without mutual best, a1–b2 is still not taken (a1's best is b1), and b1–a0 neither.
  LineMatchingOptions one_sided = no_margin;
  one_sided.mutual_best = false;
  EXPECT_EQ(SelectMatches(v, w, candidates, one_sided, &stats), std::vector<int>({0, 2, 4}));
  // Not mutual: a0's best is b0, but b0's best is a1.
  candidates = {Candidate(0, 0, 5.0), Candidate(1, 0, 9.0)};
  stats = SelectionStats();
  EXPECT_EQ(SelectMatches(v, w, candidates, no_margin, &stats), std::vector<int>({1}));
  EXPECT_EQ(stats.rejected_not_mutual, 1);
  EXPECT_EQ(SelectMatches(v, w, candidates, one_sided, &stats), std::vector<int>({0, 1}));
}

// A runner-up collinear with the winner is a fragment of the same line: it neither breaks uniqueness
// nor is refused as "not the best".
TEST(MatchSelectionTest, CollinearFragmentsAreOneLine) {
  const MatchingView v = View(false), w = View(true);
  const std::vector<LineCandidate> candidates = {Candidate(2, 2, 4.0), Candidate(2, 3, 3.9)};
  SelectionStats stats;
  EXPECT_EQ(SelectMatches(v, w, candidates, Plain(), &stats), std::vector<int>({0, 1}));
}

TEST(MatchSelectionTest, SupportDescriptorsAndStrength) {
  const MatchingView v = View(false), w = View(false);
  LineMatchingOptions options = Plain();
  SelectionStats stats;
  // No support: dropped. A descriptor distance above the limit: dropped.
  std::vector<LineCandidate> candidates = {Candidate(0, 0, 0.0), Candidate(1, 1, 3.0, 1.0, 200)};
  EXPECT_TRUE(SelectMatches(v, w, candidates, options, &stats).empty());
  EXPECT_EQ(stats.rejected_support, 1);
  EXPECT_EQ(stats.rejected_descriptor, 1);
  // Strength: support × overlap × exp(−distance / scale).
  options.weight_by_overlap = true;
  options.descriptor_scale = 64.0;
  EXPECT_NEAR(MatchStrength(Candidate(0, 0, 3.0, 0.5, 32), options), 3.0 * 0.5 * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(MatchStrength(Candidate(0, 0, 3.0, 0.5), options), 1.5, 1e-15);  // no descriptors
  // The descriptor decides between two equally supported candidates.
  candidates = {Candidate(0, 0, 3.0, 1.0, 100), Candidate(0, 1, 3.0, 1.0, 10)};
  EXPECT_EQ(SelectMatches(v, w, candidates, options, &stats), std::vector<int>({1}));
  // Without third-view verification the overlap ranks.
  options.use_third_view = false;
  candidates = {Candidate(0, 0, 0.0, 0.9), Candidate(0, 1, 0.0, 0.3)};
  options.min_support_views = 0;
  EXPECT_EQ(SelectMatches(v, w, candidates, options, &stats), std::vector<int>({0}));
}

}  // namespace
}  // namespace plucker::matching
