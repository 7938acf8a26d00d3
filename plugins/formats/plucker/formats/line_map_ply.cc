#include "plucker/formats/line_map_ply.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"
#include "plucker/formats/ply_parser.h"

namespace plucker {
namespace formats {

namespace {

// A value as the file gave it (shortest round-trip decimal), for messages.
std::string NumberText(double value) {
  std::string text;
  colmap::internal::AppendDouble(value, &text);
  return text;
}

using colmap::internal::AppendDouble;
using colmap::internal::FormatError;

}  // namespace

Status LineMapPly(const LineMapFile& map, std::string* contents) {
  for (const LineMapSegment& s : map.segments) {
    if (s.id > std::numeric_limits<uint32_t>::max()) {
      return Status::Error("LINE3D_ID " + std::to_string(s.id) + " does not fit a PLY uint (max 4294967295)");
    }
  }
  std::string out = "ply\nformat ascii 1.0\n";
  out += "comment plucker line map: vertices 2k, 2k+1 are the endpoints of 3D segment k (edge k)";
  out += map.points.empty() ? "\n" : "; the 3D points follow them as vertices\n";
  out += "comment coordinates in the model's world frame\n";
  out += "element vertex " + std::to_string(2 * map.segments.size() + map.points.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element edge " + std::to_string(map.segments.size()) + "\n";
  out += "property int vertex1\nproperty int vertex2\n";
  out += "property uint line3d_id\nproperty uint track_length\nproperty double error\nend_header\n";
  auto vertex = [&](const Eigen::Vector3d& x, const char* rgb) {
    AppendDouble(x.x(), &out);
    out += ' ';
    AppendDouble(x.y(), &out);
    out += ' ';
    AppendDouble(x.z(), &out);
    out += rgb;
  };
  for (const LineMapSegment& s : map.segments) {
    vertex(s.p1, " 255 120 0\n");
    vertex(s.p2, " 255 120 0\n");
  }
  for (const Eigen::Vector3d& x : map.points) vertex(x, " 70 130 230\n");
  for (size_t k = 0; k < map.segments.size(); ++k) {
    const LineMapSegment& s = map.segments[k];
    out += std::to_string(2 * k) + " " + std::to_string(2 * k + 1) + " " + std::to_string(s.id) + " " +
           std::to_string(s.track_length) + " ";
    AppendDouble(s.error, &out);
    out += '\n';
  }
  *contents = std::move(out);
  return Status::Ok();
}

Status ReadLineMapPly(const std::string& path, LineMapFile* map) {
  std::string contents;
  const Status read = colmap::ReadWholeFile(path, &contents);
  if (!read.ok()) return read;
  return colmap::internal::CatchFormatErrors(path, [&] {
    const internal::PlyHeader header = internal::ReadPlyHeader(path, contents);
    const internal::PlyElement* vertex_element = header.Find("vertex");
    const internal::PlyElement* edge_element = header.Find("edge");
    if (!vertex_element || vertex_element->Find("x") < 0 || vertex_element->Find("y") < 0 ||
        vertex_element->Find("z") < 0) {
      throw FormatError(path + ": no 'vertex' element with x, y, z");
    }
    if (!edge_element || edge_element->Find("vertex1") < 0 || edge_element->Find("vertex2") < 0) {
      throw FormatError(path + ": no 'edge' element with vertex1, vertex2: not a line map");
    }
    internal::PlyBody body(path, contents, header);
    std::vector<Eigen::Vector3d> vertices;
    LineMapFile result;
    std::vector<std::pair<uint64_t, uint64_t>> edges;
    std::vector<double> values, lists;
    for (const internal::PlyElement& e : header.elements) {
      const int x = e.Find("x"), y = e.Find("y"), z = e.Find("z");
      const int v1 = e.Find("vertex1"), v2 = e.Find("vertex2");
      const int id = e.Find("line3d_id"), track = e.Find("track_length"), error = e.Find("error");
      for (uint64_t r = 0; r < e.count; ++r) {
        body.ReadRecord(e, r, &values, &lists);
        if (&e == vertex_element) {
          vertices.emplace_back(values[x], values[y], values[z]);
        } else if (&e == edge_element) {
          if (values[v1] < 0 || values[v2] < 0) body.Fail("edge " + std::to_string(r) + ": negative vertex index");
          edges.emplace_back(static_cast<uint64_t>(values[v1]), static_cast<uint64_t>(values[v2]));
          LineMapSegment segment;
          // Checked before the conversions (a double beyond an integer's range does not convert).
          if (id >= 0 && !(values[id] >= 0 && values[id] <= 4294967295.0 && values[id] == std::floor(values[id]))) {
            body.Fail("edge " + std::to_string(r) + ": line3d_id " + NumberText(values[id]) +
                      " is not an integer in 0...4294967295");
          }
          if (track >= 0 && !(values[track] >= 0 && values[track] <= 2147483647.0)) {
            body.Fail("edge " + std::to_string(r) + ": track_length " + NumberText(values[track]) +
                      " is not in 0...2147483647");
          }
          segment.id = id >= 0 ? static_cast<colmap::line3D_t>(values[id]) : r + 1;
          segment.track_length = track >= 0 ? static_cast<int>(values[track]) : 0;
          segment.error = error >= 0 ? values[error] : -1.0;
          result.segments.push_back(segment);
        }
      }
    }
    body.ExpectEnd();
    std::vector<char> used(vertices.size(), 0);
    for (size_t k = 0; k < edges.size(); ++k) {
      const auto [a, b] = edges[k];
      if (a >= vertices.size() || b >= vertices.size()) {
        throw FormatError(path + ": edge " + std::to_string(k) + " refers to vertex " + std::to_string(std::max(a, b)) +
                          ", but there are " + std::to_string(vertices.size()));
      }
      if (vertices[a] == vertices[b]) {
        throw FormatError(path + ": edge " + std::to_string(k) + ": its two vertices coincide");
      }
      result.segments[k].p1 = vertices[a];
      result.segments[k].p2 = vertices[b];
      used[a] = used[b] = 1;
    }
    if (edges.empty()) throw FormatError(path + ": the edge element is empty: no 3D segments");
    for (size_t v = 0; v < vertices.size(); ++v) {
      if (!used[v]) result.points.push_back(vertices[v]);
    }
    if (!result.points.empty()) {
      result.notes.push_back(std::to_string(result.points.size()) + " vertices on no edge read as points");
    }
    *map = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
