// `plucker convert`: a model directory between the text and binary layouts.
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"

namespace plucker::cli {

namespace {

struct ConvertArgs {
  ModelPathOptions paths;
  bool quiet = false;
};

int Convert(const ConvertArgs& args) {
  if (const int rc = ApplyOutputPolicy(args.paths, "convert")) return rc;
  colmap::Reconstruction model;
  if (!ReadModelOrSay(args.paths.input, &model, "convert")) return 1;
  return WriteModelOrSay(args.paths.output, model, args.paths.Format(), "convert") &&
                 CarryImageMaps(args.paths.input, args.paths.output, "convert")
             ? 0
             : 1;
}

}  // namespace

Command AddConvert(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand("convert", "rewrite a model directory as txt or bin");
  sub->footer(
      "Rewrites the model (cameras, images, points3D, lines2D.txt, lines3D.txt) in the chosen COLMAP layout.\n"
      "Values are kept bit-exactly.");
  auto args = std::make_shared<ConvertArgs>();
  AddModelPathOptions(sub, &args->paths, FormatOption::kRequired);
  AddQuietFlag(sub, &args->quiet, "(convert prints none)");
  return {sub, [args] { return Convert(*args); }};
}

}  // namespace plucker::cli
