// `plucker import-lines`: a line map from another tool (LIMAP, Line3D++, OBJ, PLY, VGG .l3d) as a
// plucker model directory, so that `evaluate --match geometric` can compare it with any other.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/formats/limap_tracks.h"
#include "plucker/formats/line3dpp_lines.h"
#include "plucker/formats/line_map_obj.h"
#include "plucker/formats/line_map_ply.h"
#include "plucker/formats/vgg_l3d.h"

namespace plucker::cli {

namespace {

struct ImportLinesArgs {
  std::string input;
  std::string output;
  std::string format;  // empty: from the input's extension
  std::string model_format = "txt";
  bool overwrite = false;
  bool quiet = false;
};

int ImportLines(const ImportLinesArgs& args) {
  std::string format = args.format;
  if (format.empty()) {
    std::string extension = std::filesystem::path(args.input).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".obj" || extension == ".ply") format = extension.substr(1);
    if (extension == ".l3d") format = "vgg-l3d";
  }
  if (format.empty()) {
    std::cerr << "plucker import-lines: cannot tell the format of '" << args.input
              << "' from its name: give --format limap|line3dpp|obj|ply|vgg-l3d\n";
    return 2;
  }
  std::string error;
  colmap::DirectoryLock lock;
  if (!CheckOutputDirectory(args.output, {args.input}, /*overwrite=*/true, &error) ||
      !LockOutputOrSay(args.output, &lock, "import-lines") ||
      !CheckOutputDirectory(args.output, {args.input}, args.overwrite, &error)) {
    if (error.empty()) return 1;  // the lock's message is printed
    std::cerr << "plucker import-lines: " << error << "\n";
    return 1;
  }
  formats::LineMapFile map;
  Status status = format == "limap"      ? formats::ReadLimapTracks(args.input, &map)
                  : format == "line3dpp" ? formats::ReadLine3DppText(args.input, &map)
                  : format == "obj"      ? formats::ReadLineMapObj(args.input, &map)
                  : format == "ply"      ? formats::ReadLineMapPly(args.input, &map)
                                         : formats::ReadVggL3d(args.input, &map);
  colmap::Reconstruction model;
  if (status.ok()) status = formats::LineMapModel(map, args.input, &model);
  if (!status.ok()) {
    std::cerr << "plucker import-lines: " << status.message() << "\n";
    return 1;
  }
  colmap::ModelFormat model_format = colmap::ModelFormat::kText;
  colmap::ParseModelFormat(args.model_format, &model_format);  // checked at parse time
  if (!WriteModelOrSay(args.output, model, model_format, "import-lines")) return 1;
  if (!args.quiet) {
    for (const std::string& note : map.notes) std::cerr << "import-lines: " << args.input << ": " << note << "\n";
    std::cerr << "wrote " << args.output << ": " << model.lines3D.size() << " 3D lines from " << format
              << " (no cameras or tracks: compare it with evaluate --match geometric --align none)\n";
  }
  return 0;
}

}  // namespace

Command AddImportLines(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "import-lines", "read a line map from LIMAP, Line3D++, OBJ, PLY or a VGG .l3d as a model directory");
  sub->footer(
      "Writes the 3D segments as lines3D.txt of a model directory (with empty cameras, images and points3D),\n"
      "coordinates as in the file. Formats: limap (LIMAP's alltracks.txt; its .obj export: obj), line3dpp\n"
      "(Line3D++'s .txt output; one line per 3D segment), obj ('l' elements), ply ('edge' elements), vgg-l3d\n"
      "(VGG's reference lines, in VGG's frame: import-vgg's reference holds them mirrored). 2D supports are\n"
      "not kept: they name the other tool's images, not a COLMAP model's. The format comes from the input's\n"
      "extension (.obj, .ply, .l3d) unless --format is given; --model-format is the written model's layout.");
  auto args = std::make_shared<ImportLinesArgs>();
  sub->add_option("--input", args->input, "the line map file (read, never written)")->required()->type_name("FILE");
  sub->add_option("--output", args->output, "the model directory to write; must be empty or absent unless --overwrite")
      ->required()
      ->type_name("DIR");
  sub->add_option("--format", args->format, "the input's format (default: from its extension)")
      ->type_name("FORMAT")
      ->check(OneOf({"limap", "line3dpp", "obj", "ply", "vgg-l3d"}));
  sub->add_option("--model-format", args->model_format, "the COLMAP layout of the written model: text or binary")
      ->type_name("FORMAT")
      ->check(OneOf({"txt", "bin"}));
  sub->add_flag("--overwrite", args->overwrite, "write into a non-empty output directory, replacing its model files");
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return ImportLines(*args); }};
}

}  // namespace plucker::cli
