// `plucker match-lines`: line tracks from a posed model's 2D segments (pipeline/line_matching).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_line_matching.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/matching/match_model_lines.h"

namespace plucker::cli {

namespace {

struct MatchLinesArgs {
  ModelPathOptions paths;
  matching::LineMatchingOptions matching;
  bool no_descriptors = false;
  bool quiet = false;
};

int MatchLines(MatchLinesArgs args) {
  const char* command = "match-lines";
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, command, &lock)) return rc;
  // Every input is read and checked before any work: the model, its image maps, the descriptors.
  ModelInput input;
  if (!ReadInputOrSay(args.paths.input, InputChecks::kComputation, args.paths.Format(), &input, command)) return 1;
  colmap::Reconstruction& model = input.model;
  if (model.segments2D.empty()) {
    std::cerr << "plucker " << command << ": " << args.paths.input
              << " has no 2D segments (lines2D.txt): detect them first (plucker detect-lines)\n";
    return 1;
  }
  colmap::LineDescriptors descriptors;
  bool have_descriptors = false;
  if (!args.no_descriptors &&
      !ReadLineDescriptorsOrSay(args.paths.input, model, &descriptors, &have_descriptors, command)) {
    return 1;
  }
  matching::LineMatchingReport report;
  Progress progress(args.quiet);
  if (!matching::MatchModelLines(
          &model, have_descriptors ? &descriptors : nullptr, args.matching, &report,
          [&progress](int done, int total) { progress.Update("match lines: image pairs", done, total); })) {
    progress.Done();
    std::cerr << "plucker " << command << ": " << args.paths.input << ": " << report.message << "\n";
    return 1;
  }
  progress.Done();
  for (const std::string& warning : report.warnings) std::cerr << "plucker " << command << ": " << warning << "\n";
  if (!args.quiet) std::cerr << report.Summary();
  // The model, its image maps, the descriptors and line_matches.txt, as one unit.
  if (!WriteModelOrSay(args.paths.output, model, args.paths.Format(), command, input.maps,
                       {{colmap::kLineMatchesFileName, colmap::LineMatchesText(report.matches)}},
                       have_descriptors ? &descriptors : nullptr)) {
    return 1;
  }
  if (report.tracks.tracks == 0) {
    std::cerr << "plucker " << command << ": no line tracks: see the counts above for the stage that rejected the "
              << "candidates (too few images that see each line, or poses too close together)\n";
  }
  return 0;
}

}  // namespace

Command AddMatchLines(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand("match-lines", "line tracks from a posed model's 2D segments (lines2D.txt)");
  sub->footer(
      "Reads the model in --input: cameras, posed images, 3D points (for choosing which images to match)\n"
      "and 2D segments in lines2D.txt, e.g. from detect-lines. Matches the segments across neighbouring\n"
      "images with the known poses (epipolar overlap, plane angle, depth; support in third views;\n"
      "mutual best with a uniqueness margin, LBD distance when lines2D_descriptors.bin is there) and\n"
      "builds tracks (the descriptor file is carried to --output). Writes the model to --output with every segment's "
      "LINE3D_ID set (-1: in no track)\n"
      "and no lines3D rows, so that `triangulate` (or `run`) triangulates the tracks next, and\n"
      "line_matches.txt: the accepted pairwise matches with their scores (columns in its header).\n"
      "Without 3D points, neighbours come from overlapping viewing frusta (and it says so).");
  auto args = std::make_shared<MatchLinesArgs>();
  args->matching.num_threads = 0;  // all cores
  AddModelPathOptions(sub, &args->paths);
  AddLineMatchingOptions(sub, &args->matching);
  sub->add_flag("--no-descriptors", args->no_descriptors,
                "ignore lines2D_descriptors.bin: match by geometry and third-view support alone")
      ->group("Line matching");
  sub->add_option("--threads", args->matching.num_threads,
                  "image pairs matched in parallel (0, the default: all cores; results do not depend on it)")
      ->type_name("N")
      ->check(IntegerInRange(0, kMaxThreads));
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return MatchLines(*args); }};
}

}  // namespace plucker::cli
