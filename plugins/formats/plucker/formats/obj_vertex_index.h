#pragma once

// Internal to plucker_formats: a vertex reference of a Wavefront OBJ element ('l' in line maps,
// line_map_obj.h; 'f' in meshes, surface_obj.h), shared so that both readers take the same forms and
// name a bad one alike.
#include <string>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace formats {
namespace internal {

// Field `i` of an element line as a 0-based vertex index: "I" (1-based), "-I" (relative: the I-th
// vertex before this line, so -1 is the last one read), "I/T", "I/T/N" or "I//N" (the vertex part is
// taken). Fails (Fields::Fail, naming the file and line) for anything else, for 0, and for a relative
// reference before the first vertex. An index beyond the vertices read so far is returned as it is
// (the caller checks it once the file is read).
long ObjVertexIndex(const colmap::internal::Fields& fields, size_t i, long vertices_so_far);

}  // namespace internal
}  // namespace formats
}  // namespace plucker
