// Line mapping benchmarks that are one measured run each (too slow, or not timings, for Google
// Benchmark):
//
//   plucker_line_bench house [--data DIR] [--threads N] [--cameras vgg|colmap|both] [--colmap-model DIR]
//                            [--no-colmap] [--work DIR] [--purity-outlier-px PX] [--purity-min-pull-px PX]
//                            [--list-impure] [--list-missing] [--trace-row ROW] [--polarity] [--subpixel]
//                            [--min-plane-angle DEG] [--set NAME=VALUE]... [--judge MODEL]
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
//     orientation (LineMatchingOptions::use_polarity); --subpixel refines the detected segments to
//     sub-pixel (LineDetectionOptions::subpixel). --list-impure lists the impure tracks member by
//     member, --list-missing the reference lines that no pure track recovers and where their segments went,
//     --trace-row ROW how matching treated one VGG row's segments. --set NAME=VALUE sets any field of
//     LineMatchingOptions by name (repeatable), for sweeps. --judge MODEL scores the runs on COLMAP's
//     cameras a second time, against MODEL's labelled segments and lines (house_run.h, ScoreWithJudge).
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
#include <type_traits>
#include <vector>

#include "house_listings.h"
#include "house_run.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "plucker/matching/line_matching_option_fields.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/simulation/simulated_detections.h"
#include "plucker/steps/map_lines.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker {
namespace {

namespace fs = std::filesystem;
using line_bench::Clock;
using line_bench::House;
using line_bench::HouseRun;
using line_bench::ListImpureTracks;
using line_bench::ListMissingLines;
using line_bench::LoadHouse;
using line_bench::RunHouse;
using line_bench::ScoreOnHouse;
using line_bench::Seconds;
using line_bench::TraceRow;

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

void PrintRunRow(const char* cameras, const HouseRun& run, const evaluation::TrackScore& s) {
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
  if (Has(argc, argv, "--subpixel")) options.detection.subpixel = true;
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
  // --judge DIR: a second judge of the runs on COLMAP's cameras (house_run.h, ScoreWithJudge).
  const std::string judge_dir = Flag(argc, argv, "--judge", "");
  colmap::Reconstruction judge;
  if (!judge_dir.empty()) {
    if (const Status read = colmap::ReadModel(judge_dir, &judge); !read.ok()) {
      std::cerr << "plucker_line_bench: --judge: " << read.message() << "\n";
      return 1;
    }
    if (judge.lines3D.empty()) {
      std::cerr << "plucker_line_bench: --judge " << judge_dir << ": the model has no 3D lines to judge by\n";
      return 1;
    }
  }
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
  if (ran_vgg) PrintRunRow("VGG's, without purification", vgg_before, vgg_before.score);
  if (ran_vgg) PrintRunRow("VGG's", vgg_run, vgg_run.score);
  if (ran_colmap) PrintRunRow("COLMAP's, without purification", colmap_before, colmap_before.score);
  if (ran_colmap) PrintRunRow("COLMAP's", colmap_run, colmap_run.score);
  if (ran_vgg) PrintRunRow("VGG's, judged only where VGG annotates", vgg_run, vgg_run.score_annotated_views);
  if (ran_colmap)
    PrintRunRow("COLMAP's, judged only where VGG annotates", colmap_run, colmap_run.score_annotated_views);
  if (ran_colmap && !judge_dir.empty()) {
    evaluation::TrackScore before, after;
    if (!ScoreWithJudge(judge, colmap_before, &before) || !ScoreWithJudge(judge, colmap_run, &after)) return 1;
    PrintRunRow("COLMAP's, without purification, judged by --judge", colmap_before, before);
    PrintRunRow("COLMAP's, judged by --judge", colmap_run, after);
  }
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
         "                          [--polarity] [--subpixel] [--min-plane-angle DEG] [--set NAME=VALUE]...\n"
         "                          [--judge MODEL]\n"
         "       plucker_line_bench ablation [--data DIR] [--threads N]\n";
  return 2;
}
