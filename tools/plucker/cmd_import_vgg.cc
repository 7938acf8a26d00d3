// `plucker import-vgg`: an Oxford VGG multiview set as DIR/input and DIR/reference.
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "model_pipeline.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker::cli {

int RunImportVgg(int argc, char** argv) {
  static const char kHelp[] =
      "usage: plucker import-vgg --input DIR --output DIR [--format txt|bin] [--overwrite] [--quiet]\n"
      "\n"
      "Reads a VGG multiview set (DIR holds 2D/ and 3D/: *.P, *.lines, *.corners, *.nview-lines,\n"
      "*.nview-corners, *.l3d, *.p3d) and writes OUTPUT/input (observations, line tracks to\n"
      "triangulate, DLT points) and OUTPUT/reference (VGG's own 3D lines and points). Cameras become\n"
      "PINHOLE: the skew is removed by an affine map of each view's observations, and the world is\n"
      "mirrored (z -> -z) when VGG's cameras are mirrored; see plugins/vgg/plucker/vgg/vgg_import.h.\n"
      "The per-image maps are written to image_maps.txt beside each model, for plucker overlay.\n";
  Arguments args(argc, argv, {"input", "output", "format"}, {"overwrite", "quiet", "help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  ModelPaths paths;
  if (const int rc = ParseModelPaths(args, "import-vgg", kHelp, &paths)) return rc;
  const std::string& output = paths.output;
  const colmap::ModelFormat format = paths.format;
  std::string error;
  const auto data = vgg::ReadVggDataset(paths.input, &error);
  if (!data) {
    std::cerr << "plucker import-vgg: " << error << "\n";
    return 1;
  }
  vgg::VggImport imported;
  if (!vgg::ImportVgg(*data, &imported, &error)) {
    std::cerr << "plucker import-vgg: " << args.Get("input", "") << ": " << error << "\n";
    return 1;
  }
  for (const std::string& warning : imported.warnings) std::cerr << "plucker import-vgg: " << warning << "\n";
  if (!WriteModelOrSay(output + "/reference", imported.reference, format, "import-vgg") ||
      !WriteModelOrSay(output + "/input", imported.input, format, "import-vgg")) {
    return 1;
  }
  for (const char* model : {"/reference", "/input"}) {
    const colmap::Status status = colmap::WriteImageMaps(output + model, imported.image_maps);
    if (!status.ok()) {
      std::cerr << "plucker import-vgg: " << status.message() << "\n";
      return 1;
    }
  }
  if (!args.Has("quiet")) {
    std::cerr << "wrote " << output << "/{input,reference}: " << imported.reference.images.size() << " images, "
              << imported.reference.lines3D.size() << " line tracks, " << imported.input.points3D.size()
              << " point tracks" << (imported.mirrored_world ? " (world mirrored: VGG's cameras are)" : "") << "\n";
  }
  return 0;
}

}  // namespace plucker::cli
