#include "plucker/opencv/lbd_descriptors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <opencv2/line_descriptor.hpp>
#include <random>

#include "plucker/opencv/pixel_convention.h"
#include "support/synthetic_images.h"

namespace plucker::opencv {
namespace {

// Overlapping rectangles and triangles of random grey levels, slightly blurred: many edges of distinct appearance.
cv::Mat Mondrian(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat image(height, width, CV_8U, cv::Scalar(128));
  for (int k = 0; k < 40; ++k) {
    const int x = static_cast<int>(rng() % width), y = static_cast<int>(rng() % height);
    const int w = 20 + static_cast<int>(rng() % (width / 3)), h = 20 + static_cast<int>(rng() % (height / 3));
    cv::rectangle(image, cv::Rect(x, y, w, h), cv::Scalar(static_cast<double>(rng() % 256)), cv::FILLED);
  }
  for (int k = 0; k < 30; ++k) {  // and oblique edges
    std::vector<cv::Point> triangle;
    for (int j = 0; j < 3; ++j)
      triangle.emplace_back(static_cast<int>(rng() % width), static_cast<int>(rng() % height));
    cv::fillConvexPoly(image, triangle, cv::Scalar(static_cast<double>(rng() % 256)), cv::LINE_AA);
  }
  cv::GaussianBlur(image, image, cv::Size(3, 3), 0.8);
  return image;
}

std::vector<ImageSegment> RandomSegments(int count, int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.0, width), y(0.0, height), length(10.0, 120.0), angle(-3.2, 3.2);
  std::vector<ImageSegment> segments;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const double a = angle(rng), l = length(rng);
    segments.push_back({p, p + l * Eigen::Vector2d(std::cos(a), std::sin(a))});  // may leave the image
  }
  return segments;
}

std::vector<colmap::LineDescriptor> Describe(const cv::Mat& image, const std::vector<ImageSegment>& segments) {
  std::vector<colmap::LineDescriptor> descriptors;
  std::string error;
  EXPECT_TRUE(ComputeLbdDescriptors(image, segments, &descriptors, &error)) << error;
  EXPECT_EQ(descriptors.size(), segments.size());
  return descriptors;
}

