#pragma once

// Dense ground truth for evaluating a line map (`plucker evaluate --reference-points CLOUD` /
// `--reference-mesh MESH`, LIMAP's protocol): a point cloud or a triangle mesh in a PLY or OBJ file
// (surface_ply.h, surface_obj.h). Like the line map readers (line_map.h), every reader checks what the
// format requires and returns a Status whose message names the file and the line (text) or byte offset
// (binary) and the element at fault; it never reads a NaN or an infinity. Coordinates are kept as read,
// in the file's own frame and units.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/base/status.h"

namespace plucker {
namespace formats {

struct SurfaceFile {
  std::vector<Eigen::Vector3d> vertices;
  // 0-based corner indices into `vertices`, each below vertices.size(). A polygon of k > 3 corners
  // v0 … v(k−1) is read as the fan (v0, vi, vi+1), i = 1 … k − 2 (noted). Degenerate faces (a repeated
  // corner) are kept: they are the segment or point they span.
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::string> notes;  // what was read but not kept, for the user
};

// By the file name's extension, ".ply" or ".obj" (any case); fails naming the file for any other. A
// file with no vertex fails; one without faces reads (a cloud).
Status ReadSurfaceFile(const std::string& path, SurfaceFile* surface);

}  // namespace formats
}  // namespace plucker
