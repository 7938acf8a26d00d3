// `plucker evaluate`: an estimated model against a reference.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/evaluation/evaluation_json.h"
#include "plucker/steps/evaluate.h"

namespace plucker::cli {

namespace {

struct EvaluateArgs {
  std::string reference;
  std::string estimate;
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
  if (std::string error; !args.json.empty() && !CheckOutputFile("--json", args.json, {args.reference, args.estimate},
                                                                args.overwrite, &error)) {
    std::cerr << "plucker evaluate: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction reference, estimate;
  if (!ReadModelOrSay(args.reference, &reference, "evaluate") ||
      !ReadModelOrSay(args.estimate, &estimate, "evaluate")) {
    return 1;
  }
  evaluation::EvaluationOptions options;
  options.frame =
      args.frame == "world" ? evaluation::EvaluationFrame::kWorld : evaluation::EvaluationFrame::kNormalized;
  evaluation::ParseAlignmentMethod(args.no_align ? "none" : args.align, &options.alignment);  // checked at parse time
  evaluation::ParseLineMatching(args.match, &options.matching);
  options.geometric.tau = args.tau;
  options.geometric.max_angle_deg = args.max_angle_deg;
  options.geometric.max_distance = args.max_distance;
  steps::EvaluateReport report;
  if (const Status status = steps::Evaluate(reference, estimate, options, &report); !status.ok()) {
    // A refused input is named by its directory; a failed comparison by both.
    using Refused = steps::EvaluateReport::Refused;
    std::string message = status.message();
    for (const char* side : {"reference: ", "estimate: "}) {
      if (message.rfind(side, 0) == 0) message = message.substr(std::string(side).size());
    }
    if (report.refused == Refused::kReference || report.refused == Refused::kEstimate) {
      std::cerr << "plucker evaluate: " << (report.refused == Refused::kReference ? args.reference : args.estimate)
                << ": " << message << "\n";
    } else {
      std::cerr << "plucker evaluate: " << message << " (reference " << args.reference << ", estimate " << args.estimate
                << ")\n";
    }
    return 1;
  }
  const evaluation::ModelEvaluation& evaluation = report.evaluation;
  PrintEvaluation(evaluation);
  if (args.json.empty()) return 0;
  const Status status = colmap::WriteFilesAtomically({{args.json, evaluation::EvaluationJson(evaluation)}});
  if (!status.ok()) {
    std::cerr << "plucker evaluate: " << status.message() << "\n";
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
      "number is written as null with a \"<key>_reason\" string).");
  auto args = std::make_shared<EvaluateArgs>();
  sub->add_option("--reference", args->reference, "the reference model directory")->required()->type_name("DIR");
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
  sub->add_option("--tau", args->tau,
                  "coverage distances, comma-separated (reference units; default 0.001,0.005,0.01 S)")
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
  AddQuietFlag(sub, &args->quiet, "(evaluate prints none)");
  return {sub, [args, align] {
            if (args->no_align && align->count() > 0) {  // (CLI11's excludes() would clutter --help)
              std::cerr << "plucker evaluate: give --align or --no-align, not both\n";
              return 2;
            }
            return Evaluate(*args);
          }};
}

}  // namespace plucker::cli
