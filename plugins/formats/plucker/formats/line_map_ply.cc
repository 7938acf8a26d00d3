#include "plucker/formats/line_map_ply.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"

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

// ---- Header ----------------------------------------------------------------------------------------

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ParseType(std::string_view name, Type* type) {
  static const std::map<std::string_view, Type> kTypes = {
      {"char", Type::kInt8},     {"int8", Type::kInt8},       {"uchar", Type::kUint8},    {"uint8", Type::kUint8},
      {"short", Type::kInt16},   {"int16", Type::kInt16},     {"ushort", Type::kUint16},  {"uint16", Type::kUint16},
      {"int", Type::kInt32},     {"int32", Type::kInt32},     {"uint", Type::kUint32},    {"uint32", Type::kUint32},
      {"float", Type::kFloat32}, {"float32", Type::kFloat32}, {"double", Type::kFloat64}, {"float64", Type::kFloat64}};
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) return false;
  *type = it->second;
  return true;
}

size_t Size(Type type) {
  switch (type) {
    case Type::kInt8:
    case Type::kUint8: return 1;
    case Type::kInt16:
    case Type::kUint16: return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
  }
  return 1;
}

bool IsInteger(Type type) { return type != Type::kFloat32 && type != Type::kFloat64; }

struct Property {
  std::string name;
  Type type = Type::kFloat64;
  bool is_list = false;
  Type count_type = Type::kUint8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  int Find(const std::string& property_name) const {
    for (size_t i = 0; i < properties.size(); ++i) {
      if (properties[i].name == property_name) return static_cast<int>(i);
    }
    return -1;
  }
};

std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// ---- Body ------------------------------------------------------------------------------------------

// Values of the body, ASCII or binary little-endian, with positions for messages.
class Body {
 public:
  Body(const std::string& path, const std::string& contents, size_t start, int start_line, bool binary)
      : path_(path), contents_(contents), position_(start), line_(start_line), binary_(binary) {}

  double Value(Type type, const std::string& what) { return binary_ ? Binary(type, what) : Ascii(type, what); }
  // ASCII messages name the line of the last value read (or the first body line).
  [[noreturn]] void Fail(const std::string& message) const {
    throw FormatError(path_ +
                      (binary_ ? ": byte offset " + std::to_string(position_) : ":" + std::to_string(value_line_)) +
                      ": " + message);
  }
  // Nothing but whitespace left (ASCII) / no bytes left (binary).
  bool AtEnd() {
    if (binary_) return position_ == contents_.size();
    SkipSpace();
    value_line_ = line_;  // where the extra data is, if any
    return position_ == contents_.size();
  }

 private:
  void SkipSpace() {
    while (position_ < contents_.size() && std::strchr(" \t\r\n", contents_[position_]) &&
           contents_[position_] != '\0') {
      if (contents_[position_] == '\n') ++line_;
      ++position_;
    }
  }
  double Ascii(Type type, const std::string& what) {
    SkipSpace();
    if (position_ == contents_.size()) Fail("file ends inside " + what + " (truncated?)");
    const size_t start = position_;
    value_line_ = line_;
    while (position_ < contents_.size() && !std::strchr(" \t\r\n", contents_[position_])) ++position_;
    const char* begin = contents_.data() + start;
    const char* end = contents_.data() + position_;
    double value = 0.0;
    if (begin != end && *begin == '+') ++begin;
    const auto [ptr, error] = std::from_chars(begin, end, value);
    const std::string token(contents_.data() + start, end - (contents_.data() + start));
    if (error != std::errc() || ptr != end) Fail(what + ": '" + token.substr(0, 40) + "' is not a number");
    if (!std::isfinite(value)) Fail(what + ": '" + token.substr(0, 40) + "' is not finite");
    if (IsInteger(type) && value != std::floor(value)) Fail(what + ": '" + token.substr(0, 40) + "' is not an integer");
    return value;
  }
  double Binary(Type type, const std::string& what) {
    const size_t n = Size(type);
    if (contents_.size() - position_ < n) Fail("file ends inside " + what + " (truncated?)");
    const char* p = contents_.data() + position_;
    double value = 0.0;
    auto load = [&](auto sample) {
      std::memcpy(&sample, p, sizeof(sample));  // little-endian host (x86-64, arm64)
      value = static_cast<double>(sample);
    };
    switch (type) {
      case Type::kInt8: load(int8_t{}); break;
      case Type::kUint8: load(uint8_t{}); break;
      case Type::kInt16: load(int16_t{}); break;
      case Type::kUint16: load(uint16_t{}); break;
      case Type::kInt32: load(int32_t{}); break;
      case Type::kUint32: load(uint32_t{}); break;
      case Type::kFloat32: load(float{}); break;
      case Type::kFloat64: load(double{}); break;
    }
    if (!std::isfinite(value)) Fail(what + " is not finite");
    position_ += n;
    return value;
  }

