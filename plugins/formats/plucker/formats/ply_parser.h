#pragma once

// Internal to plucker_formats: the PLY (Turk 1994) header and body parser shared by the line map reader
// (line_map_ply.h) and the point cloud and mesh reader (surface_ply.h), so that both read the same
// files the same way and name bad input alike:
//   header  "ply", "format ascii|binary_little_endian 1.0" (binary_big_endian is refused by name),
//           "element NAME COUNT", "property TYPE NAME", "property list COUNT_TYPE TYPE NAME", "comment",
//           "obj_info", "end_header"; types char … double and their int8 … float64 aliases
//   body    records in header order; ASCII values separated by any whitespace (not by line), each the
//           whole token, finite, integral for integer types; binary little-endian of the declared sizes,
//           finite
// Everything throws colmap::internal::FormatError with the file and the line (header, ASCII body) or
// byte offset (binary body) and the element, record and property at fault, e.g.
// "cloud.ply:12: vertex 1 y: 'nan' is not finite", "mesh.ply: byte offset 96: file ends inside face 3
// vertex_indices (truncated?)". Callers run it under colmap::internal::CatchFormatErrors.
#include <cstdint>
#include <string>
#include <vector>

namespace plucker {
namespace formats {
namespace internal {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat64;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
  // The index of the property `name`, or −1.
  int Find(const std::string& property_name) const;
};

struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  size_t body_start = 0;  // byte offset of the first body byte
  int body_line = 1;      // its line number (ASCII)
  // The element `name`, or nullptr.
  const PlyElement* Find(const std::string& name) const;
};

bool IsIntegerType(PlyType type);

// The header of `contents` (the whole file). For a binary body, also checks that every element's
// record count fits in the bytes after the header (a record takes at least a byte per property), so a
// corrupt count is refused before anything is allocated for it.
PlyHeader ReadPlyHeader(const std::string& path, const std::string& contents);

// The body, record by record, in the header's element order.
class PlyBody {
 public:
  PlyBody(const std::string& path, const std::string& contents, const PlyHeader& header);

  // Record `record` of `element`: `values` gets one value per property (a list property: its count),
  // `lists` the entries of the record's list properties, in property order (both resized here, so a
  // caller can reuse them from record to record).
  void ReadRecord(const PlyElement& element, uint64_t record, std::vector<double>* values, std::vector<double>* lists);
  // Fails unless the body has been read to its end (only whitespace left in ASCII, no byte in binary).
  void ExpectEnd();
  // A failure at the current position: "path:LINE: message" (ASCII: the line of the last value read) or
  // "path: byte offset N: message".
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  struct Where {
    const PlyElement* element;
    uint64_t record;
    size_t property;
    bool count;  // the count of a list
  };
  double Value(PlyType type, const Where& where);
  double Ascii(PlyType type, const Where& where);
  double Binary(PlyType type, const Where& where);
  // "vertex 1 y", "face 3 vertex_indices count": for messages, made only when one is.
  static std::string Describe(const Where& where);
  void SkipSpace();

  const std::string& path_;
  const std::string& contents_;
  size_t position_;
  int line_;
  int value_line_;
  bool binary_;
};

}  // namespace internal
}  // namespace formats
}  // namespace plucker
