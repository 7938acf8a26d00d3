#include "plucker/evaluation/line_track_scoring.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace evaluation {

namespace {

using Key = std::pair<colmap::image_t, colmap::segment_t>;

int LabelOf(const SegmentLabels& labels, const Key& key) {
  const auto found = labels.label.find(key);
  return found == labels.label.end() ? -1 : found->second;
}

// Both endpoints (pinhole image) within `distance` of the image of one of the label's lines.
bool NearLabelLine(const colmap::Reconstruction& model, const SegmentLabels& labels, int label, const Key& key,
                   double distance) {
  const auto lines = labels.lines.find(label);
  if (lines == labels.lines.end()) return false;
  const colmap::Image& image = model.images.at(key.first);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const colmap::LineSegment2D& s = model.segments2D.at(key);
  const Matrix34d P = model::PinholeProjection(camera, image);
  const Eigen::Vector2d x1 = model::ToPinholeImage(camera, s.p1), x2 = model::ToPinholeImage(camera, s.p2);
  for (const PluckerLine& line : lines->second) {
    const Eigen::Vector3d l = ProjectLine(P, line);
    if (std::abs(l.dot(x1.homogeneous())) <= distance && std::abs(l.dot(x2.homogeneous())) <= distance) return true;
  }
  return false;
}

}  // namespace

std::string TrackScore::Summary() const {
  char buffer[640];
  std::snprintf(buffer, sizeof(buffer),
                "tracks %d (judged %d, pure %d): track precision %.3f (%lld/%lld members); pairwise precision %.3f "
                "(%lld/%lld), recall %.3f (of %lld); matches precision %.3f (%lld/%lld); lines recovered %d of %d, "
                "%d by a pure track (%d seen in enough images; %d duplicate tracks)",
                tracks, judged_tracks, pure_tracks, TrackPrecision(), correct_members, judged_members, PairPrecision(),
                correct_pairs, judged_pairs, PairRecall(), true_pairs, MatchPrecision(), correct_matches,
                judged_matches, recovered, labels, pure_recovered, labels_seen, duplicate_tracks);
  return buffer;
}

bool TrackJudgement::Pure() const {
  for (size_t i = 0; i < correct.size(); ++i) {
    if (judged[i] && !correct[i]) return false;
  }
  return true;
}

TrackJudgement JudgeTrack(const colmap::Reconstruction& model, const SegmentLabels& labels,
                          const std::vector<colmap::LineTrackElement>& track, const TrackScoringOptions& options) {
  TrackJudgement judgement;
  std::map<int, int> votes;
  for (const colmap::LineTrackElement& e : track) {
    const int label = LabelOf(labels, {e.image_id, e.segment_id});
    if (label >= 0) ++votes[label];
  }
  if (votes.empty()) return judgement;
  int majority = votes.begin()->first;
  for (const auto& [label, count] : votes) {
    if (count > votes[majority]) majority = label;
  }
  judgement.majority = majority;
  const auto annotated = labels.annotated_images.find(majority);
  for (const colmap::LineTrackElement& e : track) {
    const Key key{e.image_id, e.segment_id};
    judgement.correct.push_back(LabelOf(labels, key) == majority ||
                                NearLabelLine(model, labels, majority, key, options.correct_distance_px));
    judgement.judged.push_back(options.judge_unannotated_views || annotated == labels.annotated_images.end() ||
                               annotated->second.count(e.image_id) > 0);
  }
  return judgement;
}

TrackScore ScoreLineTracks(const colmap::Reconstruction& model, const SegmentLabels& labels,
                           const colmap::LineMatches* matches, const TrackScoringOptions& options) {
  TrackScore score;
  std::set<int> recovered, pure_recovered;
  std::map<int, int> tracks_per_label;
  for (const auto& [id, track] : model::LineTracksFromSegments(model)) {
    ++score.tracks;
    const TrackJudgement judgement = JudgeTrack(model, labels, track, options);
    if (judgement.majority < 0) continue;
    const int majority = judgement.majority;
    std::set<colmap::image_t> images;
    for (const colmap::LineTrackElement& e : track) images.insert(e.image_id);
    ++score.judged_tracks;
    for (size_t i = 0; i < track.size(); ++i) {
      score.judged_members += judgement.judged[i];
      score.correct_members += judgement.judged[i] && judgement.correct[i];
    }
    const bool pure = judgement.Pure();
    score.pure_tracks += pure;
    if (static_cast<int>(images.size()) >= options.min_track_views) {
      recovered.insert(majority);
      if (pure) pure_recovered.insert(majority);
      ++tracks_per_label[majority];
    }
    for (size_t i = 0; i < track.size(); ++i) {
      for (size_t j = i + 1; j < track.size(); ++j) {
        if (track[i].image_id == track[j].image_id) continue;
        const int li = LabelOf(labels, {track[i].image_id, track[i].segment_id});
        const int lj = LabelOf(labels, {track[j].image_id, track[j].segment_id});
        if (li < 0 || lj < 0) continue;
        ++score.judged_pairs;
        score.correct_pairs += li == lj;
      }
    }
  }
  // All same-label pairs in different images.
  std::map<int, std::map<colmap::image_t, long long>> per_label_image;
  for (const auto& [key, label] : labels.label) {
    if (model.segments2D.count(key)) ++per_label_image[label][key.first];
  }
  for (const auto& [label, per_image] : per_label_image) {
    long long sum = 0, sum_sq = 0;
    for (const auto& [image, n] : per_image) {
      sum += n;
      sum_sq += n * n;
    }
    score.true_pairs += (sum * sum - sum_sq) / 2;
  }
  score.labels = static_cast<int>(labels.lines.size());
  for (const auto& [label, per_image] : per_label_image) {
    score.labels_seen += static_cast<int>(per_image.size()) >= options.min_track_views;
  }
  score.recovered = static_cast<int>(recovered.size());
  score.pure_recovered = static_cast<int>(pure_recovered.size());
  for (const auto& [label, count] : tracks_per_label) score.duplicate_tracks += count - 1;
  if (matches) {
    for (const colmap::LineMatch& m : *matches) {
      const int l1 = LabelOf(labels, {m.image_id1, m.segment_id1});
      const int l2 = LabelOf(labels, {m.image_id2, m.segment_id2});
      if (l1 < 0 || l2 < 0) continue;
      ++score.judged_matches;
      score.correct_matches += l1 == l2;
    }
  }
  return score;
}

}  // namespace evaluation
}  // namespace plucker