// A segment's descriptor depends on the segment and the image only: computed alone, among others, or
// in another order, it is the same 32 bytes. So the rows of compute() are filed under the right segments.
TEST(LbdDescriptors, EachSegmentKeepsItsOwnDescriptor) {
  const cv::Mat image = Mondrian(320, 240, 1);
  const std::vector<ImageSegment> segments = RandomSegments(200, 320, 240, 2);
  const std::vector<colmap::LineDescriptor> together = Describe(image, segments);
  std::vector<size_t> order(segments.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  std::vector<ImageSegment> shuffled;
  for (size_t i : order) shuffled.push_back(segments[i]);
  const std::vector<colmap::LineDescriptor> in_other_order = Describe(image, shuffled);
  for (size_t k = 0; k < order.size(); ++k) EXPECT_EQ(in_other_order[k], together[order[k]]) << "segment " << order[k];
  for (size_t i = 0; i < segments.size(); i += 17) {
    EXPECT_EQ(Describe(image, {segments[i]}).front(), together[i]) << "segment " << i;
  }
  // Distinct segments have distinct descriptors (a mix-up of rows would not be visible otherwise).
  int distinct_neighbours = 0;
  for (size_t i = 0; i + 1 < together.size(); ++i) distinct_neighbours += together[i] != together[i + 1];
  EXPECT_GT(distinct_neighbours, 190);
}

// compute() counts lines in 16 bits: more than 8192 segments go in chunks, and the chunk borders keep
// the association.
TEST(LbdDescriptors, ManySegmentsAreDescribedInChunks) {
  const cv::Mat image = Mondrian(200, 150, 4);
  const std::vector<ImageSegment> segments = RandomSegments(20000, 200, 150, 5);
  const std::vector<colmap::LineDescriptor> together = Describe(image, segments);
  for (size_t i : {size_t{0}, size_t{8191}, size_t{8192}, size_t{8193}, size_t{16383}, size_t{16384}, size_t{19999}}) {
    EXPECT_EQ(Describe(image, {segments[i]}).front(), together[i]) << "segment " << i;
  }
}

TEST(LbdDescriptors, EmptyListAndBadImage) {
  std::vector<colmap::LineDescriptor> descriptors(3);
  std::string error;
  EXPECT_TRUE(ComputeLbdDescriptors(Mondrian(64, 48, 6), {}, &descriptors, &error));
  EXPECT_TRUE(descriptors.empty());
  const cv::Mat color(48, 64, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_FALSE(ComputeLbdDescriptors(color, RandomSegments(2, 64, 48, 7), &descriptors, &error));
  EXPECT_NE(error.find("8-bit one-channel"), std::string::npos) << error;
}

// The darker side ends up on the left of p1 → p2 on screen (y down), whichever way the segment came.
TEST(LbdDescriptors, OrientationPutsTheDarkSideLeft) {
  // Bright where x > 100 (normal +x): walking up the edge (towards -y) the dark side is on the left.
  const cv::Mat image = testing::RenderHalfPlane(200, 160, 0.0, 0.0);
  ImageSegment down{{100.0, 20.0}, {100.0, 140.0}};
  ImageSegment up{{100.0, 140.0}, {100.0, 20.0}};
  OrientSegment(image, &down);
  OrientSegment(image, &up);
  EXPECT_EQ(down.p1, Eigen::Vector2d(100.0, 140.0));
  EXPECT_EQ(up.p1, Eigen::Vector2d(100.0, 140.0));
  EXPECT_EQ(Describe(image, {down}), Describe(image, {up}));
  // Reversed by hand, the descriptor changes: LBD depends on the direction.
  EXPECT_NE(Describe(image, {down}).front(), Describe(image, {{down.p2, down.p1}}).front());
  ImageSegment flat{{10.0, 10.0}, {10.0, 10.0}};
  OrientSegment(image, &flat);  // zero length: left alone
  EXPECT_EQ(flat.p1, Eigen::Vector2d(10.0, 10.0));
}

// An independent computation: OpenCV's own pipeline (BinaryDescriptor::detect, whose EDLines
// orients and files its KeyLines itself, then compute). Our orientation agrees with its on every line,
// and our KeyLines, built from the endpoints alone, give nearly its descriptors (they differ where its
// support length, the number of chain pixels, differs from the rounded length) while different lines
// are ~100 bits apart.
TEST(LbdDescriptors, AgreesWithOpenCvsOwnDetectAndCompute) {
  const cv::Mat image = Mondrian(480, 360, 8);
  namespace ld = cv::line_descriptor;
  cv::Ptr<ld::BinaryDescriptor> lbd = ld::BinaryDescriptor::createBinaryDescriptor();
  std::vector<ld::KeyLine> keylines;
  lbd->detect(image, keylines);
  ASSERT_GT(keylines.size(), 30u);
  cv::Mat theirs;
  lbd->compute(image, keylines, theirs);
  std::vector<ImageSegment> segments;
  for (const ld::KeyLine& kl : keylines) {
    segments.push_back({FromOpenCvPixel(kl.startPointX, kl.startPointY), FromOpenCvPixel(kl.endPointX, kl.endPointY)});
  }
  const std::vector<colmap::LineDescriptor> ours = Describe(image, segments);
  std::vector<int> same_line, other_line;
  for (size_t i = 0; i < segments.size(); ++i) {
    ImageSegment oriented = segments[i];
    OrientSegment(image, &oriented);
    EXPECT_EQ(oriented.p1, segments[i].p1) << "line " << i;
    colmap::LineDescriptor reference;
    std::memcpy(reference.data(), theirs.ptr<uchar>(static_cast<int>(i)), reference.size());
    same_line.push_back(colmap::HammingDistance(reference, ours[i]));
    if (i > 0) other_line.push_back(colmap::HammingDistance(reference, ours[i - 1]));
  }
  std::sort(same_line.begin(), same_line.end());
  std::sort(other_line.begin(), other_line.end());
  EXPECT_LE(same_line[same_line.size() / 2], 8);
  EXPECT_GE(other_line[other_line.size() / 2], 60);
}

}  // namespace
}  // namespace plucker::opencv
