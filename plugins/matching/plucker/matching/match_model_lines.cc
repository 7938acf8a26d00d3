#include "plucker/matching/match_model_lines.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>

#include "plucker/base/parallel_for.h"
#include "plucker/base/steady_clock.h"
#include "plucker/matching/line_matching_options_check.h"
#include "plucker/matching/model_accuracy.h"

namespace plucker {
namespace matching {

std::string LineMatchingReport::Summary() const {
  char buffer[1024];
  std::string out;
  std::snprintf(buffer, sizeof(buffer),
                "line matching: %d images, %d segments (%d long enough), %d image pairs; neighbours from %s\n", images,
                segments, segments_used, image_pairs, neighbor_source.c_str());
  out += buffer;
  std::snprintf(buffer, sizeof(buffer),
                "  candidates: %lld segment pairs tested, %lld rejected by epipolar overlap, %lld by plane angle, "
                "%lld by depth, %lld by polarity; %lld candidates\n",
                candidates.tested, candidates.rejected_overlap, candidates.rejected_plane_angle,
                candidates.rejected_depth, candidates.rejected_polarity, candidates.candidates);
  out += buffer;
  std::snprintf(buffer, sizeof(buffer),
                "  selection: %lld without third-view support, %lld by descriptor, %lld not mutual best, %lld by "
                "uniqueness margin; %lld matches accepted\n",
                selection.rejected_support, selection.rejected_descriptor, selection.rejected_not_mutual,
                selection.rejected_margin, selection.accepted);
  out += buffer;
  std::snprintf(buffer, sizeof(buffer),
                "  tracks: %d merges, %d refused (two segments of one image), %d refused (reprojection); %d tracks "
                "with %d segments, %d too short dropped\n",
                tracks.merges, tracks.refused_same_image, tracks.refused_reprojection, tracks.tracks,
                tracks.segments_in_tracks, tracks.dropped_short);
  out += buffer;
  std::snprintf(buffer, sizeof(buffer),
                "  consolidation: %d duplicate tracks merged, %d ambiguous segments removed, %d free segments added\n",
                consolidation.merged_duplicates, consolidation.ambiguous_removed, consolidation.completed);
  out += buffer;
  std::snprintf(
      buffer, sizeof(buffer),
      "  purity: %d members the rest of their track misses removed (%d moved to another track), %d on a "
      "parallel track's line removed; the cameras fit their points to %.2f px (median), gates scaled by %.2f\n",
      purification.outliers_removed, purification.outliers_moved, purification.ambiguous_removed, median_point_error_px,
      gate_scale);
  out += buffer;
  std::snprintf(buffer, sizeof(buffer), "  time: %.3f s (candidates, verification, selection %.3f s; tracks %.3f s)\n",
                seconds_total, seconds_candidates, seconds_tracks);
  out += buffer;
  return out;
}

bool PrepareLineMatching(const colmap::Reconstruction& model, const colmap::LineDescriptors* descriptors,
                         const LineMatchingOptions& options_in, LineMatchingSetup* setup, LineMatchingReport* report) {
  *report = LineMatchingReport();
  *setup = LineMatchingSetup();
  setup->start_seconds = SteadySeconds();
  if (Status status = CheckLineMatchingOptions(options_in); !status.ok()) {
    report->message = status.message();
    return false;
  }
  std::vector<MatchingView>& views = setup->views;
  if (!BuildMatchingViews(model, descriptors, options_in, &views, &report->message)) return false;
  report->images = static_cast<int>(views.size());
  report->segments = static_cast<int>(model.segments2D.size());
  for (const MatchingView& view : views) report->segments_used += static_cast<int>(view.segments.size());
  // From here on every stage uses the gates of this model's accuracy: the pairs' (wherever they run)
  // through setup->options, and the tracks'.
  const ModelAccuracy accuracy = MeasureModelAccuracy(views, options_in);
  report->median_point_error_px = accuracy.point_error_px;
  report->gate_scale = accuracy.gate_scale;
  setup->options = ScaleGates(options_in, accuracy.gate_scale);
  const LineMatchingOptions& options = setup->options;
  if (!model.lines3D.empty() || std::any_of(model.segments2D.begin(), model.segments2D.end(),
                                            [](const auto& s) { return s.second.HasLine3D(); })) {
    report->warnings.push_back("the input's line tracks (LINE3D_IDs, lines3D) are replaced by the matched ones");
  }

  setup->neighbors = FindNeighborViews(model, views, options);
  const NeighborViews& neighbors = setup->neighbors;
  report->neighbor_source = neighbors.source;
  report->neighbors_from_points = neighbors.from_points;
  report->image_pairs = static_cast<int>(neighbors.pairs.size());
  if (!neighbors.from_points) report->warnings.push_back(neighbors.source);
  return true;
}

void FinishLineMatching(const LineMatchingSetup& setup, const std::vector<PairMatches>& results,
                        colmap::Reconstruction* model, LineMatchingReport* report) {
  const LineMatchingOptions& options = setup.options;
  const std::vector<MatchingView>& views = setup.views;
  const NeighborViews& neighbors = setup.neighbors;
  const int num_pairs = static_cast<int>(neighbors.pairs.size());
  std::vector<PairwiseLineMatch> pairwise;
  for (int p = 0; p < num_pairs; ++p) {
    report->candidates.Add(results[p].candidates);
    report->selection.Add(results[p].selection);
    for (const LineCandidate& c : results[p].accepted) {
      pairwise.push_back({neighbors.pairs[p].first, c.a, neighbors.pairs[p].second, c.b, MatchStrength(c, options)});
    }
  }
  report->seconds_candidates = SteadySeconds() - setup.start_seconds;
  // What users of line mappers ask most when little comes out: say which rule took the candidates.
  const CandidateStats& counts = report->candidates;
  const long long passed_overlap = counts.tested - counts.rejected_overlap;
  if (passed_overlap > 0 && counts.rejected_plane_angle > passed_overlap / 2) {
    report->warnings.push_back(
        "most segment pairs with overlapping epipolar bands were rejected by the plane angle (" +
        std::to_string(counts.rejected_plane_angle) + " of " + std::to_string(passed_overlap) +
        "): the cameras move along the lines (forward motion, or lines parallel to the baseline), which "
        "leaves their depth undetermined; images with wider baselines or --min-plane-angle lower would help");
  }
  if (passed_overlap > 0 && counts.rejected_depth > passed_overlap / 2) {
    report->warnings.push_back("most segment pairs were rejected by depth (" + std::to_string(counts.rejected_depth) +
                               " of " + std::to_string(passed_overlap) +
                               "): their 3D lines fall behind a camera or outside the depth range of the model's "
                               "points; check that the poses are cam_from_world (COLMAP's convention)");
  }

  const double tracks_start = SteadySeconds();
  std::vector<std::vector<TrackNode>> tracks = BuildLineTracks(views, pairwise, options, &report->tracks);
  ConsolidateLineTracks(views, neighbors, options, &tracks, &report->consolidation);
  PurifyLineTracks(views, neighbors, options, &tracks, &report->purification);
  const std::vector<std::vector<int>> track = NumberTracks(views, tracks, options, &report->tracks);
  report->seconds_tracks = SteadySeconds() - tracks_start;

  // Write the tracks: LINE3D_ID = track number + 1 (ids start at 1, as COLMAP's point ids do).
  model->lines3D.clear();
  for (auto& [key, segment] : model->segments2D) segment.line3D_id = colmap::kInvalidLine3DId;
  auto line3D_of = [&](int v, int s) {
    return track[v][s] < 0 ? colmap::kInvalidLine3DId : static_cast<colmap::line3D_t>(track[v][s]) + 1;
  };
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t s = 0; s < views[v].segments.size(); ++s) {
      model->segments2D.at({views[v].image_id, views[v].segments[s].segment_id}).line3D_id =
          line3D_of(static_cast<int>(v), static_cast<int>(s));
    }
  }
  for (int p = 0; p < num_pairs; ++p) {
    const auto [v, w] = neighbors.pairs[p];
    for (const LineCandidate& c : results[p].accepted) {
      colmap::LineMatch match;
      match.image_id1 = views[v].image_id;
      match.segment_id1 = views[v].segments[c.a].segment_id;
      match.image_id2 = views[w].image_id;
      match.segment_id2 = views[w].segments[c.b].segment_id;
      match.score = c.score;
      match.support_views = c.support_views;
      match.overlap = c.overlap;
      match.plane_angle_deg = c.plane_angle_deg;
      match.descriptor_distance = c.descriptor_distance;
      const colmap::line3D_t id = line3D_of(v, c.a);
      if (id != colmap::kInvalidLine3DId && id == line3D_of(w, c.b)) match.line3D_id = id;
      report->matches.push_back(match);
    }
  }
  report->seconds_total = SteadySeconds() - setup.start_seconds;
  report->ok = true;
}

bool MatchModelLines(colmap::Reconstruction* model, const colmap::LineDescriptors* descriptors,
                     const LineMatchingOptions& options, LineMatchingReport* report,
                     const std::function<void(int done, int total)>& progress) {
  LineMatchingSetup setup;
  if (!PrepareLineMatching(*model, descriptors, options, &setup, report)) return false;
  const NeighborViews& neighbors = setup.neighbors;
  const int num_pairs = static_cast<int>(neighbors.pairs.size());
  std::vector<PairMatches> results(num_pairs);
  std::mutex progress_mutex;
  int done = 0;
  ParallelFor(num_pairs, options.num_threads, [&](int p) {
    const auto [v, w] = neighbors.pairs[p];
    results[p] = MatchImagePair(setup.views, v, w, SupportViews(neighbors, v, w, setup.options.max_support_views),
                                setup.options);
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(++done, num_pairs);
    }
  });
  FinishLineMatching(setup, results, model, report);
  return true;
}

}  // namespace matching
}  // namespace plucker
