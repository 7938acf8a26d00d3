// `plucker triangulate`: every point and line track of a model, with the chosen methods.
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_triangulation.h"

namespace plucker::cli {

namespace {

struct TriangulateArgs {
  ModelPathOptions paths;
  TriangulateOptions triangulate;
};

int Triangulate(const TriangulateArgs& args) {
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "triangulate", &lock)) return rc;
  ModelInput input;
  if (!ReadInputOrSay(args.paths.input, InputChecks::kComputation, args.paths.Format(), &input, "triangulate"))
    return 1;
  // The segments are not changed: their descriptors and matches go into the output as they are.
  steps::SegmentCompanions companions;
  if (!ReadSegmentCompanionsOrSay(args.paths.input, input.model, &companions, "triangulate")) return 1;
  if (!TriangulateStep(args.triangulate, &input.model, "triangulate")) return 2;
  return WriteModelOrSay(args.paths.output, input.model, args.paths.Format(), "triangulate", input.maps,
                         companions.files, companions.Descriptors())
             ? 0
             : 1;
}

}  // namespace

Command AddTriangulate(CLI::App* plucker) {
  CLI::App* sub =
      plucker->add_subcommand("triangulate", "triangulate every point and line track of a model (--points, --lines)");
  sub->footer(
      "Reads the model in --input (COLMAP cameras/images/points3D + lines2D.txt/lines3D.txt), triangulates\n"
      "every line track (segments sharing a LINE3D_ID; cameras and poses fixed) and writes the model with\n"
      "lines3D.txt to --output. Tracks that cannot be triangulated are reported and skipped. Points are\n"
      "re-triangulated from their tracks (failures are reported and removed). The input's\n"
      "image_maps.txt, lines2D_descriptors.bin and line_matches.txt go into --output unchanged.");
  auto args = std::make_shared<TriangulateArgs>();
  AddModelPathOptions(sub, &args->paths);
  AddTriangulationOptions(sub, &args->triangulate);
  AddQuietFlag(sub, &args->triangulate.quiet);
  return {sub, [args] { return Triangulate(*args); }};
}

}  // namespace plucker::cli
