// Line mapping benchmarks that are one measured run each (too slow, or not timings, for Google
// Benchmark):
//
//   plucker_line_bench house [--data DIR] [--threads N] [--cameras vgg|colmap|both] [--colmap-model DIR]
//                            [--no-colmap] [--work DIR] [--purity-outlier-px PX] [--purity-min-pull-px PX]
//                            [--list-impure] [--list-missing] [--trace-row ROW] [--polarity]
//                            [--min-plane-angle DEG] [--set NAME=VALUE]...
//     VGG's model house (DIR defaults to ../shared/data/vgg/model_house): map-lines end to end on its 10
//     images (detect, match, triangulate, refine, drop, retriangulate), stage times and the scores
//     against VGG's own line tracks (issue 11: track precision, pairwise precision and recall, reference
//     lines recovered, line reprojection RMS; issue 20: pure tracks, lines that are the majority of a
//     pure track), with two camera sets: VGG's own, and the COLMAP model the tutorial builds (Debian's
//     COLMAP 3.8: SIFT with one SIMPLE_RADIAL camera, exhaustive matching, mapper, on the CPU,
//     QT_QPA_PLATFORM=offscreen, in --work), judged alike with VGG's cameras (segment_transfer.h). The
//     times of COLMAP's extraction and matching in the same run give the ratio of the two times.
//     --colmap-model DIR uses a model built before; with --no-colmap COLMAP is not run at all.
//     --purity-outlier-px and --purity-min-pull-px set the leave-one-view-out test of the purified runs
//     (line_matching_options.h; the defaults otherwise). --polarity matches only segments of one
//     orientation (LineMatchingOptions::use_polarity). --list-impure lists the impure tracks member by
//     member, --list-missing the reference lines that no pure track recovers and where their segments went,
//     --trace-row ROW how matching treated one VGG row's segments. --set NAME=VALUE sets any field of
//     LineMatchingOptions by name (repeatable), for sweeps.
//   plucker_line_bench ablation [--data DIR] [--threads N]
//     Every rule of line matching switched off in turn (docs/line_matching.md): the same scores on the
//     house (one detection, the map rebuilt per row) and on a simulated scene (detector-like segments
//     with clutter, fragments and parallel twins, scored against the simulation's truth); markdown.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "plucker/evaluation/segment_transfer.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/matching/epipolar_candidates.h"
#include "plucker/matching/image_pair_matching.h"
#include "plucker/matching/line_matching_option_fields.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/matching/matching_view.h"
#include "plucker/matching/third_view_support.h"
#include "plucker/matching/track_geometry.h"
#include "plucker/model/model_views.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/simulation/simulated_detections.h"
#include "plucker/steps/map_lines.h"
#include "plucker/vgg/vgg_dataset.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string Flag(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (name == argv[i]) return argv[i + 1];
  }
  return fallback;
}
bool Has(int argc, char** argv, const std::string& name) {
  for (int i = 2; i < argc; ++i) {
    if (name == argv[i]) return true;
  }
  return false;
}

struct House {
  vgg::VggImport imported;
  colmap::Reconstruction model;  // cameras, images, points: what COLMAP gives
  std::string images;
};

bool LoadHouse(const std::string& dir, House* house) {
  std::string error;
  const auto dataset = vgg::ReadVggDataset(dir, &error);
  if (!dataset || !vgg::ImportVgg(*dataset, &house->imported, &error)) {
    std::cerr << "plucker_line_bench: " << dir << ": " << error << "\n";
    return false;
  }
  house->model = house->imported.input;
  house->model.segments2D.clear();
  house->model.lines3D.clear();
  house->images = dir + "/images";
  return true;
}

evaluation::TrackScore ScoreOnHouse(const House& house, const colmap::Reconstruction& map,
                                    const colmap::LineMatches& matches) {
  const evaluation::SegmentLabels labels =
      evaluation::LabelSegmentsOnReference(house.imported.input, house.imported.reference.lines3D, map);
  return evaluation::ScoreLineTracks(map, labels, &matches);
}

// One map-lines run on the house with the given cameras (`model`: cameras, poses, points) and its
// scores, judged with VGG's cameras (segment_transfer.h) so that both camera sets face the same judge.
struct HouseRun {
  colmap::Reconstruction map;     // the estimate, with its own cameras
  colmap::Reconstruction judged;  // its segments in VGG's images (segment_transfer.h)
  evaluation::SegmentLabels labels;
  steps::MapLinesReport report;
  evaluation::TrackScore score;
  colmap::LineDescriptors descriptors;  // the detector's, for --trace-row
  steps::MapLinesOptions options;       // as run, for --trace-row
  double seconds = 0.0;
};

