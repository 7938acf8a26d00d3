// Line maps in other tools' formats, as `plucker export` writes and `plucker import-lines` reads them
// (plugins/formats/plucker/formats/, VGG's .l3d in plugins/vgg): export_line_map, import_line_map.
#include "opaque_types.h"  // first: see there

#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <string>

#include "arrays.h"  // nb
#include "bindings.h"
#include "errors.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/formats/limap_tracks.h"
#include "plucker/formats/line3dpp_lines.h"
#include "plucker/formats/line_map.h"
#include "plucker/formats/line_map_obj.h"
#include "plucker/formats/line_map_ply.h"
#include "plucker/formats/vgg_l3d.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

std::string Extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension.empty() ? extension : extension.substr(1);
}

void ExportLineMap(const colmap::Reconstruction& model, const std::filesystem::path& file,
                   const std::optional<std::string>& format, bool points) {
  const std::string path = file.string();
  const std::string f = format.value_or(Extension(path));
  if (f != "obj" && f != "ply") {
    throw nb::value_error(
        ("format: expected \"obj\" or \"ply\" (or a path ending in .obj or .ply), got '" + f + "'").c_str());
  }
  if (model.lines3D.empty()) throw ModelError("export_line_map: the model has no 3D lines: nothing to export");
  const formats::LineMapFile map = formats::LineMapOf(model, points);
  std::string contents;
  if (f == "obj") {
    contents = formats::LineMapObj(map);
  } else {
    ThrowIfError(formats::LineMapPly(map, &contents));
  }
  ThrowIfError(colmap::WriteFilesAtomically({{path, contents}}));
}

colmap::Reconstruction ImportLineMap(const std::filesystem::path& file, const std::optional<std::string>& format) {
  const std::string path = file.string();
  std::string f = format.value_or(Extension(path));
  if (!format && f == "l3d") f = "vgg-l3d";
  formats::LineMapFile map;
  Status status = Status::Ok();
  if (f == "limap") {
    status = formats::ReadLimapTracks(path, &map);
  } else if (f == "line3dpp") {
    status = formats::ReadLine3DppText(path, &map);
  } else if (f == "obj") {
    status = formats::ReadLineMapObj(path, &map);
  } else if (f == "ply") {
    status = formats::ReadLineMapPly(path, &map);
  } else if (f == "vgg-l3d") {
    status = formats::ReadVggL3d(path, &map);
  } else {
    throw nb::value_error(("format: expected \"limap\", \"line3dpp\", \"obj\", \"ply\" or \"vgg-l3d\" (obj, ply and "
                           "l3d are told from the file name), got '" +
                           f + "'")
                              .c_str());
  }
  ThrowIfError(status);
  colmap::Reconstruction model;
  ThrowIfError(formats::LineMapModel(map, path, &model));
  return model;
}

}  // namespace

void BindLineMaps(nb::module_& m) {
  m.def("export_line_map", &ExportLineMap, "model"_a, "path"_a, "format"_a = nb::none(), "points"_a = false, R"doc(
Writes the model's 3D line map as OBJ or PLY (`plucker export`): the two endpoints of each 3D segment
as vertices and an edge between them, ascending LINE3D_ID; with points=True the 3D points too. The
format comes from the path's extension unless given. Written atomically (a temporary file, renamed).
ModelError when the model has no 3D lines or the file cannot be written.)doc");
  m.def("import_line_map", &ImportLineMap, "path"_a, "format"_a = nb::none(), R"doc(
Reads another tool's line map (`plucker import-lines`): "limap" (a LIMAP track folder or file),
"line3dpp" (Line3D++'s text output), "obj", "ply" or "vgg-l3d" (told from .obj/.ply/.l3d names when
format is not given). Returns a Reconstruction with lines3D only (no cameras, images or tracks):
compare it with evaluate(reference, model, match="geometric", align="none"). ModelError naming the file
and line (or byte offset) on bad input.)doc");
}

}  // namespace plucker::python
