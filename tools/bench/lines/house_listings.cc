#include "house_listings.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plucker/geometry/projective_camera.h"
#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/image_pair_matching.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/matching/matching_view.h"
#include "plucker/matching/third_view_support.h"
#include "plucker/matching/track_geometry.h"
#include "plucker/model/model_views.h"
#include "plucker/model/unlike_segments.h"

namespace plucker {
namespace line_bench {
namespace {

// Distance (pinhole pixels, both endpoints, the larger) of a segment of `model` from `line`'s image.
double SegmentLineDistance(const colmap::Reconstruction& model, const colmap::LineSegment2D& s,
                           const PluckerLine& line) {
  const colmap::Image& image = model.images.at(s.image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const Eigen::Vector3d l = ProjectLine(model::PinholeProjection(camera, image), line);
  return std::max(std::abs(l.dot(model::ToPinholeImage(camera, s.p1).homogeneous())),
                  std::abs(l.dot(model::ToPinholeImage(camera, s.p2).homogeneous())));
}

// The judge (line_track_scoring.h) for the listings: a segment's label (-1: none) and a member's distance
// (px) from a label's VGG line, for printing; JudgeTrack says which members are correct.
const evaluation::TrackScoringOptions kJudge;

int LabelOf(const HouseRun& run, const colmap::LineSegment2D& s) {
  const auto found = run.labels.label.find({s.image_id, s.segment_id});
  return found == run.labels.label.end() ? -1 : found->second;
}

// A track of run.judged from its members.
evaluation::TrackJudgement Judge(const HouseRun& run, const std::vector<const colmap::LineSegment2D*>& members) {
  std::vector<colmap::LineTrackElement> track;
  for (const auto* s : members) track.push_back({s->image_id, s->segment_id});
  return evaluation::JudgeTrack(run.judged, run.labels, track, kJudge);
}

double DistanceFromLabel(const HouseRun& run, const colmap::LineSegment2D& s, int label) {
  double distance = 1e9;
  for (const PluckerLine& l : run.labels.lines.at(label))
    distance = std::min(distance, SegmentLineDistance(run.judged, s, l));
  return distance;
}

// VGG's rows (LINE3D_IDs) merged into `label`, and the images where VGG annotates one of them: elsewhere
// the judge has only the reference line's projection to go by (line_track_scoring.h), extrapolated.
std::vector<colmap::line3D_t> ReferenceRows(const House& house, const evaluation::SegmentLabels& labels, int label) {
  std::vector<colmap::line3D_t> rows;
  for (const PluckerLine& l : labels.lines.at(label)) {
    for (const auto& [id, reference] : house.imported.reference.lines3D) {
      if (reference.line.coords() == l.coords()) rows.push_back(id);
    }
  }
  return rows;
}

std::set<colmap::image_t> AnnotatedImages(const House& house, const evaluation::SegmentLabels& labels, int label) {
  std::set<colmap::image_t> images;
  for (const colmap::line3D_t row : ReferenceRows(house, labels, label)) {
    for (const auto& element : house.imported.reference.lines3D.at(row).track) images.insert(element.image_id);
  }
  return images;
}

// Why segments a (of v) and b (of w) are not a candidate: the first rule of FindEpipolarCandidates whose
// removal (with the earlier ones removed too) makes them one.
const char* CandidateRefusal(const matching::MatchingView& v, const matching::MatchingView& w, int a, int b,
                             const matching::LineMatchingOptions& options) {
  matching::LineMatchingOptions relaxed = options;
  const std::vector<std::pair<const char*, std::function<void()>>> rules = {
      {"epipolar overlap", [&] { relaxed.min_overlap = 0.0; }},
      {"plane angle", [&] { relaxed.min_plane_angle_deg = 0.0; }},
      {"depth", [&] {
         relaxed.require_positive_depth = false;
         relaxed.depth_range_factor = 0.0;
       }}};
  for (const auto& [name, relax] : rules) {
    relax();
    matching::CandidateStats ignored;
    for (const auto& c : matching::FindEpipolarCandidates(v, w, relaxed, &ignored)) {
      if (c.a == a && c.b == b) return name;
    }
  }
  return "none of the rules (overlap, plane angle, depth)";
}

// The strongest candidate (MatchStrength) of segment k of the pair's first view (`by_a`) or second.
const matching::LineCandidate* StrongestCandidate(const std::vector<matching::LineCandidate>& candidates, bool by_a,
                                                  int k, const matching::LineMatchingOptions& options) {
  const matching::LineCandidate* best = nullptr;
  for (const auto& c : candidates) {
    if ((by_a ? c.a : c.b) != k) continue;
    if (!best || matching::MatchStrength(c, options) > matching::MatchStrength(*best, options)) best = &c;
  }
  return best;
}

void PrintQuartiles(const char* what, std::vector<int> v) {
  if (v.empty()) return;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  std::printf("%s: %zu, quartiles %d / %d / %d, 90th percentile %d\n", what, n, v[n / 4], v[n / 2], v[(3 * n) / 4],
              v[(9 * n) / 10]);
}

}  // namespace

// --list-impure: every judged track with a wrong member, member by member: its label, its distance from
// the track's majority VGG line (VGG's cameras) and from the track's own line (the estimate's cameras).
void ListImpureTracks(const House& house, const HouseRun& run) {
  // The leave-one-view-out residual of each member (line_track_purification.h), with the estimate's
  // cameras as matching sees them.
  std::vector<matching::MatchingView> views;
  std::string error;
  matching::LineMatchingOptions matching_options;
  matching_options.min_segment_length_px = 0.0;
  matching::BuildMatchingViews(run.map, nullptr, matching_options, &views, &error);
  std::map<colmap::image_t, int> slot;
  for (size_t v = 0; v < views.size(); ++v) slot[views[v].image_id] = static_cast<int>(v);
  auto node_of = [&](const colmap::LineSegment2D& s) {
    const int v = slot.at(s.image_id);
    const auto& segments = views[v].segments;
    int k = 0;
    while (k < static_cast<int>(segments.size()) && segments[k].segment_id != s.segment_id) ++k;
    return matching::TrackNode{v, k};
  };
  std::map<std::string, colmap::image_t> judged_id;
  for (const auto& [id, image] : run.judged.images) judged_id[image.name] = id;
  // Per track, its members as (estimate segment, judged segment).
  std::map<colmap::line3D_t, std::vector<std::pair<colmap::LineSegment2D, colmap::LineSegment2D>>> tracks;
  for (const auto& [key, s] : run.map.segments2D) {
    if (!s.HasLine3D()) continue;
    const colmap::image_t j = judged_id.at(run.map.images.at(key.first).name);
    tracks[s.line3D_id].push_back({s, run.judged.segments2D.at({j, key.second})});
  }
  int correct_members = 0, correct_against = 0, wrong_members = 0, wrong_against = 0;
  int wrong_unannotated = 0;               // wrong members in a view where VGG does not annotate their track's line
  int wrong_labelled = 0;                  // wrong members that carry another line's label (VGG's segments say so)
  std::vector<double> labelled_distances;  // members carrying their track's label: px from that line's projection
  std::vector<int> correct_hamming, wrong_hamming;  // each member's NearestOtherImageDistance
  for (const auto& [id, members] : tracks) {
    std::vector<const colmap::LineSegment2D*> judged_members;
    for (const auto& m : members) judged_members.push_back(&m.second);
    const evaluation::TrackJudgement judgement = Judge(run, judged_members);
    const int majority = judgement.majority;
    if (majority < 0) continue;
    const auto line = run.map.lines3D.find(id);
    std::vector<matching::TrackNode> nodes;
    std::vector<model::SegmentKey> keys;  // in `members`' order, for the descriptors
    for (const auto& m : members) {
      nodes.push_back(node_of(m.first));
      keys.push_back({m.first.image_id, m.first.segment_id});
    }
    std::sort(nodes.begin(), nodes.end());
    // The track's orientation (the members' vote, track_geometry.h), to mark members against it.
    Eigen::Vector3d X1, X2;
    PluckerLine all;
    const bool oriented =
        matching::TriangulateTrackLine(views, nodes, &all) && matching::TrackExtent(views, nodes, all, &X1, &X2);
    if (oriented) matching::OrientTrackExtent(views, nodes, &X1, &X2);
    std::string rows;
    const std::set<colmap::image_t> annotated = AnnotatedImages(house, run.labels, majority);
    for (size_t i = 0; i < members.size(); ++i) {
      const auto& [own, s] = members[i];
      const double to_label = DistanceFromLabel(run, s, majority);
      const double to_own = line == run.map.lines3D.end() ? -1.0 : SegmentLineDistance(run.map, own, line->second.line);
      const matching::TrackNode node = node_of(own);
      std::vector<matching::TrackNode> others;
      for (const auto& n : nodes) {
        if (n.view != node.view) others.push_back(n);
      }
      PluckerLine without;
      const double loo =
          matching::CountTrackViews(others) >= 2 && matching::TriangulateTrackLine(views, others, &without)
              ? matching::MaxTrackResidual(views, {node}, without)
              : -1.0;
      const matching::MatchingView& view = views[node.view];
      // How much of the member lies within the others' extent projected into its view (0–1; -1 unknown).
      double overlap = -1.0;
      Eigen::Vector3d Y1, Y2;
      if (loo >= 0.0 && matching::TrackExtent(views, others, without, &Y1, &Y2) && view.Depth(Y1) > 0.0 &&
          view.Depth(Y2) > 0.0) {
        const matching::MatchingSegment& m = view.segments[node.segment];
        const double c = (view.Project(Y1) - m.x1).dot(m.direction), d = (view.Project(Y2) - m.x1).dot(m.direction);
        const double inside = std::min(m.length, std::max(c, d)) - std::max(0.0, std::min(c, d));
        overlap = std::max(0.0, inside) / m.length;
      }
      const bool against = oriented && view.Depth(X1) > 0.0 && view.Depth(X2) > 0.0 &&
                           !matching::ProjectsAlongSegment(view, view.segments[node.segment], X1, X2);
      const bool correct = judgement.correct[i];
      const int hamming = model::NearestOtherImageDistance(run.descriptors, keys, keys[i]);
      if (hamming >= 0) (correct ? correct_hamming : wrong_hamming).push_back(hamming);
      ++(correct ? correct_members : wrong_members);
      if (against) ++(correct ? correct_against : wrong_against);
      const bool unannotated = annotated.count(s.image_id) == 0;
      if (!correct && unannotated) ++wrong_unannotated;
      if (!correct && LabelOf(run, s) >= 0) ++wrong_labelled;
      if (LabelOf(run, s) == majority) labelled_distances.push_back(to_label);
      char row[320];
      std::snprintf(
          row, sizeof(row),
          "  %s%s %s segment %u: label %d, %.2f px from line %d%s, %.2f px from its own, %.2f px from the others', "
          "%.2f inside their extent, LBD %d from the nearest other image's\n",
          correct ? "  " : "!!", against ? "-" : " ", run.judged.images.at(s.image_id).name.c_str(), s.segment_id,
          LabelOf(run, s), to_label, majority, unannotated ? " (not annotated in this view)" : "", to_own, loo, overlap,
          hamming);
      rows += row;
    }
    if (!judgement.Pure())
      std::printf("track %llu (majority line %d):\n%s", static_cast<unsigned long long>(id), majority, rows.c_str());
  }
  std::printf("orientation against the track's ('-'): %d of %d correct members, %d of %d wrong ones\n", correct_against,
              correct_members, wrong_against, wrong_members);
  std::printf(
      "wrong members in a view where VGG does not annotate their track's line (judged by its projection "
      "alone): %d of %d\n",
      wrong_unannotated, wrong_members);
  std::printf(
      "wrong members that carry another line's label: %d of %d (the rest are unlabelled, judged by the "
      "projection of VGG's line)\n",
      wrong_labelled, wrong_members);
  PrintQuartiles(
      "correct members of judged tracks, LBD distance to the nearest member in another image (unlike_segments.h)",
      correct_hamming);
  PrintQuartiles(
      "wrong members of judged tracks, LBD distance to the nearest member in another image (unlike_segments.h)",
      wrong_hamming);
  // How far VGG's own projection is from segments VGG's annotation puts on the line: the judge's own error.
  std::sort(labelled_distances.begin(), labelled_distances.end());
  const size_t n = labelled_distances.size();
  if (n > 0) {
    const long over = std::count_if(labelled_distances.begin(), labelled_distances.end(),
                                    [](double d) { return d > kJudge.correct_distance_px; });
    std::printf(
        "members carrying their track's label, px from that VGG line's projection: median %.2f, 90th percentile "
        "%.2f, max %.2f; %ld of %zu beyond %.0f px\n",
        labelled_distances[n / 2], labelled_distances[(9 * n) / 10], labelled_distances[n - 1], over, n,
        kJudge.correct_distance_px);
  }
}

// --list-missing: every reference line seen in enough images that is not the majority of a pure track,
// with where its labelled segments went, image by image: the track (its majority label and whether it
// is pure) or "no track". Tells a line that was never matched from one split into short tracks or
// outvoted in a mixed one.
void ListMissingLines(const House& house, const HouseRun& run) {
  // Per track: members' labels, majority, purity by the judge's rule (line_track_scoring.h).
  std::map<colmap::line3D_t, std::vector<const colmap::LineSegment2D*>> tracks;
  for (const auto& [key, s] : run.judged.segments2D) {
    if (s.HasLine3D()) tracks[s.line3D_id].push_back(&s);
  }
  struct TrackFacts {
    int majority = -1;
    bool pure = true;
    std::set<colmap::image_t> images;
  };
  std::map<colmap::line3D_t, TrackFacts> facts;
  for (const auto& [id, members] : tracks) {
    TrackFacts& f = facts[id];
    for (const auto* s : members) f.images.insert(s->image_id);
    const evaluation::TrackJudgement judgement = Judge(run, members);
    f.majority = judgement.majority;
    f.pure = judgement.Pure();
  }
  // Per label: its labelled segments by image.
  std::map<int, std::map<colmap::image_t, std::vector<const colmap::LineSegment2D*>>> by_label;
  for (const auto& [key, label] : run.labels.label)
    by_label[label][key.first].push_back(&run.judged.segments2D.at(key));
  for (const auto& [label, images] : by_label) {
    if (static_cast<int>(images.size()) < kJudge.min_track_views) continue;
    bool pure_majority = false;
    for (const auto& [id, f] : facts)
      pure_majority |= f.majority == label && f.pure && static_cast<int>(f.images.size()) >= kJudge.min_track_views;
    if (pure_majority) continue;
    std::string rows;
    for (const colmap::line3D_t row : ReferenceRows(house, run.labels, label)) rows += " " + std::to_string(row);
    std::printf("line %d (VGG's row(s)%s; labelled segments in %zu images):\n", label, rows.c_str(), images.size());
    for (const auto& [image_id, segments] : images) {
      for (const auto* s : segments) {
        std::printf("    %s segment %u, %.0f px: ", run.judged.images.at(image_id).name.c_str(), s->segment_id,
                    (s->p2 - s->p1).norm());
        if (!s->HasLine3D()) {
          std::printf("no track\n");
          continue;
        }
        const TrackFacts& f = facts.at(s->line3D_id);
        std::printf("track %llu (%zu images, majority line %d, %s)\n", static_cast<unsigned long long>(s->line3D_id),
                    f.images.size(), f.majority, f.pure ? "pure" : "impure");
      }
    }
  }
}

// --trace-row ROW: how matching treated VGG row ROW's labelled segments, pair by pair of the model's
// image pairs (match_model_lines.h, steps 2-4): for two of its segments in the two views, whether they
// are a candidate (overlap, plane angle), their third-view support and descriptor distance, and each
// one's best-ranked candidate (its partner's label); "accepted" when the pair's matching kept them.
void TraceRow(const House& house, const HouseRun& run, colmap::line3D_t row) {
  int label = -1;
  for (const auto& [l, lines] : run.labels.lines) {
    for (const colmap::line3D_t r : ReferenceRows(house, run.labels, l)) label = r == row ? l : label;
  }
  if (label < 0) {
    std::printf("row %llu: no label\n", static_cast<unsigned long long>(row));
    return;
  }
  matching::LineMatchingSetup setup;
  matching::LineMatchingReport report;
  if (!matching::PrepareLineMatching(run.map, &run.descriptors, run.options.map.matching, &setup, &report)) return;
  const std::vector<matching::MatchingView>& views = setup.views;
  std::map<std::string, colmap::image_t> judged_id;
  for (const auto& [id, image] : run.judged.images) judged_id[image.name] = id;
  auto label_in = [&](int v, int k) {
    const colmap::image_t j = judged_id.at(run.map.images.at(views[v].image_id).name);
    return LabelOf(run, run.judged.segments2D.at({j, views[v].segments[k].segment_id}));
  };
  auto of_row = [&](int v) {
    std::vector<int> ks;
    for (size_t k = 0; k < views[v].segments.size(); ++k)
      if (label_in(v, static_cast<int>(k)) == label) ks.push_back(static_cast<int>(k));
    return ks;
  };
  std::printf("row %llu (line %d):\n", static_cast<unsigned long long>(row), label);
  for (const auto& [v, w] : setup.neighbors.pairs) {
    const std::vector<int> in_v = of_row(v), in_w = of_row(w);
    if (in_v.empty() || in_w.empty()) continue;
    const std::vector<int> support = matching::SupportViews(setup.neighbors, v, w, setup.options.max_support_views);
    matching::CandidateStats stats;
    std::vector<matching::LineCandidate> candidates =
        matching::FindEpipolarCandidates(views[v], views[w], setup.options, &stats);
    for (auto& c : candidates) matching::ScoreThirdViewSupport(views, support, setup.options, &c);
    const matching::PairMatches pair = matching::MatchImagePair(views, v, w, support, setup.options);
    for (const int a : in_v) {
      for (const int b : in_w) {
        std::printf("  %s seg %u - %s seg %u: ", run.map.images.at(views[v].image_id).name.c_str(),
                    views[v].segments[a].segment_id, run.map.images.at(views[w].image_id).name.c_str(),
                    views[w].segments[b].segment_id);
        const matching::LineCandidate* c = nullptr;
        for (const auto& x : candidates) c = x.a == a && x.b == b ? &x : c;
        if (!c) {
          std::printf("not a candidate (%s)\n", CandidateRefusal(views[v], views[w], a, b, setup.options));
          continue;
        }
        bool accepted = false;
        for (const auto& x : pair.accepted) accepted |= x.a == a && x.b == b;
        const matching::LineCandidate* ba = StrongestCandidate(candidates, true, a, setup.options);
        const matching::LineCandidate* bb = StrongestCandidate(candidates, false, b, setup.options);
        std::printf(
            "overlap %.2f, plane angle %.1f deg, support %d views (%.2f), LBD %d, strength %.3f; best of the first: "
            "seg %u (line %d, %.3f), of the second: seg %u (line %d, %.3f)%s\n",
            c->overlap, c->plane_angle_deg, c->support_views, c->score, c->descriptor_distance,
            matching::MatchStrength(*c, setup.options), views[w].segments[ba->b].segment_id, label_in(w, ba->b),
            matching::MatchStrength(*ba, setup.options), views[v].segments[bb->a].segment_id, label_in(v, bb->a),
            matching::MatchStrength(*bb, setup.options), accepted ? "; accepted" : "");
      }
    }
  }
}

}  // namespace line_bench
}  // namespace plucker
