#include "plucker/evaluation/segment_labels.h"

#include <gtest/gtest.h>

#include <set>

namespace plucker::evaluation {
namespace {

colmap::Reconstruction OneImage() {
  colmap::Reconstruction model;
  colmap::Image image;
  image.image_id = 1;
  model.images[1] = image;
  image.image_id = 2;
  model.images[2] = image;
  return model;
}

void Add(colmap::Reconstruction* model, colmap::image_t image, colmap::segment_t id, Eigen::Vector2d p1,
         Eigen::Vector2d p2, colmap::line3D_t line = colmap::kInvalidLine3DId) {
  model->segments2D[{image, id}] = {image, id, p1, p2, line, {}};
}

TEST(SegmentLabelsTest, DetectedSegmentsTakeTheLabelOfTheReferenceSegmentTheyLieOn) {
  colmap::Reconstruction reference = OneImage();
  // Reference tracks 10 and 11 share a segment (duplicate rows): one label. Track 12 its own.
  Add(&reference, 1, 0, {0, 0}, {100, 0}, 10);
  Add(&reference, 1, 1, {0, 0}, {100, 0}, 11);  // the same segment again, for track 11
  Add(&reference, 2, 0, {0, 50}, {100, 50}, 11);
  Add(&reference, 1, 2, {0, 100}, {0, 200}, 12);
  Add(&reference, 1, 3, {300, 300}, {400, 300});  // in no track: labels nothing
  std::map<colmap::line3D_t, colmap::Line3D> lines;
  for (colmap::line3D_t id : {10, 11, 12}) lines[id].line = PluckerLine::FromPoints({0, 0, 1}, {1, 0, 1});

  colmap::Reconstruction detected = OneImage();
  Add(&detected, 1, 0, {10, 1.5}, {90, 1.5});    // 1.5 px off, inside: label of 10/11
  Add(&detected, 1, 1, {10, 2.5}, {90, 2.5});    // 2.5 px off: none
  Add(&detected, 1, 2, {0, 0}, {100, 6});        // 3.4° off: none
  Add(&detected, 1, 3, {60, 0.5}, {160, 0.5});   // overlaps 40 of 100: none
  Add(&detected, 1, 4, {70, 0.5}, {130, 0.5});   // overlaps 30 of its 60 (half the shorter): label
  Add(&detected, 1, 5, {1, 120}, {1, 150});      // on 12
  Add(&detected, 1, 6, {310, 300}, {390, 300});  // on the untracked segment: none
  Add(&detected, 2, 0, {20, 49}, {80, 49});      // image 2, on 11's segment there
  const SegmentLabels labels = LabelSegmentsOnReference(reference, lines, detected);
  ASSERT_EQ(labels.lines.size(), 2u);  // {10, 11} and {12}
  EXPECT_EQ(labels.lines.at(0).size(), 2u);
  EXPECT_EQ(labels.label.size(), 4u);
  EXPECT_EQ(labels.label.at({1, 0}), 0);
  EXPECT_EQ(labels.label.at({1, 4}), 0);
  EXPECT_EQ(labels.label.at({1, 5}), 1);
  EXPECT_EQ(labels.label.at({2, 0}), 0);
  // The images where the reference annotates each label: {10, 11} in images 1 and 2, 12 in image 1.
  EXPECT_EQ(labels.annotated_images.at(0), (std::set<colmap::image_t>{1, 2}));
  EXPECT_EQ(labels.annotated_images.at(1), (std::set<colmap::image_t>{1}));
}

TEST(SegmentLabelsTest, LabelsFromTruthKeepTheIds) {
  std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::line3D_t> truth = {{{1, 3}, 7}, {{2, 5}, 9}};
  std::map<colmap::line3D_t, colmap::Line3D> lines;
  lines[7].line = PluckerLine::FromPoints({0, 0, 1}, {1, 0, 1});
  lines[9].line = PluckerLine::FromPoints({0, 1, 1}, {1, 1, 1});
  const SegmentLabels labels = LabelsFromTruth(truth, lines);
  EXPECT_EQ(labels.label.at({1, 3}), 7);
  EXPECT_EQ(labels.label.at({2, 5}), 9);
  EXPECT_EQ(labels.lines.size(), 2u);
}

}  // namespace
}  // namespace plucker::evaluation
