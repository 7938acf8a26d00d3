#include "plucker/formats/line_map_obj.h"

#include <map>
#include <string_view>

#include "plucker/colmap/io/io_util.h"
#include "plucker/formats/obj_vertex_index.h"

namespace plucker {
namespace formats {

namespace {

using colmap::internal::AppendDouble;
using colmap::internal::Fields;
using colmap::internal::TextFile;

void AppendVertex(const Eigen::Vector3d& x, std::string* out) {
  *out += "v ";
  AppendDouble(x.x(), out);
  *out += ' ';
  AppendDouble(x.y(), out);
  *out += ' ';
  AppendDouble(x.z(), out);
  *out += '\n';
}

}  // namespace

std::string LineMapObj(const LineMapFile& map) {
  std::string out;
  out += "# plucker line map (OBJ): " + std::to_string(map.segments.size()) +
         " 3D segments, each an 'l' element between its two endpoint vertices (in ascending LINE3D_ID)";
  out += map.points.empty() ? "\n" : ", then " + std::to_string(map.points.size()) + " 3D points as bare vertices\n";
  out += "# coordinates in the model's world frame\n";
  for (const LineMapSegment& s : map.segments) {
    AppendVertex(s.p1, &out);
    AppendVertex(s.p2, &out);
  }
  for (const Eigen::Vector3d& x : map.points) AppendVertex(x, &out);
  for (size_t k = 0; k < map.segments.size(); ++k) {
    out += "l " + std::to_string(2 * k + 1) + " " + std::to_string(2 * k + 2) + "\n";
  }
  return out;
}

Status ReadLineMapObj(const std::string& path, LineMapFile* map) {
  LineMapFile result;
  return colmap::internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    std::vector<Eigen::Vector3d> vertices;
    struct Pending {
      long a, b;
      int line;
    };
    std::vector<Pending> segments;
    std::map<std::string, int> skipped;
    std::string_view text;
    while (file.NextDataLine(&text)) {
      const Fields fields(file, text);
      const std::string_view keyword = fields[0];
      if (keyword == "v") {
        fields.RequireAtLeast(4, "v X Y Z");
        vertices.emplace_back(fields.Double(1, "X"), fields.Double(2, "Y"), fields.Double(3, "Z"));
      } else if (keyword == "l") {
        fields.RequireAtLeast(3, "l I J [K ...]");
        long previous = internal::ObjVertexIndex(fields, 1, static_cast<long>(vertices.size()));
        for (size_t i = 2; i < fields.size(); ++i) {
          const long next = internal::ObjVertexIndex(fields, i, static_cast<long>(vertices.size()));
          segments.push_back({previous, next, file.line_number()});
          previous = next;
        }
      } else {
        ++skipped[std::string(keyword)];
      }
    }
    if (segments.empty()) {
      throw colmap::internal::FormatError(path + ": no line elements ('l'): not a line map" +
                                          (vertices.empty() ? std::string(" (no vertices either)") : std::string()));
    }
    std::vector<char> used(vertices.size(), 0);
    for (const Pending& s : segments) {
      for (long v : {s.a, s.b}) {
        if (v >= static_cast<long>(vertices.size())) {
          throw colmap::internal::FormatError(path + ":" + std::to_string(s.line) + ": vertex " +
                                              std::to_string(v + 1) + " does not exist (the file has " +
                                              std::to_string(vertices.size()) + " vertices: truncated?)");
        }
      }
      if (vertices[s.a] == vertices[s.b]) {
        throw colmap::internal::FormatError(path + ":" + std::to_string(s.line) + ": vertices " +
                                            std::to_string(s.a + 1) + " and " + std::to_string(s.b + 1) +
                                            " coincide: a segment needs two distinct endpoints");
      }
      used[s.a] = used[s.b] = 1;
      LineMapSegment segment;
      segment.id = result.segments.size() + 1;
      segment.p1 = vertices[s.a];
      segment.p2 = vertices[s.b];
      result.segments.push_back(segment);
    }
    for (size_t v = 0; v < vertices.size(); ++v) {
      if (!used[v]) result.points.push_back(vertices[v]);
    }
    for (const auto& [keyword, count] : skipped) {
      result.notes.push_back(std::to_string(count) + " '" + keyword + "' element" + (count == 1 ? "" : "s") +
                             " skipped");
    }
    if (!result.points.empty()) {
      result.notes.push_back(std::to_string(result.points.size()) + " vertices in no 'l' element read as points");
    }
    *map = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
