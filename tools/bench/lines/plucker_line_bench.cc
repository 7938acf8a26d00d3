// Line mapping benchmarks that are one measured run each (too slow, or not timings, for Google
// Benchmark):
//
//   plucker_line_bench house [--data DIR] [--threads N] [--no-colmap] [--work DIR]
//     VGG's model house (DIR defaults to ../shared/data/vgg/model_house): map-lines end to end on its 10
//     images (detect, match, triangulate, refine, drop, retriangulate), stage times and the scores
//     against VGG's own line tracks (issue 11: track precision, pairwise precision and recall, reference
//     lines recovered, line reprojection RMS); then, in the same run, Debian's COLMAP 3.8 SIFT
//     extraction and exhaustive matching on the same images (CPU: --SiftExtraction.use_gpu 0
//     --SiftMatching.use_gpu 0, QT_QPA_PLATFORM=offscreen), and the ratio of the two times.
//   plucker_line_bench ablation [--data DIR] [--threads N]
//     Every rule of line matching switched off in turn (docs/line_matching.md): the same scores on the
//     house (one detection, the map rebuilt per row) and on a simulated scene (detector-like segments
//     with clutter, fragments and parallel twins, scored against the simulation's truth); markdown.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "plucker/evaluation/line_track_scoring.h"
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

// The command with its wall time; -1 if it failed.
double Timed(const std::string& command) {
  const Clock::time_point start = Clock::now();
  const int status = std::system(command.c_str());
  return status == 0 ? Seconds(start) : -1.0;
}

int HouseBench(int argc, char** argv) {
  const std::string dir = Flag(argc, argv, "--data", std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house");
  const int threads = std::atoi(Flag(argc, argv, "--threads", "2").c_str());
  House house;
  if (!LoadHouse(dir, &house)) return 1;

  steps::MapLinesOptions options;
  options.map.num_threads = threads;
  options.detection.num_threads = threads;
  colmap::Reconstruction map = house.model;
  steps::MapLinesReport report;
  const Clock::time_point start = Clock::now();
  const Status status = steps::MapLines(&map, house.images, house.imported.image_maps, options, nullptr, &report);
  const double plucker_seconds = Seconds(start);
  if (!status.ok()) {
    std::cerr << "plucker_line_bench: " << status.message() << "\n";
    return 1;
  }
  std::cout << report.Summary();
  const evaluation::TrackScore score = ScoreOnHouse(house, map, report.map.matching.matches);
  std::printf("\nscores against VGG's tracks: %s\n", score.Summary().c_str());
  std::printf("\n| map-lines on the house (%d threads) | seconds |\n|---|---|\n", threads);
  std::printf("| detection (%s, %zu segments) | %.3f |\n", options.detection.detector.c_str(),
              report.detection.segments, report.seconds_detection);
  std::printf("| matching (%d image pairs) | %.3f |\n", report.map.matching.image_pairs, report.map.seconds_matching);
  std::printf("| triangulation (ml, twice) | %.3f |\n", report.map.seconds_triangulation);
  std::printf("| refinement (Cauchy, twice) | %.3f |\n", report.map.seconds_refinement);
  std::printf("| **total** | **%.3f** |\n", plucker_seconds);
  std::printf(
      "\n| track precision | pairwise precision | pairwise recall | lines recovered | line RMS "
      "|\n|---|---|---|---|---|\n");
  std::printf("| %.3f | %.3f | %.3f | %d / %d | %.3f px |\n", score.TrackPrecision(), score.PairPrecision(),
              score.PairRecall(), score.recovered, score.labels, report.map.rms_px);

  if (Has(argc, argv, "--no-colmap")) return 0;
  if (std::system("command -v colmap > /dev/null 2>&1") != 0) {
    std::cout << "\ncolmap is not on PATH: no comparison\n";
    return 0;
  }
  const fs::path work = Flag(argc, argv, "--work", (fs::temp_directory_path() / "plucker_line_bench_colmap").string());
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string db = (work / "database.db").string();
  const std::string quiet = " > " + (work / "colmap.log").string() + " 2>&1";
  const double extract = Timed("QT_QPA_PLATFORM=offscreen colmap feature_extractor --database_path " + db +
                               " --image_path " + house.images + " --SiftExtraction.use_gpu 0" + quiet);
  const double match = extract < 0 ? -1.0
                                   : Timed("QT_QPA_PLATFORM=offscreen colmap exhaustive_matcher --database_path " + db +
                                           " --SiftMatching.use_gpu 0" + quiet);
  fs::remove_all(work);
  if (extract < 0 || match < 0) {
    std::cout << "\ncolmap failed (see its log): no comparison\n";
    return 1;
  }
  std::printf("\n| same run | seconds |\n|---|---|\n");
  std::printf("| colmap feature_extractor (CPU SIFT) | %.2f |\n| colmap exhaustive_matcher (CPU) | %.2f |\n", extract,
              match);
  std::printf("| COLMAP total | %.2f |\n| plucker map-lines | %.2f |\n", extract + match, plucker_seconds);
  std::printf("| **map-lines / COLMAP** | **%.3f** (target <= 0.5) |\n", plucker_seconds / (extract + match));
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
  std::cerr << "usage: plucker_line_bench house [--data DIR] [--threads N] [--no-colmap] [--work DIR]\n"
               "       plucker_line_bench ablation [--data DIR] [--threads N]\n";
  return 2;
}
