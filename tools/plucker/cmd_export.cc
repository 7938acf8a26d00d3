// `plucker export`: a model's 3D line map as OBJ or PLY, for MeshLab, CloudCompare, Blender.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/formats/line_map_obj.h"
#include "plucker/formats/line_map_ply.h"

namespace plucker::cli {

namespace {

struct ExportArgs {
  std::string input;
  std::string output;
  std::string format;  // empty: from the output's extension
  bool points = false;
  bool overwrite = false;
  bool quiet = false;
};

std::string Lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int Export(const ExportArgs& args) {
  std::string format = args.format;
  if (format.empty()) {
    const std::string extension = Lowercase(std::filesystem::path(args.output).extension().string());
    if (extension == ".obj" || extension == ".ply") format = extension.substr(1);
  }
  if (format.empty()) {
    std::cerr << "plucker export: cannot tell the format from the name '" << args.output
              << "' (not .obj or .ply): give --format obj|ply\n";
    return 2;
  }
  std::string error;
  if (!CheckOutputFile("--output", args.output, {args.input}, args.overwrite, &error)) {
    std::cerr << "plucker export: " << error << "\n";
    return 1;
  }
  colmap::Reconstruction model;
  if (!ReadModelOrSay(args.input, &model, "export")) return 1;
  if (model.lines3D.empty()) {
    std::cerr << "plucker export: " << args.input << ": the model has no 3D lines (lines3D.txt): nothing to export\n";
    return 1;
  }
  const formats::LineMapFile map = formats::LineMapOf(model, args.points);
  std::string contents;
  if (format == "obj") {
    contents = formats::LineMapObj(map);
  } else {
    const Status status = formats::LineMapPly(map, &contents);
    if (!status.ok()) {
      std::cerr << "plucker export: " << args.input << ": " << status.message() << "\n";
      return 1;
    }
  }
  const Status status = colmap::WriteFilesAtomically({{args.output, contents}});
  if (!status.ok()) {
    std::cerr << "plucker export: " << status.message() << "\n";
    return 1;
  }
  if (!args.quiet) {
    std::cerr << "wrote " << args.output << ": " << map.segments.size() << " 3D segments"
              << (args.points ? ", " + std::to_string(map.points.size()) + " 3D points" : std::string()) << " ("
              << format << ")\n";
  }
  return 0;
}

}  // namespace

Command AddExport(CLI::App* plucker) {
  CLI::App* sub =
      plucker->add_subcommand("export", "write a model's 3D line map as OBJ or PLY (MeshLab, CloudCompare, Blender)");
  sub->footer(
      "OBJ: the two endpoints of each 3D segment as vertices and one 'l' element between them, in ascending\n"
      "LINE3D_ID; PLY (ASCII): the same vertices (coloured) and an 'edge' element with vertex1, vertex2,\n"
      "line3d_id, track_length and error (mean reprojection error in pixels). --points adds the 3D points as\n"
      "vertices of no element. World coordinates, 17 significant digits (read back bit-exactly, e.g. by\n"
      "import-lines). The format comes from the output's extension unless --format is given.");
  auto args = std::make_shared<ExportArgs>();
  sub->add_option("--input", args->input, "the model directory (read, never written)")->required()->type_name("DIR");
  sub->add_option("--output", args->output, "the file to write; must not exist unless --overwrite")
      ->required()
      ->type_name("FILE");
  sub->add_option("--format", args->format, "the file format (default: from the output's extension)")
      ->type_name("FORMAT")
      ->check(OneOf({"obj", "ply"}));
  sub->add_flag("--points", args->points, "also write the model's 3D points");
  sub->add_flag("--overwrite", args->overwrite, "replace an existing output file");
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Export(*args); }};
}

}  // namespace plucker::cli