// `maps` are the model's image maps: VGG's cameras need them, and then the segments come out in VGG's
// model pixels already; COLMAP's pixels are the images' (no maps), and its segments are taken to VGG's
// model pixels by VGG's maps. `purify` false: the purification pass off (line_track_purification.h), the
// matcher as it was before issue 20. `options`: map-lines' (threads, the gates), as the command line set them.
bool RunHouse(const House& house, const colmap::Reconstruction& model, const colmap::ImageMaps& maps, bool vgg_cameras,
              steps::MapLinesOptions options, HouseRun* run, bool purify = true) {
  if (!purify) {
    options.map.matching.purity_outlier_px = 0.0;
    options.map.matching.purity_separation_px = 0.0;
  }
  colmap::Reconstruction& map = run->map;
  map = model;
  const Clock::time_point start = Clock::now();
  run->options = options;
  const Status status = steps::MapLines(&map, house.images, maps, options, &run->descriptors, &run->report);
  run->seconds = Seconds(start);
  if (!status.ok()) {
    std::cerr << "plucker_line_bench: " << status.message() << "\n";
    return false;
  }
  colmap::Reconstruction& judged = run->judged;
  colmap::LineMatches matches;
  const Status transferred = evaluation::TransferTracksByImageName(
      house.imported.input, vgg_cameras ? colmap::ImageMaps() : house.imported.image_maps, map,
      &run->report.map.matching.matches, &judged, &matches);
  if (!transferred.ok()) {
    std::cerr << "plucker_line_bench: " << transferred.message() << "\n";
    return false;
  }
  run->labels = evaluation::LabelSegmentsOnReference(house.imported.input, house.imported.reference.lines3D, judged);
  run->score = evaluation::ScoreLineTracks(judged, run->labels, &matches);
  return true;
}

