#pragma once

// Step: the pipeline on a model directory (`plucker run`, `plucker demo`, plucker.run in Python):
//
//   1. read     the model, its image maps, its segments' descriptors, the reference beside it (every
//               input checked before any work)
//   2. map      lines when the model has no line tracks: detected in `images` (MapLines) when given,
//               else matched from its own segments (BuildLineMap)
//   3. triangulate  every point and line track (Triangulate; a map's lines are triangulated already)
//   4. refine   (Refine) unless it would move nothing (NoOpRefinementReason, refinement_policy.h), which is said
//   5. evaluate against <input>/../reference when there is one (by LINE3D_ID, by geometry after a map)
// Nothing is written: RunOutput holds what the caller writes as one unit (WriteModel in model_io.h).
//
// Stages (StageProgress): those of MapLines or BuildLineMap, Triangulate and Refine.

#include <optional>
#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/steps/line_map.h"
#ifdef PLUCKER_HAVE_OPENCV
#include "plucker/steps/map_lines.h"
#endif
#include "plucker/steps/refine.h"
#include "plucker/steps/stage_progress.h"
#include "plucker/steps/triangulate.h"

namespace plucker {
namespace steps {

struct RunOptions {
  TriangulateOptions triangulate;
  bool refine = true;
  BundleAdjustmentOptions refinement = DefaultRefineOptions();
  // Two passes with observation filtering between them (RefineWithFiltering); one pass when unset.
  std::optional<model::ObservationFilterOptions> filter;
  // A model without line tracks gets a line map first: detected in `images` when given, else matched
  // from its own segments. `map.line_method` is set from triangulate.line_method. A build without
  // OpenCV cannot detect: `images` is then an error.
  std::string images;
#ifdef PLUCKER_HAVE_OPENCV
  opencv::LineDetectionOptions detection;
#endif
  LineMapOptions map;
  // Segments detected in `images` are oriented by their edge's contrast, so the map matches only
  // segments of one orientation (map.matching.use_polarity turned on for them). On here and off in
  // map-lines because each command is judged by what it gives: over six COLMAP draws of castle-P30 it
  // makes the cameras of `run --images` 4 % better in the centres and better or equal in the rotations
  // on every draw, Herz-Jesus within ±1 %; the map it gives has 2–8 % more lines and fewer pure tracks by
  // the house's judge (docs/ceres.md, "Segment orientation in `run --images`"). A model's own segments
  // (no `images`) may come oriented any way: they are matched with map.matching.use_polarity as given.
  bool polarity_with_images = true;
  // And without the matcher's purification pass (matching::SwitchOffPurification on map.matching for
  // them), also because run is judged by its cameras: the members that pass would take out
  // carry information the cameras use. Over nine COLMAP draws, keeping them makes castle-P30's cameras
  // better on eight (by 2.5 % over the first eight) and Herz-Jesus-P25's on five (equal on two); the
  // house's move by under 0.4 % (docs/ceres.md, "The purification pass and the cameras"). map-lines keeps
  // the pass, which makes its tracks purer (issue 20). On with purify_with_images = true.
  bool purify_with_images = false;
  // Nor the line map's descriptor test (map.matching.purity_descriptor_margin at 0 for them), for the same
  // reason: at 10 bits it made castle-P30's cameras worse on three draws of four, by 0.8–2.1 %
  // (docs/line_matching.md, "The descriptor test with the geometry's word"). On with
  // descriptor_test_with_images = true (`run --purify`, or `--descriptor-margin` given).
  bool descriptor_test_with_images = false;
  colmap::ModelFormat output_format = colmap::ModelFormat::kText;  // checked against the input (CheckWritable)
  // With a reference beside the input and a refinement to run, also evaluate the model just before it
  // (RunReport::evaluation_before), to show what the refinement bought (`plucker demo`). Costs one more
  // evaluation and a copy of nothing: the evaluation reads the model in place.
  bool evaluate_before_refinement = false;
};

struct RunOutput {
  colmap::Reconstruction model;
  colmap::ImageMaps maps;
  colmap::LineDescriptors descriptors;
  bool has_descriptors = false;
  std::vector<colmap::FileContents> extra_files;  // line_matches.txt (the map's or the input's), evaluation.json
};

struct RunReport {
  enum class Failed { kNothing, kInput, kMethod, kMapping, kRefinement, kEvaluation };
  Failed failed = Failed::kNothing;
  std::vector<std::string> notes;  // what was done differently, for the user (--images not used, ...)
  bool mapped = false;
  bool detected = false;  // the map's segments were detected in `images`
#ifdef PLUCKER_HAVE_OPENCV
  MapLinesReport map_lines;  // with detected
#endif
  LineMapReport line_map;  // without
  TriangulateReport triangulation;
  bool refined = false;
  std::string refinement_skipped;  // why refinement would have moved nothing
  RefineReport refinement;
  bool evaluated = false;
  evaluation::ModelEvaluation evaluation;
  bool evaluated_before = false;                  // with RunOptions::evaluate_before_refinement
  evaluation::ModelEvaluation evaluation_before;  // the triangulated model, before the refinement
  // The map's warnings (skipped images, tracks that could not be triangulated), one line each; those of
  // the triangulation and refinement are in their reports.
  std::vector<std::string> warnings;
};

// Reads `input_dir` and runs the pipeline; `*output` holds the result to write. An error names the
// file, image or step; report->failed says which step refused.
Status Run(const std::string& input_dir, const RunOptions& options, RunOutput* output, RunReport* report,
           const StageProgress& progress = {});

}  // namespace steps
}  // namespace plucker
