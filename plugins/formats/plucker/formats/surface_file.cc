#include "plucker/formats/surface_file.h"

#include <algorithm>
#include <cctype>

#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"

namespace plucker {
namespace formats {

Status ReadSurfaceFile(const std::string& path, SurfaceFile* surface) {
  const size_t dot = path.rfind('.');
  std::string extension = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".ply") return ReadSurfacePly(path, surface);
  if (extension == ".obj") return ReadSurfaceObj(path, surface);
  return Status::Error(path + ": not a .ply or .obj file (a point cloud or mesh is read from PLY or OBJ)");
}

}  // namespace formats
}  // namespace plucker