// Distance (pinhole pixels, both endpoints, the larger) of a segment of `model` from `line`'s image.
double SegmentLineDistance(const colmap::Reconstruction& model, const colmap::LineSegment2D& s,
                           const PluckerLine& line) {
  const colmap::Image& image = model.images.at(s.image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const Eigen::Vector3d l = ProjectLine(model::PinholeProjection(camera, image), line);
  return std::max(std::abs(l.dot(model::ToPinholeImage(camera, s.p1).homogeneous())),
                  std::abs(l.dot(model::ToPinholeImage(camera, s.p2).homogeneous())));
}

// The judge's rules (line_track_scoring.h), for the listings: a segment's label (-1: none), a track's
// majority label (ties: the smaller; -1 when no member is labelled), and a member's distance (px) from
// a label's VGG line; a member is correct with the label or within kCorrectPx of that line.
constexpr double kCorrectPx = 3.0;

int LabelOf(const HouseRun& run, const colmap::LineSegment2D& s) {
  const auto found = run.labels.label.find({s.image_id, s.segment_id});
  return found == run.labels.label.end() ? -1 : found->second;
}

int MajorityLabel(const HouseRun& run, const std::vector<const colmap::LineSegment2D*>& judged_members) {
  std::map<int, int> votes;
  for (const auto* s : judged_members) {
    if (LabelOf(run, *s) >= 0) ++votes[LabelOf(run, *s)];
  }
  int majority = -1;
  for (const auto& [label, count] : votes) {
    if (majority < 0 || count > votes[majority]) majority = label;
  }
  return majority;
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
  for (const auto& [id, members] : tracks) {
    std::vector<const colmap::LineSegment2D*> judged_members;
    for (const auto& m : members) judged_members.push_back(&m.second);
    const int majority = MajorityLabel(run, judged_members);
    if (majority < 0) continue;
    const auto line = run.map.lines3D.find(id);
    std::vector<matching::TrackNode> nodes;
    for (const auto& m : members) nodes.push_back(node_of(m.first));
    std::sort(nodes.begin(), nodes.end());
    // The track's orientation (the members' vote, track_geometry.h), to mark members against it.
    Eigen::Vector3d X1, X2;
    PluckerLine all;
    const bool oriented =
        matching::TriangulateTrackLine(views, nodes, &all) && matching::TrackExtent(views, nodes, all, &X1, &X2);
    if (oriented) matching::OrientTrackExtent(views, nodes, &X1, &X2);
    std::string rows;
    bool pure = true;
    const std::set<colmap::image_t> annotated = AnnotatedImages(house, run.labels, majority);
    for (const auto& [own, s] : members) {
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
      const bool against = oriented && view.Depth(X1) > 0.0 && view.Depth(X2) > 0.0 &&
                           !matching::ProjectsAlongSegment(view, view.segments[node.segment], X1, X2);
      const bool correct = LabelOf(run, s) == majority || to_label <= kCorrectPx;
      pure &= correct;
      ++(correct ? correct_members : wrong_members);
      if (against) ++(correct ? correct_against : wrong_against);
      const bool unannotated = annotated.count(s.image_id) == 0;
      if (!correct && unannotated) ++wrong_unannotated;
      if (!correct && LabelOf(run, s) >= 0) ++wrong_labelled;
      if (LabelOf(run, s) == majority) labelled_distances.push_back(to_label);
      char row[320];
      std::snprintf(
          row, sizeof(row),
          "  %s%s %s segment %u: label %d, %.2f px from line %d%s, %.2f px from its own, %.2f px from the others'\n",
          correct ? "  " : "!!", against ? "-" : " ", run.judged.images.at(s.image_id).name.c_str(), s.segment_id,
          LabelOf(run, s), to_label, majority, unannotated ? " (not annotated in this view)" : "", to_own, loo);
      rows += row;
    }
    if (!pure)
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
  // How far VGG's own projection is from segments VGG's annotation puts on the line: the judge's own error.
  std::sort(labelled_distances.begin(), labelled_distances.end());
  const size_t n = labelled_distances.size();
  if (n > 0) {
    const long over =
        std::count_if(labelled_distances.begin(), labelled_distances.end(), [](double d) { return d > kCorrectPx; });
    std::printf(
        "members carrying their track's label, px from that VGG line's projection: median %.2f, 90th percentile "
        "%.2f, max %.2f; %ld of %zu beyond 3 px\n",
        labelled_distances[n / 2], labelled_distances[(9 * n) / 10], labelled_distances[n - 1], over, n);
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
    f.majority = MajorityLabel(run, members);
    if (f.majority < 0) continue;
    for (const auto* s : members)
      f.pure &= LabelOf(run, *s) == f.majority || DistanceFromLabel(run, *s, f.majority) <= kCorrectPx;
  }
  // Per label: its labelled segments by image.
  std::map<int, std::map<colmap::image_t, std::vector<const colmap::LineSegment2D*>>> by_label;
  for (const auto& [key, label] : run.labels.label)
    by_label[label][key.first].push_back(&run.judged.segments2D.at(key));
  for (const auto& [label, images] : by_label) {
    if (images.size() < 3) continue;
    bool pure_majority = false;
    for (const auto& [id, f] : facts) pure_majority |= f.majority == label && f.pure && f.images.size() >= 3;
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
    auto best_of = [&](bool by_a, int k) {
      const matching::LineCandidate* best = nullptr;
      for (const auto& c : candidates) {
        if ((by_a ? c.a : c.b) != k) continue;
        if (!best || matching::MatchStrength(c, setup.options) > matching::MatchStrength(*best, setup.options))
          best = &c;
      }
      return best;
    };
    for (const int a : in_v) {
      for (const int b : in_w) {
        std::printf("  %s seg %u - %s seg %u: ", run.map.images.at(views[v].image_id).name.c_str(),
                    views[v].segments[a].segment_id, run.map.images.at(views[w].image_id).name.c_str(),
                    views[w].segments[b].segment_id);
        const matching::LineCandidate* c = nullptr;
        for (const auto& x : candidates) c = x.a == a && x.b == b ? &x : c;
        if (!c) {
          // The first rule whose removal (the earlier ones removed too) makes them a candidate.
          matching::LineMatchingOptions relaxed = setup.options;
          const char* reason = "none of the rules (overlap, plane angle, depth)";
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
            bool found = false;
            for (const auto& x : matching::FindEpipolarCandidates(views[v], views[w], relaxed, &ignored))
              found |= x.a == a && x.b == b;
            if (found) {
              reason = name;
              break;
            }
          }
          std::printf("not a candidate (%s)\n", reason);
          continue;
        }
        bool accepted = false;
        for (const auto& x : pair.accepted) accepted |= x.a == a && x.b == b;
        const matching::LineCandidate* ba = best_of(true, a);
        const matching::LineCandidate* bb = best_of(false, b);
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

// The command with its wall time; -1 if it failed.
double Timed(const std::string& command) {
  const Clock::time_point start = Clock::now();
  const int status = std::system(command.c_str());
  return status == 0 ? Seconds(start) : -1.0;
}

// The tutorial's COLMAP model of the images (docs/tutorial.md, section 1) in `work`, with the times of
// feature extraction and matching; the mapper's sub-model 0. False (and a message) when COLMAP fails.
bool BuildColmapModel(const std::string& images, const fs::path& work, int threads, double* extract, double* match,
                      std::string* sparse) {
  fs::remove_all(work);
  fs::create_directories(work / "sparse");
  const std::string db = (work / "database.db").string();
  const std::string quiet = " >> " + (work / "colmap.log").string() + " 2>&1";
  const std::string env = "QT_QPA_PLATFORM=offscreen colmap ";
  const std::string t = std::to_string(threads);
  *extract = Timed(env + "feature_extractor --database_path " + db + " --image_path " + images +
                   " --ImageReader.single_camera 1 --ImageReader.camera_model SIMPLE_RADIAL --SiftExtraction.use_gpu 0"
                   " --SiftExtraction.num_threads " +
                   t + quiet);
  *match = *extract < 0 ? -1.0
                        : Timed(env + "exhaustive_matcher --database_path " + db +
                                " --SiftMatching.use_gpu 0 --SiftMatching.num_threads " + t + quiet);
  const double mapped =
      *match < 0 ? -1.0
                 : Timed(env + "mapper --database_path " + db + " --image_path " + images + " --output_path " +
                         (work / "sparse").string() + " --Mapper.num_threads " + t + quiet);
  *sparse = (work / "sparse" / "0").string();
  if (mapped < 0 || !fs::exists(*sparse)) {
    std::cerr << "plucker_line_bench: colmap failed (see " << (work / "colmap.log").string() << ")\n";
    return false;
  }
  return true;
}

void PrintRunRow(const char* cameras, const HouseRun& run) {
  const evaluation::TrackScore& s = run.score;
  std::printf("| %s | %d / %d = %.3f | %d / %d | %.3f | %.3f | %.3f | %d / %d | %d | %.3f px | %.2f s |\n", cameras,
              s.pure_tracks, s.judged_tracks, s.PureFraction(), s.pure_recovered, s.labels, s.TrackPrecision(),
              s.PairPrecision(), s.PairRecall(), s.recovered, s.labels, run.report.map.lines, run.report.map.rms_px,
              run.seconds);
}

// --set NAME=VALUE: one field of LineMatchingOptions by its name (line_matching_option_fields.h), for
// sweeps; a flag takes 0 or 1. False (and a message) for an unknown name or a value that is not a number.
bool SetMatchingOption(const std::string& assignment, matching::LineMatchingOptions* options) {
  const size_t equals = assignment.find('=');
  const std::string name = assignment.substr(0, equals);
  char* end = nullptr;
  const double value = equals == std::string::npos ? 0.0 : std::strtod(assignment.c_str() + equals + 1, &end);
  bool found = false;
  if (end && *end == '\0' && end != assignment.c_str() + equals + 1) {
    matching::ForEachLineMatchingOption(*options, [&](const char* field_name, auto& field) {
      if (name != field_name) return;
      field = static_cast<std::remove_reference_t<decltype(field)>>(value);
      found = true;
    });
  }
  if (!found) std::cerr << "plucker_line_bench: --set " << assignment << ": not NAME=NUMBER of a matching option\n";
  return found;
}

int HouseBench(int argc, char** argv) {
  const std::string dir = Flag(argc, argv, "--data", std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house");
  const int threads = std::atoi(Flag(argc, argv, "--threads", "2").c_str());
  steps::MapLinesOptions options;
  options.map.num_threads = threads;
  options.detection.num_threads = threads;
  const std::string gate = Flag(argc, argv, "--purity-outlier-px", "");
  if (!gate.empty()) options.map.matching.purity_outlier_px = std::atof(gate.c_str());
  const std::string pull = Flag(argc, argv, "--purity-min-pull-px", "");
  if (!pull.empty()) options.map.matching.purity_min_pull_px = std::atof(pull.c_str());
  if (Has(argc, argv, "--polarity")) options.map.matching.use_polarity = true;
  const std::string plane_angle = Flag(argc, argv, "--min-plane-angle", "");
  if (!plane_angle.empty()) options.map.matching.min_plane_angle_deg = std::atof(plane_angle.c_str());
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--set" && !SetMatchingOption(argv[i + 1], &options.map.matching)) return 2;
  }
  std::printf(
      "min_plane_angle_deg %.2f, use_polarity %d, purity_outlier_px %.2f, purity_min_pull_px %.2f, "
      "purity_separation_px %.2f\n",
      options.map.matching.min_plane_angle_deg, options.map.matching.use_polarity ? 1 : 0,
      options.map.matching.purity_outlier_px, options.map.matching.purity_min_pull_px,
      options.map.matching.purity_separation_px);
  const std::string cameras = Flag(argc, argv, "--cameras", "both");
  if (cameras != "vgg" && cameras != "colmap" && cameras != "both") {
    std::cerr << "plucker_line_bench: --cameras must be vgg, colmap or both (not " << cameras << ")\n";
    return 2;
  }
  House house;
  if (!LoadHouse(dir, &house)) return 1;
  const bool has_colmap = std::system("command -v colmap > /dev/null 2>&1") == 0;
  const fs::path work = Flag(argc, argv, "--work", (fs::temp_directory_path() / "plucker_line_bench_colmap").string());

  HouseRun vgg_run, colmap_run, vgg_before, colmap_before;
  bool ran_vgg = false, ran_colmap = false;
  if (cameras != "colmap") {
    if (!RunHouse(house, house.model, house.imported.image_maps, true, options, &vgg_run) ||
        !RunHouse(house, house.model, house.imported.image_maps, true, options, &vgg_before, false)) {
      return 1;
    }
    ran_vgg = true;
    std::cout << "VGG's cameras:\n" << vgg_run.report.Summary();
    std::printf("scores against VGG's tracks: %s\n", vgg_run.score.Summary().c_str());
    if (Has(argc, argv, "--list-impure")) ListImpureTracks(house, vgg_run);
    if (Has(argc, argv, "--list-missing")) ListMissingLines(house, vgg_run);
    if (!Flag(argc, argv, "--trace-row", "").empty())
      TraceRow(house, vgg_run, std::stoull(Flag(argc, argv, "--trace-row", "")));
    std::printf("\n| map-lines on the house, VGG's cameras (%d threads) | seconds |\n|---|---|\n", threads);
    std::printf("| detection (edlines, %zu segments) | %.3f |\n", vgg_run.report.detection.segments,
                vgg_run.report.seconds_detection);
    std::printf("| matching (%d image pairs) | %.3f |\n", vgg_run.report.map.matching.image_pairs,
                vgg_run.report.map.seconds_matching);
    std::printf("| triangulation (ml, twice) | %.3f |\n", vgg_run.report.map.seconds_triangulation);
    std::printf("| refinement (Cauchy, twice) | %.3f |\n", vgg_run.report.map.seconds_refinement);
    std::printf("| **total** | **%.3f** |\n\n", vgg_run.seconds);
  }
  // COLMAP runs (for its model and its times) unless --no-colmap; --colmap-model names a model built
  // before (the fast loop while tuning: no COLMAP run, no time comparison).
  double extract = -1.0, match = -1.0;
  std::string sparse = Flag(argc, argv, "--colmap-model", "");
  if (!Has(argc, argv, "--no-colmap")) {
    if (!has_colmap) {
      std::cout << "\ncolmap is not on PATH: no COLMAP model and no time comparison\n";
    } else {
      std::string built;
      if (!BuildColmapModel(house.images, work, threads, &extract, &match, &built)) return 1;
      if (sparse.empty()) sparse = built;
    }
  }
  if (cameras != "vgg" && sparse.empty()) {
    std::cout << "\nno COLMAP model (give --colmap-model DIR, or let the benchmark run colmap): VGG's cameras only\n";
  } else if (cameras != "vgg") {
    colmap::Reconstruction model;
    if (const Status read = colmap::ReadModel(sparse, &model); !read.ok()) {
      std::cerr << "plucker_line_bench: " << read.message() << "\n";
      return 1;
    }
    model.segments2D.clear();
    model.lines3D.clear();
    if (!RunHouse(house, model, {}, false, options, &colmap_run) ||
        !RunHouse(house, model, {}, false, options, &colmap_before, false)) {
      return 1;
    }
    ran_colmap = true;
    std::cout << "\nCOLMAP's cameras (" << sparse << "):\n" << colmap_run.report.Summary();
    std::printf("scores against VGG's tracks: %s\n\n", colmap_run.score.Summary().c_str());
    if (Has(argc, argv, "--list-impure")) ListImpureTracks(house, colmap_run);
    if (Has(argc, argv, "--list-missing")) ListMissingLines(house, colmap_run);
    if (!Flag(argc, argv, "--trace-row", "").empty())
      TraceRow(house, colmap_run, std::stoull(Flag(argc, argv, "--trace-row", "")));
  }
  std::printf(
      "| cameras | pure tracks | lines as the majority of a pure track | track precision | pairwise precision | "
      "pairwise recall | lines recovered | lines in the map | line RMS | map-lines |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  if (ran_vgg) PrintRunRow("VGG's, without purification", vgg_before);
  if (ran_vgg) PrintRunRow("VGG's", vgg_run);
  if (ran_colmap) PrintRunRow("COLMAP's, without purification", colmap_before);
  if (ran_colmap) PrintRunRow("COLMAP's", colmap_run);
  if (extract < 0 || match < 0) return 0;
  const double plucker_seconds = ran_colmap ? colmap_run.seconds : vgg_run.seconds;
  std::printf("\n| same run | seconds |\n|---|---|\n");
  std::printf(
      "| colmap feature_extractor (CPU SIFT, %d threads) | %.2f |\n| colmap exhaustive_matcher (CPU) | %.2f |\n",
      threads, extract, match);
  std::printf("| COLMAP total | %.2f |\n| plucker map-lines (%s cameras) | %.2f |\n", extract + match,
              ran_colmap ? "COLMAP's" : "VGG's", plucker_seconds);
  std::printf("| **map-lines / COLMAP** | **%.3f** (target <= 0.1) |\n", plucker_seconds / (extract + match));
  return 0;
}

// ---- Ablation ---------------------------------------------------------------------------------------

struct Rule {
  const char* name;
  std::function<void(steps::LineMapOptions*)> off;
};

std::vector<Rule> Rules() {
  using O = steps::LineMapOptions;
  return {
      {"(all rules)", [](O*) {}},
      {"epipolar overlap", [](O* o) { o->matching.min_overlap = 0.0; }},
      {"plane angle", [](O* o) { o->matching.min_plane_angle_deg = 0.0; }},
      {"depth (in front)", [](O* o) { o->matching.require_positive_depth = false; }},
      {"depth range of the points", [](O* o) { o->matching.depth_range_factor = 0.0; }},
      {"polarity (segment orientation) on, which is off by default", [](O* o) { o->matching.use_polarity = true; }},
      {"third-view support",
       [](O* o) {
         o->matching.use_third_view = false;
         o->matching.min_support_views = 0;
       }},
      {"mutual best", [](O* o) { o->matching.mutual_best = false; }},
      {"uniqueness margin", [](O* o) { o->matching.uniqueness_margin = 0.0; }},
      {"LBD (limit and weight)",
       [](O* o) {
         o->matching.max_descriptor_distance = -1;
         o->matching.descriptor_scale = 0.0;
       }},
      {"overlap weight in the ranking", [](O* o) { o->matching.weight_by_overlap = false; }},
      {"same-image collinearity", [](O* o) { o->matching.check_same_image_collinear = false; }},
      {"track reprojection check", [](O* o) { o->matching.max_track_reprojection_px = 0.0; }},
      {"duplicate-track merging", [](O* o) { o->matching.merge_duplicate_tracks = false; }},
      {"ambiguous-segment removal", [](O* o) { o->matching.remove_ambiguous_segments = false; }},
      {"track completion", [](O* o) { o->matching.complete_tracks = false; }},
      {"outlier drop after refinement", [](O* o) { o->max_segment_error_px = 1e9; }},
      {"purification: leave one view out", [](O* o) { o->matching.purity_outlier_px = 0.0; }},
      {"purification: leave one view out without the pull condition",
       [](O* o) { o->matching.purity_min_pull_px = -1.0; }},
      {"purification: parallel neighbours", [](O* o) { o->matching.purity_separation_px = 0.0; }},
      {"gates from the model's accuracy", [](O* o) { o->matching.adapt_to_model_accuracy = false; }},
  };
}

void PrintHeader(const char* title) {
  std::printf(
      "\n%s\n\n| rule off | candidates | tracks | judged | track precision | pairwise precision | "
      "pairwise recall | lines recovered | line RMS | matching s |\n|---|---|---|---|---|---|---|---|---|---|\n",
      title);
}

void PrintRow(const char* rule, const evaluation::TrackScore& s, const steps::LineMapReport& r) {
  std::printf("| %s | %lld | %d | %d | %.3f | %.3f | %.3f | %d / %d | %.3f px | %.2f |\n", rule,
              r.matching.candidates.candidates, s.tracks, s.judged_tracks, s.TrackPrecision(), s.PairPrecision(),
              s.PairRecall(), s.recovered, s.labels, r.rms_px, r.seconds_matching);
}

int Ablation(int argc, char** argv) {
  const std::string dir = Flag(argc, argv, "--data", std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house");
  const int threads = std::atoi(Flag(argc, argv, "--threads", "2").c_str());
  House house;
  if (fs::exists(dir) && LoadHouse(dir, &house)) {
    opencv::LineDetectionOptions detection;
    detection.num_threads = threads;
    opencv::ModelLines lines;
    opencv::LineDetectionReport detected;
    const Status status =
        opencv::DetectModelLines(house.model, house.images, house.imported.image_maps, detection, &lines, &detected);
    if (!status.ok()) {
      std::cerr << "plucker_line_bench: " << status.message() << "\n";
      return 1;
    }
    PrintHeader("VGG model house (edlines, LBD; lines recovered of VGG's 26 reference lines)");
    for (const Rule& rule : Rules()) {
      steps::LineMapOptions options;
      options.num_threads = threads;
      rule.off(&options);
      colmap::Reconstruction map = house.model;
      map.segments2D = lines.segments2D;
      steps::LineMapReport report;
      if (const Status mapped = steps::BuildLineMap(&map, &lines.descriptors, options, &report); !mapped.ok()) {
        std::printf("| %s | failed: %s |\n", rule.name, mapped.message().c_str());
        continue;
      }
      PrintRow(rule.name, ScoreOnHouse(house, map, report.matching.matches), report);
    }
  } else {
    std::cout << "VGG model house not found at " << dir << ": house rows skipped\n";
  }

  simulation::SimulationOptions scene;
  scene.scene = "planes";
  scene.views = 10;
  scene.lines = 150;
  scene.points = 400;
  scene.noise_px = 0.0;
  colmap::Reconstruction truth;
  std::string error;
  simulation::SimulatedDetections sim;
  if (!simulation::SimulateScene(scene, &truth, &error) ||
      !simulation::SimulateLineDetections(truth, simulation::DetectionSimulationOptions(), &sim, &error)) {
    std::cerr << "plucker_line_bench: " << error << "\n";
    return 1;
  }
  const evaluation::SegmentLabels labels = evaluation::LabelsFromTruth(sim.truth, sim.lines);
  PrintHeader(
      "Simulated planes scene (10 views, 150 lines + 10 % parallel twins 4 px away, 0.5 px noise, misses, "
      "fragments, 40 clutter segments per image; no descriptors)");
  for (const Rule& rule : Rules()) {
    steps::LineMapOptions options;
    options.num_threads = threads;
    rule.off(&options);
    colmap::Reconstruction map = sim.model;
    steps::LineMapReport report;
    if (const Status mapped = steps::BuildLineMap(&map, nullptr, options, &report); !mapped.ok()) {
      std::printf("| %s | failed: %s |\n", rule.name, mapped.message().c_str());
      continue;
    }
    PrintRow(rule.name, evaluation::ScoreLineTracks(map, labels, &report.matching.matches), report);
  }
  return 0;
}

}  // namespace
}  // namespace plucker

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "house") return plucker::HouseBench(argc, argv);
  if (mode == "ablation") return plucker::Ablation(argc, argv);
  std::cerr
      << "usage: plucker_line_bench house [--data DIR] [--threads N] [--cameras vgg|colmap|both]\n"
         "                          [--colmap-model DIR] [--no-colmap] [--work DIR] [--purity-outlier-px PX]\n"
         "                          [--purity-min-pull-px PX] [--list-impure] [--list-missing] [--trace-row ROW]\n"
         "                          [--polarity] [--min-plane-angle DEG] [--set NAME=VALUE]...\n"
         "       plucker_line_bench ablation [--data DIR] [--threads N]\n";
  return 2;
}