  const std::string& path_;
  const std::string& contents_;
  size_t position_;
  int line_;
  int value_line_ = line_;
  bool binary_;
};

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
    // Header, line by line.
    size_t position = 0;
    int line_number = 0;
    auto fail = [&](const std::string& message) {
      throw FormatError(path + ":" + std::to_string(line_number) + ": " + message);
    };
    auto next_line = [&](std::string_view* line) {
      if (position >= contents.size()) return false;
      size_t end = contents.find('\n', position);
      if (end == std::string::npos) end = contents.size();
      *line = std::string_view(contents.data() + position, end - position);
      position = end + 1;
      ++line_number;
      return true;
    };
    std::string_view line;
    if (!next_line(&line) || Words(line) != std::vector<std::string_view>{"ply"}) {
      fail("not a PLY file (it must begin with the line 'ply')");
    }
    bool binary = false, have_format = false, ended = false;
    std::vector<Element> elements;
    while (next_line(&line)) {
      const std::vector<std::string_view> words = Words(line);
      if (words.empty()) continue;
      if (words[0] == "comment" || words[0] == "obj_info") continue;
      if (words[0] == "end_header") {
        ended = true;
        break;
      }
      if (words[0] == "format") {
        if (words.size() != 3) fail("expected 'format ascii|binary_little_endian 1.0'");
        if (words[1] == "ascii") binary = false;
        else if (words[1] == "binary_little_endian") binary = true;
        else if (words[1] == "binary_big_endian")
          fail("binary_big_endian PLY is not supported (ascii and binary_little_endian are)");
        else fail("unknown PLY format '" + std::string(words[1]) + "'");
        have_format = true;
      } else if (words[0] == "element") {
        if (words.size() != 3) fail("expected 'element NAME COUNT'");
        Element element;
        element.name = std::string(words[1]);
        const auto [ptr, error] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
        if (error != std::errc() || ptr != words[2].data() + words[2].size()) {
          fail("element count '" + std::string(words[2]) + "' is not a non-negative integer");
        }
        elements.push_back(std::move(element));
      } else if (words[0] == "property") {
        if (elements.empty()) fail("property before any element");
        Property property;
        if (words.size() == 5 && words[1] == "list") {
          property.is_list = true;
          if (!ParseType(words[2], &property.count_type) || !IsInteger(property.count_type)) {
            fail("list count type '" + std::string(words[2]) + "' is not an integer type");
          }
          if (!ParseType(words[3], &property.type)) fail("unknown property type '" + std::string(words[3]) + "'");
          property.name = std::string(words[4]);
        } else if (words.size() == 3) {
          if (!ParseType(words[1], &property.type)) fail("unknown property type '" + std::string(words[1]) + "'");
          property.name = std::string(words[2]);
        } else {
          fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
        }
        elements.back().properties.push_back(std::move(property));
      } else {
        fail("unknown header line '" + std::string(line.substr(0, 40)) + "'");
      }
    }
    if (!ended) fail("the header has no 'end_header' (truncated?)");
    if (!have_format) fail("the header has no 'format' line");

    const Element* vertex_element = nullptr;
    const Element* edge_element = nullptr;
    for (const Element& e : elements) {
      if (e.name == "vertex") vertex_element = &e;
      if (e.name == "edge") edge_element = &e;
    }
    if (!vertex_element || vertex_element->Find("x") < 0 || vertex_element->Find("y") < 0 ||
        vertex_element->Find("z") < 0) {
      throw FormatError(path + ": no 'vertex' element with x, y, z");
    }
    if (!edge_element || edge_element->Find("vertex1") < 0 || edge_element->Find("vertex2") < 0) {
      throw FormatError(path + ": no 'edge' element with vertex1, vertex2: not a line map");
    }
    // Binary: every record needs at least one byte per property, so a count beyond the rest of the file
    // is corrupt (checked before anything is stored for it).
    if (binary) {
      for (const Element& e : elements) {
        if (e.count > contents.size() - std::min(position, contents.size())) {
          throw FormatError(path + ": element " + e.name + " claims " + std::to_string(e.count) +
                            " records, more than the file's remaining bytes (truncated or corrupt)");
        }
      }
    }
    Body body(path, contents, position, line_number + 1, binary);
    std::vector<Eigen::Vector3d> vertices;
    LineMapFile result;
    std::vector<std::pair<uint64_t, uint64_t>> edges;
    for (const Element& e : elements) {
      const int x = e.Find("x"), y = e.Find("y"), z = e.Find("z");
      const int v1 = e.Find("vertex1"), v2 = e.Find("vertex2");
      const int id = e.Find("line3d_id"), track = e.Find("track_length"), error = e.Find("error");
      for (uint64_t r = 0; r < e.count; ++r) {
        std::vector<double> values(e.properties.size(), 0.0);
        for (size_t p = 0; p < e.properties.size(); ++p) {
          const Property& property = e.properties[p];
          const std::string what = e.name + " " + std::to_string(r) + " " + property.name;
          if (property.is_list) {
            const double n = body.Value(property.count_type, what + " count");
            if (n < 0) body.Fail(what + ": negative list count");
            for (double i = 0; i < n; ++i) body.Value(property.type, what);
          } else {
            values[p] = body.Value(property.type, what);
          }
        }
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
    if (!body.AtEnd()) body.Fail("data after the last element (the header's counts are wrong)");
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
