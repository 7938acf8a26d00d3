#pragma once

// Wavefront OBJ with line elements, as MeshLab, CloudCompare and Blender open it and as LIMAP exports
// its line maps (limap/util/io.py save_obj):
//   v X Y Z        a vertex (extra numbers after Z, e.g. colours or w, are ignored)
//   l I J [K ...]  a polyline through vertices I, J, K ... (1-based; negative = relative to the last
//                  vertex; "I/T" takes I); each consecutive pair is one 3D segment
// Anything else (f, vn, vt, o, g, usemtl, ...) is skipped and counted in the notes. Vertices that no
// 'l' uses are returned as points. Segments get ids 1, 2, ... in file order.
//
// Written by plucker: one 'l' per 3D segment between its two endpoints (ascending LINE3D_ID, so
// segment k of the file is the k-th line of the model), then the 3D points as bare vertices; numbers
// with 17 significant digits (read back bit-exactly).
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/line_map.h"

namespace plucker {
namespace formats {

std::string LineMapObj(const LineMapFile& map);
Status ReadLineMapObj(const std::string& path, LineMapFile* map);

}  // namespace formats
}  // namespace plucker
