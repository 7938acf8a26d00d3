// `plucker evaluate`: an estimated model against a reference.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "evaluation_json.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/colmap/io/atomic_file.h"

namespace plucker::cli {

namespace {

struct EvaluateArgs {
  std::string reference;
  std::string estimate;
  std::string json;
  std::string frame = "world";
  bool no_align = false;
  bool quiet = false;
};

int Evaluate(const EvaluateArgs& args) {
  colmap::Reconstruction reference, estimate;
  if (!ReadModelOrSay(args.reference, &reference, "evaluate") || !ReadModelOrSay(args.estimate, &estimate, "evaluate")) {
    return 1;
  }
  const pipeline::EvaluationFrame frame =
      args.frame == "world" ? pipeline::EvaluationFrame::kWorld : pipeline::EvaluationFrame::kNormalized;
  const pipeline::ModelEvaluation evaluation = pipeline::EvaluateModel(reference, estimate, frame, !args.no_align);
  PrintEvaluation(evaluation);
  if (args.json.empty()) return 0;
  const colmap::Status status = colmap::WriteFilesAtomically({{args.json, EvaluationJson(evaluation)}});
  if (!status.ok()) {
    std::cerr << "plucker evaluate: " << status.message() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command AddEvaluate(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "evaluate", "compare an estimated model with a reference (line metrics, point errors, reprojection)");
  sub->footer(
      "Lines matched by LINE3D_ID: d_E, d_o, d_QR, angle (deg) and distance between the infinite lines,\n"
      "endpoint distances; points matched by POINT3D_ID: 3D error; reprojection RMS of the estimate's\n"
      "points and lines. Summaries (count, RMS, median) are printed; --json writes them with the per-line\n"
      "and per-point values (keys: tools/plucker/evaluation_json.h; a non-finite number is written as null\n"
      "with a \"<key>_reason\" string). --frame world measures in the world frame as given; normalized\n"
      "first maps both models by the similarity that puts the reference camera centres' centroid at the\n"
      "origin with mean distance 1. The estimate is first aligned to the reference by the similarity that\n"
      "best maps its camera centres onto the reference's (the gauge of refined poses); --no-align skips it.");
  auto args = std::make_shared<EvaluateArgs>();
  sub->add_option("--reference", args->reference, "the reference model directory")->required()->type_name("DIR");
  sub->add_option("--estimate", args->estimate, "the estimated model directory")->required()->type_name("DIR");
  sub->add_option("--json", args->json, "also write the evaluation as JSON to FILE (atomically)")->type_name("FILE");
  sub->add_option("--frame", args->frame, "the frame the metrics are measured in")
      ->type_name("FRAME")
      ->check(OneOf({"world", "normalized"}));
  sub->add_flag("--no-align", args->no_align, "compare the estimate as it is, without the similarity alignment");
  AddQuietFlag(sub, &args->quiet, "(evaluate prints none)");
  return {sub, [args] { return Evaluate(*args); }};
}

}  // namespace plucker::cli
