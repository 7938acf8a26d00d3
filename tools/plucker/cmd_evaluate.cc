// `plucker evaluate`: an estimated model against a reference.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/evaluation/evaluation_json.h"
#include "plucker/geometry/reference_surface.h"
#include "plucker/steps/evaluate.h"

namespace plucker::cli {

namespace {

struct EvaluateArgs {
  std::string reference;
  std::string estimate;
  std::string reference_points;
  std::string reference_mesh;
  double surface_scale = 1.0;
  std::string unit = "model";
  int min_views = 4;
  int surface_samples = 0;
  int threads = 0;
  std::string json;
  std::string frame = "world";
  std::string align = "cameras";
  bool no_align = false;
  std::string match = "auto";
  std::vector<double> tau;
  double max_angle_deg = 15.0;
  double max_distance = 0.0;
  bool overwrite = false;
  bool quiet = false;
};

int Evaluate(const EvaluateArgs& args) {
  const std::string& surface_path = args.reference_points.empty() ? args.reference_mesh : args.reference_points;
  std::vector<std::string> inputs = {args.estimate};  // --reference and the surface only when given
  for (const std::string* input : {&args.reference, &surface_path}) {
    if (!input->empty()) inputs.push_back(*input);
  }
  if (std::string error; !args.json.empty() && !CheckOutputFile("--json", args.json, inputs, args.overwrite, &error)) {
    std::cerr << "plucker evaluate: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction reference, estimate;
  if ((!args.reference.empty() && !ReadModelOrSay(args.reference, &reference, "evaluate")) ||
      !ReadModelOrSay(args.estimate, &estimate, "evaluate")) {
    return 1;
  }
  evaluation::EvaluationOptions options;
  options.frame =
      args.frame == "world" ? evaluation::EvaluationFrame::kWorld : evaluation::EvaluationFrame::kNormalized;
  evaluation::ParseAlignmentMethod(args.no_align ? "none" : args.align, &options.alignment);  // checked at parse time
  evaluation::ParseLineMatching(args.match, &options.matching);
  evaluation::SurfaceUnit unit = evaluation::SurfaceUnit::kModel;
  evaluation::ParseSurfaceUnit(args.unit, &unit);
  // --tau is in --unit for both uses: the coverage of a geometric match and the surface.
  for (double t : args.tau) options.geometric.tau.push_back(evaluation::ToModelLength(t, unit));
  options.geometric.max_angle_deg = args.max_angle_deg;
  options.geometric.max_distance = args.max_distance;
  ReferenceSurface surface;
  if (!surface_path.empty()) {
    std::vector<std::string> notes;
    const Status read = steps::ReadReferenceSurface(
        surface_path, args.reference_mesh.empty() ? steps::SurfaceAs::kPoints : steps::SurfaceAs::kMesh,
        args.surface_scale, &surface, &notes);
    if (!read.ok()) {
      std::cerr << "plucker evaluate: " << read.message() << "\n";
      return 1;
    }
    if (!args.quiet) {
      for (const std::string& note : notes) std::cerr << "evaluate: " << surface_path << ": " << note << "\n";
    }
    options.surface = &surface;
    options.surface_options.tau = args.tau;
    options.surface_options.unit = unit;
    options.surface_options.min_views = args.min_views;
    options.surface_options.samples = args.surface_samples;
    options.surface_options.num_threads = args.threads;
  }
  steps::EvaluateReport report;
  const Status status = args.reference.empty() ? steps::EvaluateAgainstSurface(estimate, options, &report)
                                               : steps::Evaluate(reference, estimate, options, &report);
  if (!status.ok()) {
    // A refused input is named by its directory; a failed comparison by both.
    using Refused = steps::EvaluateReport::Refused;
    std::string message = status.message();
    for (const char* side : {"reference: ", "estimate: "}) {
      if (message.rfind(side, 0) == 0) message = message.substr(std::string(side).size());
    }
    if (report.refused == Refused::kReference || report.refused == Refused::kEstimate) {
      std::cerr << "plucker evaluate: " << (report.refused == Refused::kReference ? args.reference : args.estimate)
                << ": " << message << "\n";
    } else if (args.reference.empty()) {
      std::cerr << "plucker evaluate: " << message << " (estimate " << args.estimate << ", reference surface "
                << surface_path << ")\n";
    } else {
      std::cerr << "plucker evaluate: " << message << " (reference " << args.reference << ", estimate " << args.estimate
                << ")\n";
    }
    return 1;
  }
  const evaluation::ModelEvaluation& evaluation = report.evaluation;
  PrintEvaluation(evaluation);
  if (args.json.empty()) return 0;
  const Status written = colmap::WriteFilesAtomically({{args.json, evaluation::EvaluationJson(evaluation)}});
  if (!written.ok()) {
    std::cerr << "plucker evaluate: " << written.message() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command AddEvaluate(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "evaluate", "compare an estimated model with a reference (line metrics, coverage, point errors, reprojection)");
  sub->footer(
      "Lines are paired by LINE3D_ID (--match ids) or, when the two maps share no ids, by geometry\n"
      "(--match geometric: a least-cost one-to-one assignment by d_QR among pairs within --max-angle and\n"
      "--max-distance that overlap along the line); --match auto (default) uses ids when the maps' common\n"
      "LINE3D_IDs name the same observations, geometry otherwise, and says which. Per pair: d_E, d_o,\n"
      "d_QR, angle (deg) and distance between the infinite lines, endpoint distances; by geometry also the\n"
      "unmatched lines of each side and the coverage at each --tau: recall (reference length within tau of\n"
      "an estimated segment), precision (share of estimated length within tau of a reference segment),\n"
      "inliers. Defaults scale with the scene: S = RMS distance of the reference camera centres from their\n"
      "centroid (of its segment endpoints without cameras); --max-distance 0.2 S, --tau S x 0.001,0.005,0.01.\n"
      "Points matched by POINT3D_ID: 3D error; reprojection RMS of the estimate's points and lines.\n"
      "The estimate is first aligned to the reference (--align: the similarity between their camera\n"
      "centres, or their 3D points by POINT3D_ID, or none; --no-align = --align none), and everything is\n"
      "measured in the reference's frame: --frame world as given, normalized after the similarity that puts\n"
      "the reference camera centres' centroid at the origin with mean distance 1. Summaries are printed;\n"
      "--json writes them with the per-item values (keys: plugins/evaluation/plucker/evaluation/evaluation_json.h; a "
      "non-finite\n"
      "number is written as null with a \"<key>_reason\" string).\n"
      "Dense ground truth (LIMAP's protocol; --reference-points CLOUD or --reference-mesh MESH, .ply or .obj,\n"
      "in the reference's world frame, with or without --reference): the estimate's lines seen in at least\n"
      "--min-views images, and at each --tau (in --unit: mm or m for a model in metres, or model units;\n"
      "default 1, 5, 10 mm = 0.001, 0.005, 0.01 model units) recall = their total length within tau of the\n"
      "surface (model units), precision = the share of them with a part within tau, length precision = the\n"
      "share of their length within tau, inliers; track-length bins (2, 3, 4, 5-9, 10-19, 20-49, >= 50\n"
      "views) and per-line values; JSON under lines.surface. Measured exactly (--surface-samples 0) or at\n"
      "LIMAP's N midpoints per line (--surface-samples 1000 reproduces LIMAP). Without --reference the\n"
      "estimate is not aligned.");
  auto args = std::make_shared<EvaluateArgs>();
  CLI::Option* reference =
      sub->add_option("--reference", args->reference,
                      "the reference model directory (optional against a surface: then the estimate is aligned to it)")
          ->type_name("DIR");
  sub->add_option("--estimate", args->estimate, "the estimated model directory")->required()->type_name("DIR");
  sub->add_option("--json", args->json,
                  "also write the evaluation as JSON to FILE (atomically; not inside an input; must not exist unless "
                  "--overwrite)")
      ->type_name("FILE");
  sub->add_flag("--overwrite", args->overwrite, "replace an existing --json file");
  sub->add_option("--frame", args->frame, "the frame the metrics are measured in")
      ->type_name("FRAME")
      ->check(OneOf({"world", "normalized"}));
  sub->add_option("--match", args->match, "how lines are paired")
      ->type_name("MATCH")
      ->check(OneOf({"auto", "ids", "geometric"}));
  CLI::Option* points = sub->add_option("--reference-points", args->reference_points,
                                        "dense ground truth: a point cloud (.ply or .obj; its vertices), in the "
                                        "reference's world frame")
                            ->type_name("FILE");
  CLI::Option* mesh =
      sub->add_option("--reference-mesh", args->reference_mesh,
                      "dense ground truth: a triangle mesh (.ply or .obj), in the reference's world frame")
          ->type_name("FILE");
  CLI::Option* surface_scale =
      sub->add_option("--surface-scale", args->surface_scale,
                      "multiply the cloud's or mesh's coordinates by F (LIMAP's Hypersim meshes: 0.0254 m per unit)")
          ->type_name("F")
          ->check(FinitePositive());
  sub->add_option("--unit", args->unit,
                  "the unit of --tau: mm or m for a model in metres, model for the model's own units")
      ->type_name("UNIT")
      ->check(OneOf({"model", "m", "mm"}));
  CLI::Option* min_views =
      sub->add_option("--min-views", args->min_views,
                      "surface: count only lines seen in at least N images (LIMAP's n_visible_views)")
          ->type_name("N")
          ->check(IntegerAtLeast(0));
  CLI::Option* samples =
      sub->add_option("--surface-samples", args->surface_samples,
                      "surface: 0 measures each line's part within tau exactly; N > 0 at LIMAP's N midpoints")
          ->type_name("N")
          ->check(IntegerInRange(0, 1000000));
  CLI::Option* threads =
      sub->add_option("--threads", args->threads,
                      "surface: lines measured in parallel (0: one per hardware thread; results do not depend on it)")
          ->type_name("N")
          ->check(IntegerInRange(0, kMaxThreads));
  sub->add_option("--tau", args->tau,
                  "coverage distances, comma-separated (in --unit; default 0.001,0.005,0.01 S for a geometric match, "
                  "1,5,10 mm against a surface)")
      ->type_name("D,...")
      ->delimiter(',')
      ->default_str("")
      ->check(FinitePositive());
  sub->add_option("--max-angle", args->max_angle_deg, "geometric match: the largest angle between paired lines")
      ->type_name("DEG")
      ->check(FiniteInRange(0.0, 90.0));
  sub->add_option("--max-distance", args->max_distance,
                  "geometric match: the largest distance of the estimate from the reference line over their overlap "
                  "(reference units; 0: 0.2 S)")
      ->type_name("D")
      ->check(FiniteAtLeast(0.0));
  CLI::Option* align = sub->add_option("--align", args->align, "how the estimate is brought into the reference's frame")
                           ->type_name("ALIGN")
                           ->check(OneOf({"cameras", "points", "none"}));
  sub->add_flag("--no-align", args->no_align, "the same as --align none");
  AddQuietFlag(sub, &args->quiet, "(the surface reader's notes)");
  CLI::Option* frame = sub->get_option("--frame");
  CLI::Option* match = sub->get_option("--match");
  CLI::Option* max_angle = sub->get_option("--max-angle");
  CLI::Option* max_distance = sub->get_option("--max-distance");
  CLI::Option* no_align = sub->get_option("--no-align");
  return {
      sub, [=] {
        // (CLI11's excludes() and needs() would clutter --help.)
        auto usage = [](const std::string& message) {
          std::cerr << "plucker evaluate: " << message << "\n";
          return 2;
        };
        if (args->no_align && align->count() > 0) return usage("give --align or --no-align, not both");
        if (points->count() > 0 && mesh->count() > 0) {
          return usage("give --reference-points or --reference-mesh, not both");
        }
        const bool surface = points->count() > 0 || mesh->count() > 0;
        if (reference->count() == 0 && !surface) {
          return usage("give --reference DIR (a reference model), --reference-points FILE or --reference-mesh FILE");
        }
        if (reference->count() == 0) {
          for (const CLI::Option* option : {frame, match, max_angle, max_distance, align, no_align}) {
            if (option->count() > 0) {
              return usage(option->get_name() + " compares with a reference model: it needs --reference DIR");
            }
          }
        }
        if (!surface) {
          for (const CLI::Option* option : {surface_scale, min_views, samples, threads}) {
            if (option->count() > 0) {
              return usage(option->get_name() +
                           " applies to a reference surface: it needs --reference-points or "
                           "--reference-mesh");
            }
          }
        }
        return Evaluate(*args);
      }};
}

}  // namespace plucker::cli
