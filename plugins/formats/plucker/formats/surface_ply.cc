#include "plucker/formats/surface_ply.h"

#include <limits>
#include <map>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"
#include "plucker/formats/ply_parser.h"

namespace plucker {
namespace formats {

namespace {

using colmap::internal::AppendDouble;
using colmap::internal::FormatError;

// The face element's corner list: vertex_indices (the PLY paper's name) or vertex_index (some writers').
int CornerList(const internal::PlyElement& face) {
  const int indices = face.Find("vertex_indices");
  return indices >= 0 ? indices : face.Find("vertex_index");
}

}  // namespace

std::string SurfacePly(const SurfaceFile& surface) {
  std::string out = "ply\nformat ascii 1.0\n";
  out += surface.triangles.empty() ? "comment plucker point cloud\n" : "comment plucker triangle mesh\n";
  out += "element vertex " + std::to_string(surface.vertices.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (!surface.triangles.empty()) {
    out += "element face " + std::to_string(surface.triangles.size()) + "\n";
    out += "property list uchar int vertex_indices\n";
  }
  out += "end_header\n";
  for (const Eigen::Vector3d& v : surface.vertices) {
    AppendDouble(v.x(), &out);
    out += ' ';
    AppendDouble(v.y(), &out);
    out += ' ';
    AppendDouble(v.z(), &out);
    out += '\n';
  }
  for (const Eigen::Vector3i& t : surface.triangles) {
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  }
  return out;
}

Status ReadSurfacePly(const std::string& path, SurfaceFile* surface) {
  std::string contents;
  const Status read = colmap::ReadWholeFile(path, &contents);
  if (!read.ok()) return read;
  return colmap::internal::CatchFormatErrors(path, [&] {
    const internal::PlyHeader header = internal::ReadPlyHeader(path, contents);
    const internal::PlyElement* vertex_element = header.Find("vertex");
    const internal::PlyElement* face_element = header.Find("face");
    if (!vertex_element || vertex_element->Find("x") < 0 || vertex_element->Find("y") < 0 ||
        vertex_element->Find("z") < 0) {
      throw FormatError(path + ": no 'vertex' element with x, y, z");
    }
    for (const char* axis : {"x", "y", "z"}) {
      if (vertex_element->properties[vertex_element->Find(axis)].is_list) {
        throw FormatError(path + ": vertex property " + axis + " is a list, not a number");
      }
    }
    if (vertex_element->count == 0) throw FormatError(path + ": the vertex element is empty: no points");
    int corners = -1;
    if (face_element) {
      corners = CornerList(*face_element);
      if (corners < 0 || !face_element->properties[corners].is_list) {
        throw FormatError(path + ": the face element has no list property vertex_indices (or vertex_index)");
      }
      if (!internal::IsIntegerType(face_element->properties[corners].type)) {
        throw FormatError(path + ": face " + face_element->properties[corners].name +
                          " is a list of floating-point values, not vertex indices");
      }
    }
    if (vertex_element->count > std::numeric_limits<int>::max()) {
      throw FormatError(path + ": " + std::to_string(vertex_element->count) +
                        " vertices: more than a mesh's int indices reach (2147483647)");
    }
    const int x = vertex_element->Find("x"), y = vertex_element->Find("y"), z = vertex_element->Find("z");
    internal::PlyBody body(path, contents, header);
    SurfaceFile result;
    result.vertices.reserve(vertex_element->count);
    std::vector<double> values, lists;
    // The faces as read, checked against the vertex count once every element is read (a face element
    // may come first).
    std::vector<double> face_corners;
    std::vector<std::pair<uint64_t, int>> face_starts;  // (first entry in face_corners, corner count)
    std::map<std::string, uint64_t> skipped;
    for (const internal::PlyElement& e : header.elements) {
      if (&e != vertex_element && &e != face_element) skipped[e.name] += e.count;
      for (uint64_t r = 0; r < e.count; ++r) {
        body.ReadRecord(e, r, &values, &lists);
        if (&e == vertex_element) {
          result.vertices.emplace_back(values[x], values[y], values[z]);
        } else if (&e == face_element) {
          // The corner list's entries, among the record's lists (in property order).
          size_t offset = 0;
          for (int p = 0; p < corners; ++p) {
            if (e.properties[p].is_list) offset += static_cast<size_t>(values[p]);
          }
          const int count = static_cast<int>(std::min<double>(values[corners], std::numeric_limits<int>::max()));
          if (count < 3) {
            body.Fail("face " + std::to_string(r) + " has " + std::to_string(count) + " corner" +
                      (count == 1 ? "" : "s") + "; a face needs 3 or more");
          }
          face_starts.emplace_back(face_corners.size(), count);
          face_corners.insert(face_corners.end(), lists.begin() + offset, lists.begin() + offset + count);
        }
      }
    }
    body.ExpectEnd();
    int fanned = 0;
    for (size_t f = 0; f < face_starts.size(); ++f) {
      const auto [first, count] = face_starts[f];
      for (int k = 0; k < count; ++k) {
        const double v = face_corners[first + k];
        if (v < 0 || v >= static_cast<double>(result.vertices.size())) {
          throw FormatError(path + ": face " + std::to_string(f) + " refers to vertex " +
                            std::to_string(static_cast<long long>(v)) + ", but there are " +
                            std::to_string(result.vertices.size()));
        }
      }
      if (count > 3) ++fanned;
      for (int k = 1; k + 1 < count; ++k) {
        result.triangles.emplace_back(static_cast<int>(face_corners[first]), static_cast<int>(face_corners[first + k]),
                                      static_cast<int>(face_corners[first + k + 1]));
      }
    }
    if (fanned > 0) {
      result.notes.push_back(std::to_string(fanned) + " face" + (fanned == 1 ? "" : "s") +
                             " with more than 3 corners split into triangles");
    }
    for (const auto& [name, count] : skipped) {
      result.notes.push_back(std::to_string(count) + " '" + name + "' record" + (count == 1 ? "" : "s") + " skipped");
    }
    *surface = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
