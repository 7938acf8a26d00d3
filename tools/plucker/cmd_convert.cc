// `plucker convert`: a model directory between the text and binary layouts.
#include <filesystem>
#include <iostream>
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
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "convert", &lock)) return rc;
  ModelInput input;
  // Only what the layout needs: a conversion does not compute with the values.
  if (!ReadInputOrSay(args.paths.input, InputChecks::kFormat, args.paths.Format(), &input, "convert")) return 1;
  // The values are kept bit-exactly: the segments' descriptors and matches and the model's evaluation
  // stay true, and go into the output as they are.
  steps::SegmentCompanions companions;
  if (!ReadSegmentCompanionsOrSay(args.paths.input, input.model, &companions, "convert")) return 1;
  const std::string evaluation = args.paths.input + "/evaluation.json";
  std::error_code ec;
  if (std::filesystem::is_regular_file(evaluation, ec)) {
    std::string bytes;
    if (const Status status = colmap::ReadWholeFile(evaluation, &bytes); !status.ok()) {
      std::cerr << "plucker convert: " << status.message() << "\n";
      return 1;
    }
    companions.files.push_back({"evaluation.json", std::move(bytes)});
  }
  return WriteModelOrSay(args.paths.output, input.model, args.paths.Format(), "convert", input.maps, companions.files,
                         companions.Descriptors())
             ? 0
             : 1;
}

}  // namespace

Command AddConvert(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand("convert", "rewrite a model directory as txt or bin");
  sub->footer(
      "Rewrites the model (cameras, images, points3D, lines2D.txt, lines3D.txt) in the chosen COLMAP layout.\n"
      "Values are kept bit-exactly; image_maps.txt, lines2D_descriptors.bin, line_matches.txt and\n"
      "evaluation.json go into --output unchanged.");
  auto args = std::make_shared<ConvertArgs>();
  AddModelPathOptions(sub, &args->paths, FormatOption::kRequired);
  AddQuietFlag(sub, &args->quiet, "(convert prints none)");
  return {sub, [args] { return Convert(*args); }};
}

}  // namespace plucker::cli
