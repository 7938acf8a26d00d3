#pragma once

#include <string>
#include <vector>

#include "plucker/colmap/scene/line_match.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/segment_labels.h"

namespace plucker {
namespace evaluation {

// How good a model's line tracks are against labelled ground truth (segment_labels.h), by issue 11's
// rules:
//  - a track (the segments sharing a LINE3D_ID) is judged when at least one member is labelled; its
//    label is the majority label of its members (ties: the smaller label);
//  - a member of a judged track is correct when it carries that label, or when both its endpoints
//    (pinhole image) lie within `correct_distance_px` of the projection of that label's 3D line;
//  - track precision = correct members / members of judged tracks;
//  - pairwise: every two members of one track in different images form a pair; a pair is judged when
//    both are labelled and correct when the labels agree. Recall = correct pairs / all pairs of
//    labelled segments in different images with the same label;
//  - a label is recovered when it is the label of some judged track with at least `min_track_views`
//    images, and recovered pure when that track is pure (issue 20: a line a user can trust); `labels` counts the
//    reference lines (labels), `labels_seen` those with labelled segments in at least `min_track_views` images (the
//    ones a matcher could recover).
// The same pairwise rule is applied to a list of matches (line_matches.txt) when given.
struct TrackScore {
  int tracks = 0;
  int judged_tracks = 0;
  int pure_tracks = 0;  // judged tracks whose members are all correct
  long long judged_members = 0;
  long long correct_members = 0;
  long long judged_pairs = 0;
  long long correct_pairs = 0;
  long long true_pairs = 0;
  long long judged_matches = 0;
  long long correct_matches = 0;
  int labels = 0;
  int labels_seen = 0;
  int recovered = 0;
  int pure_recovered = 0;    // labels that are the majority of a pure judged track in ≥ min_track_views images
  int duplicate_tracks = 0;  // judged tracks beyond the first for a label (a line split into tracks)

  double PureFraction() const { return judged_tracks ? double(pure_tracks) / judged_tracks : 0.0; }
  double TrackPrecision() const { return judged_members ? double(correct_members) / judged_members : 0.0; }
  double PairPrecision() const { return judged_pairs ? double(correct_pairs) / judged_pairs : 0.0; }
  double PairRecall() const { return true_pairs ? double(correct_pairs) / true_pairs : 0.0; }
  double MatchPrecision() const { return judged_matches ? double(correct_matches) / judged_matches : 0.0; }
  std::string Summary() const;
};

struct TrackScoringOptions {
  double correct_distance_px = 3.0;
  int min_track_views = 3;
  // false: a member in an image where the reference does not annotate its track's label
  // (SegmentLabels::annotated_images) is not judged — neither correct nor wrong, out of the member counts
  // and of purity — instead of being judged by the label's 3D line extrapolated into that view. A second
  // figure for a reference that annotates each line in some views only (VGG's house); the rules above
  // are issue 11's and stay the default.
  bool judge_unannotated_views = true;
};

// One track (elements of `model`) judged by the rules above: its majority label (-1 when no member is
// labelled: the track is not judged) and, per element in the track's order, whether it is correct.
struct TrackJudgement {
  int majority = -1;
  std::vector<char> correct;
  std::vector<char> judged;  // per element: false when left unjudged (judge_unannotated_views false)
  bool Pure() const;         // every judged element correct
};
TrackJudgement JudgeTrack(const colmap::Reconstruction& model, const SegmentLabels& labels,
                          const std::vector<colmap::LineTrackElement>& track, const TrackScoringOptions& options = {});

TrackScore ScoreLineTracks(const colmap::Reconstruction& model, const SegmentLabels& labels,
                           const colmap::LineMatches* matches = nullptr, const TrackScoringOptions& options = {});

}  // namespace evaluation
}  // namespace plucker
