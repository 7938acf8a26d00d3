#include "plucker/formats/surface_obj.h"

#include <limits>
#include <map>
#include <string_view>

#include "plucker/colmap/io/io_util.h"
#include "plucker/formats/obj_vertex_index.h"

namespace plucker {
namespace formats {

namespace {

using colmap::internal::AppendDouble;
using colmap::internal::Fields;
using colmap::internal::FormatError;
using colmap::internal::TextFile;

}  // namespace

std::string SurfaceObj(const SurfaceFile& surface) {
  std::string out = surface.triangles.empty() ? "# plucker point cloud (OBJ): " : "# plucker triangle mesh (OBJ): ";
  out += std::to_string(surface.vertices.size()) + " vertices";
  out += surface.triangles.empty() ? "\n" : ", " + std::to_string(surface.triangles.size()) + " triangles\n";
  for (const Eigen::Vector3d& v : surface.vertices) {
    out += "v ";
    AppendDouble(v.x(), &out);
    out += ' ';
    AppendDouble(v.y(), &out);
    out += ' ';
    AppendDouble(v.z(), &out);
    out += '\n';
  }
  for (const Eigen::Vector3i& t : surface.triangles) {
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  }
  return out;
}

Status ReadSurfaceObj(const std::string& path, SurfaceFile* surface) {
  SurfaceFile result;
  return colmap::internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    struct Pending {
      long corners[3];
      int line;
    };
    std::vector<Pending> triangles;
    std::map<std::string, int> skipped;
    int fanned = 0;
    std::string_view text;
    while (file.NextDataLine(&text)) {
      const Fields fields(file, text);
      const std::string_view keyword = fields[0];
      if (keyword == "v") {
        fields.RequireAtLeast(4, "v X Y Z");
        if (result.vertices.size() >= static_cast<size_t>(std::numeric_limits<int>::max())) {
          fields.Fail("more vertices than a mesh's int indices reach (2147483647)");
        }
        result.vertices.emplace_back(fields.Double(1, "X"), fields.Double(2, "Y"), fields.Double(3, "Z"));
      } else if (keyword == "f") {
        fields.RequireAtLeast(4, "f I J K [...]");
        const long so_far = static_cast<long>(result.vertices.size());
        const long first = internal::ObjVertexIndex(fields, 1, so_far);
        long previous = internal::ObjVertexIndex(fields, 2, so_far);
        for (size_t i = 3; i < fields.size(); ++i) {
          const long next = internal::ObjVertexIndex(fields, i, so_far);
          triangles.push_back({{first, previous, next}, file.line_number()});
          previous = next;
        }
        if (fields.size() > 4) ++fanned;
      } else {
        ++skipped[std::string(keyword)];
      }
    }
    if (result.vertices.empty()) throw FormatError(path + ": no vertices ('v'): no points");
    result.triangles.reserve(triangles.size());
    for (const Pending& t : triangles) {
      for (long v : t.corners) {
        if (v >= static_cast<long>(result.vertices.size())) {
          throw FormatError(path + ":" + std::to_string(t.line) + ": vertex " + std::to_string(v + 1) +
                            " does not exist (the file has " + std::to_string(result.vertices.size()) +
                            " vertices: truncated?)");
        }
      }
      result.triangles.emplace_back(static_cast<int>(t.corners[0]), static_cast<int>(t.corners[1]),
                                    static_cast<int>(t.corners[2]));
    }
    if (fanned > 0) {
      result.notes.push_back(std::to_string(fanned) + " face" + (fanned == 1 ? "" : "s") +
                             " with more than 3 corners split into triangles");
    }
    for (const auto& [keyword, count] : skipped) {
      result.notes.push_back(std::to_string(count) + " '" + keyword + "' element" + (count == 1 ? "" : "s") +
                             " skipped");
    }
    *surface = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
