#pragma once

// PLY (Turk 1994) point clouds and triangle meshes, as scanners, MeshLab, CloudCompare, Open3D and
// LIMAP's scripts (plyfile) write them:
//   element vertex V   property float|double x, y, z (any other vertex properties: skipped)
//   element face F     property list uchar int vertex_indices (or vertex_index; any integer types)
// Read: ASCII and binary_little_endian (ply_parser.h), any element order, other elements (edge,
// material, ...) and properties skipped and noted. `vertex` needs x, y, z and at least one record;
// `face` is optional (without it the file is a cloud); each face needs 3 or more corners, each a vertex
// of the file (0-based); polygons are fanned into triangles (surface_file.h). Errors name the file,
// the line or byte offset and the record: "mesh.ply:14: face 2 vertex_indices: '1.5' is not an
// integer", "mesh.ply: face 2 refers to vertex 9, but there are 8".
//
// Written by plucker as ASCII: vertices as double x, y, z (17 significant digits, read back
// bit-exactly), then the triangles as `property list uchar int vertex_indices` (no face element for a
// cloud).
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/surface_file.h"

namespace plucker {
namespace formats {

std::string SurfacePly(const SurfaceFile& surface);
Status ReadSurfacePly(const std::string& path, SurfaceFile* surface);

}  // namespace formats
}  // namespace plucker
