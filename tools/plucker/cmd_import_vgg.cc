// `plucker import-vgg`: an Oxford VGG multiview set as DIR/input and DIR/reference.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker::cli {

namespace {

struct ImportVggArgs {
  ModelPathOptions paths;
  bool quiet = false;
};

int ImportVgg(const ImportVggArgs& args) {
  colmap::DirectoryLock lock;
  if (const int rc = ApplyOutputPolicy(args.paths, "import-vgg", &lock)) return rc;
  const std::string& output = args.paths.output;
  const colmap::ModelFormat format = args.paths.Format();
  std::string error;
  const auto data = vgg::ReadVggDataset(args.paths.input, &error);
  if (!data) {
    std::cerr << "plucker import-vgg: " << error << "\n";
    return 1;
  }
  vgg::VggImport imported;
  if (!vgg::ImportVgg(*data, &imported, &error)) {
    std::cerr << "plucker import-vgg: " << args.paths.input << ": " << error << "\n";
    return 1;
  }
  for (const std::string& warning : imported.warnings) std::cerr << "plucker import-vgg: " << warning << "\n";
  // Each model with its image maps, as one unit.
  if (!WriteModelOrSay(output + "/reference", imported.reference, format, "import-vgg", imported.image_maps) ||
      !WriteModelOrSay(output + "/input", imported.input, format, "import-vgg", imported.image_maps)) {
    return 1;
  }
  if (!args.quiet) {
    std::cerr << "wrote " << output << "/{input,reference}: " << imported.reference.images.size() << " images, "
              << imported.reference.lines3D.size() << " line tracks, " << imported.input.points3D.size()
              << " point tracks" << (imported.mirrored_world ? " (world mirrored: VGG's cameras are)" : "") << "\n";
  }
  return 0;
}

}  // namespace

Command AddImportVgg(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "import-vgg", "an Oxford VGG multiview set as DIR/input and DIR/reference model directories");
  sub->footer(
      "Reads a VGG multiview set (--input holds 2D/ and 3D/: *.P, *.lines, *.corners, *.nview-lines,\n"
      "*.nview-corners, *.l3d, *.p3d) and writes OUTPUT/input (observations, line tracks to\n"
      "triangulate, DLT points) and OUTPUT/reference (VGG's own 3D lines and points). Cameras become\n"
      "PINHOLE: the skew is removed by an affine map of each view's observations, and the world is\n"
      "mirrored (z -> -z) when VGG's cameras are mirrored; see plugins/vgg/plucker/vgg/vgg_import.h.\n"
      "The per-image maps are written to image_maps.txt beside each model, for plucker overlay.");
  auto args = std::make_shared<ImportVggArgs>();
  AddModelPathOptions(sub, &args->paths, FormatOption::kOptional,
                      "the directory for OUTPUT/input and OUTPUT/reference");
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return ImportVgg(*args); }};
}

}  // namespace plucker::cli
