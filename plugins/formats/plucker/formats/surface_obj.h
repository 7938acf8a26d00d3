#pragma once

// Wavefront OBJ point clouds and triangle meshes (LIMAP's MeshEvaluator reads meshes as OBJ, through
// libigl's readOBJ):
//   v X Y Z        a vertex (extra numbers after Z, e.g. w or colours, are ignored)
//   f I J K [...]  a face of 3 or more corners (1-based; negative = relative to the last vertex;
//                  "I/T", "I/T/N" and "I//N" take I); polygons are fanned into triangles (surface_file.h)
// Anything else (vn, vt, l, o, g, s, usemtl, mtllib, ...) is skipped and counted in the notes. At least
// one vertex; a file without faces is a cloud. Errors name the file and line: "mesh.obj:12: vertex 40
// does not exist (the file has 39 vertices: truncated?)".
//
// Written by plucker: the vertices as 'v' rows (17 significant digits: read back bit-exactly), then one
// 'f' row per triangle.
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/surface_file.h"

namespace plucker {
namespace formats {

std::string SurfaceObj(const SurfaceFile& surface);
Status ReadSurfaceObj(const std::string& path, SurfaceFile* surface);

}  // namespace formats
}  // namespace plucker
