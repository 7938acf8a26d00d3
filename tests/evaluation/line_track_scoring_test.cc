#include "plucker/evaluation/line_track_scoring.h"

#include <gtest/gtest.h>

namespace plucker::evaluation {
namespace {

// Three images from one pinhole camera at the origin (f = 100, principal point (50, 50)). Label 0 is
// the 3D line y = 0, z = 1 (image row y = 50), label 1 the line y = 0.2, z = 1 (row y = 70).
struct Scene {
  colmap::Reconstruction model;
  SegmentLabels labels;

  Scene() {
    colmap::Camera camera;
    camera.camera_id = 1;
    camera.model_id = colmap::CameraModelNameToId("PINHOLE");
    camera.width = camera.height = 100;
    camera.params = {100, 100, 50, 50};
    model.cameras[1] = camera;
    for (colmap::image_t i : {1, 2, 3}) {
      colmap::Image image;
      image.image_id = i;
      image.camera_id = 1;
      image.name = "i" + std::to_string(i);
      model.images[i] = image;
    }
    labels.lines[0] = {PluckerLine::FromPoints({0, 0, 1}, {1, 0, 1})};
    labels.lines[1] = {PluckerLine::FromPoints({0, 0.2, 1}, {1, 0.2, 1})};
  }
  void Add(colmap::image_t image, colmap::segment_t id, double row, colmap::line3D_t track, int label) {
    model.segments2D[{image, id}] = {image, id, {10, row}, {90, row}, track, {}};
    if (label >= 0) labels.label[{image, id}] = label;
  }
};

TEST(LineTrackScoringTest, CountsFollowTheRules) {
  Scene s;
  constexpr colmap::line3D_t kNone = colmap::kInvalidLine3DId;
  // Track 1: three members on label 0, labelled 0.
  s.Add(1, 0, 50, 1, 0);
  s.Add(2, 0, 50, 1, 0);
  s.Add(3, 0, 50, 1, 0);
  // Track 2: two members labelled 1; one labelled 0 (wrong, 20 px from label 1's line); one unlabelled
  // 0.8 px from label 1's line (correct by the 3 px rule).
  s.Add(1, 1, 70, 2, 1);
  s.Add(2, 1, 70, 2, 1);
  s.Add(3, 1, 50, 2, 0);
  s.Add(3, 2, 70.8, 2, -1);
  // Track 3: no labelled member, not judged. A labelled segment in no track.
  s.Add(1, 2, 20, 3, -1);
  s.Add(2, 2, 20, 3, -1);
  s.Add(2, 3, 70, kNone, 1);
  colmap::LineMatches matches(3);
  matches[0] = {1, 0, 2, 0};
  matches[1] = {1, 1, 3, 1};
  matches[2] = {1, 2, 2, 2};

  const TrackScore score = ScoreLineTracks(s.model, s.labels, &matches);
  EXPECT_EQ(score.tracks, 3);
  EXPECT_EQ(score.judged_tracks, 2);
  EXPECT_EQ(score.pure_tracks, 1);
  EXPECT_EQ(score.judged_members, 7);
  EXPECT_EQ(score.correct_members, 6);
  EXPECT_DOUBLE_EQ(score.TrackPrecision(), 6.0 / 7.0);
  // Pairs in different images with both labelled: track 1 three (all right), track 2 three (one right).
  EXPECT_EQ(score.judged_pairs, 6);
  EXPECT_EQ(score.correct_pairs, 4);
  // All same-label pairs across images: label 0 has 1, 1, 2 segments in images 1–3 → 5 pairs; label 1
  // has 1, 2 in images 1, 2 → 2 pairs.
  EXPECT_EQ(score.true_pairs, 7);
  EXPECT_DOUBLE_EQ(score.PairRecall(), 4.0 / 7.0);
  EXPECT_EQ(score.judged_matches, 2);
  EXPECT_EQ(score.correct_matches, 1);
  EXPECT_EQ(score.labels, 2);
  EXPECT_EQ(score.labels_seen, 1);  // label 1 is seen in two images only
  EXPECT_EQ(score.recovered, 2);
  // Label 0 is the majority of the pure track 1; label 1 only of the impure track 2.
  EXPECT_EQ(score.pure_recovered, 1);
  EXPECT_DOUBLE_EQ(score.PureFraction(), 0.5);
  EXPECT_EQ(score.duplicate_tracks, 0);
  EXPECT_NE(score.Summary().find("track precision 0.857"), std::string::npos) << score.Summary();

  // A second track of label 0: a duplicate.
  s.Add(1, 5, 50, 4, 0);
  s.Add(2, 5, 50, 4, 0);
  s.Add(3, 5, 50, 4, 0);
  EXPECT_EQ(ScoreLineTracks(s.model, s.labels).duplicate_tracks, 1);
}

// With judge_unannotated_views false, a member in an image where the reference does not annotate its
// track's label is left out of the judgement: neither correct nor wrong.
TEST(LineTrackScoringTest, MembersWhereTheLabelIsNotAnnotatedCanBeLeftUnjudged) {
  Scene s;
  // One track of label 1: labelled in images 1 and 2, and an unlabelled member in image 3 on label 0's
  // row, 20 px from label 1's line: wrong by the 3 px rule.
  s.Add(1, 0, 70, 1, 1);
  s.Add(2, 0, 70, 1, 1);
  s.Add(3, 0, 50, 1, -1);
  TrackScoringOptions options;
  const TrackScore all = ScoreLineTracks(s.model, s.labels, nullptr, options);
  EXPECT_EQ(all.pure_tracks, 0);
  EXPECT_EQ(all.judged_members, 3);
  EXPECT_EQ(all.correct_members, 2);
  options.judge_unannotated_views = false;
  // Without annotated images recorded (a simulation's labels) every view counts as annotated.
  EXPECT_EQ(ScoreLineTracks(s.model, s.labels, nullptr, options).pure_tracks, 0);
  // The reference annotates label 1 in images 1 and 2 only: the member in image 3 is not judged.
  s.labels.annotated_images[1] = {1, 2};
  const TrackScore annotated = ScoreLineTracks(s.model, s.labels, nullptr, options);
  EXPECT_EQ(annotated.judged_tracks, 1);
  EXPECT_EQ(annotated.pure_tracks, 1);
  EXPECT_EQ(annotated.judged_members, 2);
  EXPECT_EQ(annotated.correct_members, 2);
  const TrackJudgement judgement = JudgeTrack(s.model, s.labels, {{1, 0}, {2, 0}, {3, 0}}, options);
  EXPECT_EQ(judgement.judged, (std::vector<char>{1, 1, 0}));
  EXPECT_EQ(judgement.correct, (std::vector<char>{1, 1, 0}));
  EXPECT_TRUE(judgement.Pure());
  // Annotated there too: judged, and wrong.
  s.labels.annotated_images[1].insert(3);
  EXPECT_EQ(ScoreLineTracks(s.model, s.labels, nullptr, options).pure_tracks, 0);
}

}  // namespace
}  // namespace plucker::evaluation
