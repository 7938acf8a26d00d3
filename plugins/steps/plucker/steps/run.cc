#include "plucker/steps/run.h"

#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/evaluation/evaluation_json.h"
#include "plucker/steps/evaluate.h"
#include "plucker/steps/model_io.h"
#include "plucker/steps/refinement_policy.h"

namespace plucker {
namespace steps {

namespace {

bool HasLineTracks(const colmap::Reconstruction& model) {
  for (const auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D()) return true;
  }
  return false;
}

Status Fail(RunReport* report, RunReport::Failed step, Status status) {
  report->failed = step;
  return status;
}

// Step 2: a line map on the model (segments detected in options.images, or the model's own).
Status Map(const std::string& input_dir, const RunOptions& options, RunOutput* output, RunReport* report,
           const StageProgress& progress) {
  LineMapOptions map = options.map;
  map.line_method = options.triangulate.line_method;
  colmap::LineMatches matches;
  if (!options.images.empty()) {
#ifndef PLUCKER_HAVE_OPENCV
    return Status::Error("this build cannot detect lines in --images (it has no OpenCV: scripts/setup.sh)");
#else
    MapLinesOptions map_lines;
    map_lines.detection = options.detection;
    map_lines.map = map;
    if (options.polarity_with_images) map_lines.map.matching.use_polarity = true;
    if (!options.purify_with_images) matching::SwitchOffPurification(&map_lines.map.matching);
    if (!options.descriptor_test_with_images) map_lines.map.matching.purity_descriptor_margin = 0;
    report->detected = true;
    const Status status = MapLines(&output->model, options.images, output->maps, map_lines, &output->descriptors,
                                   &report->map_lines, progress);
    report->warnings = report->map_lines.warnings;
    if (!status.ok()) return status;
    output->has_descriptors = true;
    matches = report->map_lines.map.matching.matches;
#endif
  } else {
    const Status status = BuildLineMap(&output->model, output->has_descriptors ? &output->descriptors : nullptr, map,
                                       &report->line_map, progress);
    report->warnings = report->line_map.warnings;
    if (!status.ok()) return Status::Error(input_dir + ": " + status.message());
    matches = report->line_map.matching.matches;
  }
  output->extra_files.push_back({colmap::kLineMatchesFileName, colmap::LineMatchesText(matches)});
  return Status::Ok();
}

// The model against the reference. A mapped model's LINE3D_IDs are its own: its lines are paired with
// the reference's by geometry.
Status EvaluateAgainst(const colmap::Reconstruction& reference, const colmap::Reconstruction& model, bool mapped,
                       evaluation::ModelEvaluation* evaluation) {
  evaluation::EvaluationOptions options;
  options.matching = mapped ? evaluation::LineMatching::kGeometric : evaluation::LineMatching::kIds;
  EvaluateReport report;
  const Status status = Evaluate(reference, model, options, &report);
  if (!status.ok()) {
    return report.refused == EvaluateReport::Refused::kComparison
               ? status
               : Status::Error("cannot evaluate: " + status.message());
  }
  *evaluation = std::move(report.evaluation);
  return Status::Ok();
}

}  // namespace

Status Run(const std::string& input_dir, const RunOptions& options_in, RunOutput* output, RunReport* report,
           const StageProgress& progress) {
  *report = RunReport();
  *output = RunOutput();
  RunOptions options = options_in;
  // The methods are known before any work, so that a typo costs nothing.
  if (Status status = CheckTriangulateOptions(options.triangulate); !status.ok())
    return Fail(report, RunReport::Failed::kMethod, status);

  // 1. Every input, before any work.
  ModelInput input;
  if (Status status = ReadInput(input_dir, InputChecks::kComputation, options.output_format, &input); !status.ok()) {
    return Fail(report, RunReport::Failed::kInput, status);
  }
  output->model = std::move(input.model);
  output->maps = std::move(input.maps);
  colmap::Reconstruction& model = output->model;
  const bool tracks = HasLineTracks(model);
  if (tracks && !options.images.empty()) {
    report->notes.push_back("the input has line tracks: they are triangulated, --images is not used");
  }
  const bool map_lines = !tracks && (!options.images.empty() || !model.segments2D.empty());
  if (map_lines && options.images.empty()) {
    if (Status status = ReadLineDescriptors(input_dir, model, &output->descriptors, &output->has_descriptors);
        !status.ok()) {
      return Fail(report, RunReport::Failed::kInput, status);
    }
  }
  if (!map_lines) {  // the segments stay as they are: so do their descriptors and matches
    SegmentCompanions companions;
    if (Status status = ReadSegmentCompanions(input_dir, model, &companions); !status.ok()) {
      return Fail(report, RunReport::Failed::kInput, status);
    }
    output->has_descriptors = companions.has_descriptors;
    output->descriptors = std::move(companions.descriptors);
    output->extra_files = std::move(companions.files);
  }
  if (map_lines && !options.images.empty()) {
    if (Status status = CheckImagesDirectory(options.images); !status.ok())
      return Fail(report, RunReport::Failed::kInput, status);
  }
  const std::string reference_dir = ReferenceBeside(input_dir);
  colmap::Reconstruction reference;
  if (!reference_dir.empty()) {
    if (Status status = colmap::ReadModel(reference_dir, &reference); !status.ok()) {
      return Fail(report, RunReport::Failed::kInput, status);
    }
    if (Status status = colmap::CheckModelForComputation(reference); !status.ok()) {
      return Fail(report, RunReport::Failed::kInput, Status::Error(reference_dir + ": " + status.message()));
    }
  }

  // 2. A line map, when the model has segments but no tracks.
  if (map_lines) {
    if (Status status = Map(input_dir, options, output, report, progress); !status.ok()) {
      return Fail(report, RunReport::Failed::kMapping, status);
    }
    report->mapped = true;
    options.triangulate.lines = false;  // the map's lines are triangulated and refined already
  }

  // 3. Triangulation.
  if (Status status = Triangulate(options.triangulate, &model, &report->triangulation, progress); !status.ok()) {
    return Fail(report, RunReport::Failed::kMethod, status);
  }

  // 4. Refinement. With poses and intrinsics fixed it only re-solves each point's and line's own
  // problem, which trifocal / ml have just solved: skipped (it cost ~40 % of the run), and said. A line
  // map's lines were refined under a robust loss: the plain-loss refinement can still move them.
  const bool points_at_optimum =
      options.triangulate.point_method == "trifocal" || options.triangulate.point_method == "ml";
  const bool lines_at_optimum = !report->mapped && options.triangulate.line_method == "ml";
  if (options.refine) {
    // Filtering between passes can move a model that one pass would leave where it is.
    report->refinement_skipped =
        options.filter ? "" : NoOpRefinementReason(options.refinement, model, points_at_optimum, lines_at_optimum);
    if (report->refinement_skipped.empty() && options.evaluate_before_refinement && !reference_dir.empty()) {
      if (Status status = EvaluateAgainst(reference, model, report->mapped, &report->evaluation_before); !status.ok()) {
        return Fail(report, RunReport::Failed::kEvaluation, status);
      }
      report->evaluated_before = true;
    }
    if (report->refinement_skipped.empty()) {
      const Status status =
          RefineWithFiltering(options.refinement, options.filter, &model, &report->refinement, progress);
      if (!status.ok()) {
        return Fail(report, RunReport::Failed::kRefinement, status);
      }
      report->refined = true;
    }
  }

  // 5. Evaluation.
  if (!reference_dir.empty()) {
    if (Status status = EvaluateAgainst(reference, model, report->mapped, &report->evaluation); !status.ok()) {
      return Fail(report, RunReport::Failed::kEvaluation, status);
    }
    report->evaluated = true;
    output->extra_files.push_back({"evaluation.json", evaluation::EvaluationJson(report->evaluation)});
  }
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
