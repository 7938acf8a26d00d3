#include "plucker/formats/ply_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <string_view>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace formats {
namespace internal {

namespace {

using colmap::internal::FormatError;

bool ParseType(std::string_view name, PlyType* type) {
  static const std::map<std::string_view, PlyType> kTypes = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) return false;
  *type = it->second;
  return true;
}

size_t Size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8: return 1;
    case PlyType::kInt16:
    case PlyType::kUint16: return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 1;
}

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

}  // namespace

bool IsIntegerType(PlyType type) { return type != PlyType::kFloat32 && type != PlyType::kFloat64; }

int PlyElement::Find(const std::string& property_name) const {
  for (size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property_name) return static_cast<int>(i);
  }
  return -1;
}

const PlyElement* PlyHeader::Find(const std::string& name) const {
  for (const PlyElement& e : elements) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

PlyHeader ReadPlyHeader(const std::string& path, const std::string& contents) {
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
  PlyHeader header;
  bool have_format = false, ended = false;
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
      if (words[1] == "ascii") header.binary = false;
      else if (words[1] == "binary_little_endian") header.binary = true;
      else if (words[1] == "binary_big_endian")
        fail("binary_big_endian PLY is not supported (ascii and binary_little_endian are)");
      else fail("unknown PLY format '" + std::string(words[1]) + "'");
      have_format = true;
    } else if (words[0] == "element") {
      if (words.size() != 3) fail("expected 'element NAME COUNT'");
      PlyElement element;
      element.name = std::string(words[1]);
      const auto [ptr, error] = std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
      if (error != std::errc() || ptr != words[2].data() + words[2].size()) {
        fail("element count '" + std::string(words[2]) + "' is not a non-negative integer");
      }
      header.elements.push_back(std::move(element));
    } else if (words[0] == "property") {
      if (header.elements.empty()) fail("property before any element");
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        if (!ParseType(words[2], &property.count_type) || !IsIntegerType(property.count_type)) {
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
      header.elements.back().properties.push_back(std::move(property));
    } else {
      fail("unknown header line '" + std::string(line.substr(0, 40)) + "'");
    }
  }
  if (!ended) fail("the header has no 'end_header' (truncated?)");
  if (!have_format) fail("the header has no 'format' line");
  header.body_start = std::min(position, contents.size());
  header.body_line = line_number + 1;
  if (header.binary) {
    // Every record needs at least one byte per property, so a count beyond the rest of the file is
    // corrupt (refused before anything is stored for it).
    for (const PlyElement& e : header.elements) {
      if (e.count > contents.size() - header.body_start) {
        throw FormatError(path + ": element " + e.name + " claims " + std::to_string(e.count) +
                          " records, more than the file's remaining bytes (truncated or corrupt)");
      }
    }
  }
  return header;
}

PlyBody::PlyBody(const std::string& path, const std::string& contents, const PlyHeader& header)
    : path_(path),
      contents_(contents),
      position_(header.body_start),
      line_(header.body_line),
      value_line_(header.body_line),
      binary_(header.binary) {}

std::string PlyBody::Describe(const Where& where) {
  return where.element->name + " " + std::to_string(where.record) + " " +
         where.element->properties[where.property].name + (where.count ? " count" : "");
}

void PlyBody::Fail(const std::string& message) const {
  throw FormatError(path_ +
                    (binary_ ? ": byte offset " + std::to_string(position_) : ":" + std::to_string(value_line_)) +
                    ": " + message);
}

void PlyBody::ReadRecord(const PlyElement& element, uint64_t record, std::vector<double>* values,
                         std::vector<double>* lists) {
  values->assign(element.properties.size(), 0.0);
  lists->clear();
  for (size_t p = 0; p < element.properties.size(); ++p) {
    const PlyProperty& property = element.properties[p];
    if (!property.is_list) {
      (*values)[p] = Value(property.type, {&element, record, p, false});
      continue;
    }
    const double n = Value(property.count_type, {&element, record, p, true});
    if (n < 0) Fail(Describe({&element, record, p, false}) + ": negative list count");
    (*values)[p] = n;
    for (double i = 0; i < n; ++i) lists->push_back(Value(property.type, {&element, record, p, false}));
  }
}

void PlyBody::ExpectEnd() {
  if (!binary_) {
    SkipSpace();
    value_line_ = line_;  // where the extra data is, if any
  }
  if (position_ != contents_.size()) Fail("data after the last element (the header's counts are wrong)");
}

void PlyBody::SkipSpace() {
  while (position_ < contents_.size() && std::strchr(" \t\r\n", contents_[position_]) && contents_[position_] != '\0') {
    if (contents_[position_] == '\n') ++line_;
    ++position_;
  }
}

double PlyBody::Value(PlyType type, const Where& where) { return binary_ ? Binary(type, where) : Ascii(type, where); }

double PlyBody::Ascii(PlyType type, const Where& where) {
  SkipSpace();
  if (position_ == contents_.size()) Fail("file ends inside " + Describe(where) + " (truncated?)");
  const size_t start = position_;
  value_line_ = line_;
  while (position_ < contents_.size() && !std::strchr(" \t\r\n", contents_[position_])) ++position_;
  const char* begin = contents_.data() + start;
  const char* end = contents_.data() + position_;
  double value = 0.0;
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  auto token = [&] { return std::string(contents_.data() + start, end - (contents_.data() + start)).substr(0, 40); };
  if (error != std::errc() || ptr != end) Fail(Describe(where) + ": '" + token() + "' is not a number");
  if (!std::isfinite(value)) Fail(Describe(where) + ": '" + token() + "' is not finite");
  if (IsIntegerType(type) && value != std::floor(value))
    Fail(Describe(where) + ": '" + token() + "' is not an integer");
  return value;
}

double PlyBody::Binary(PlyType type, const Where& where) {
  const size_t n = Size(type);
  if (contents_.size() - position_ < n) Fail("file ends inside " + Describe(where) + " (truncated?)");
  const char* p = contents_.data() + position_;
  double value = 0.0;
  auto load = [&](auto sample) {
    std::memcpy(&sample, p, sizeof(sample));  // little-endian host (x86-64, arm64)
    value = static_cast<double>(sample);
  };
  switch (type) {
    case PlyType::kInt8: load(int8_t{}); break;
    case PlyType::kUint8: load(uint8_t{}); break;
    case PlyType::kInt16: load(int16_t{}); break;
    case PlyType::kUint16: load(uint16_t{}); break;
    case PlyType::kInt32: load(int32_t{}); break;
    case PlyType::kUint32: load(uint32_t{}); break;
    case PlyType::kFloat32: load(float{}); break;
    case PlyType::kFloat64: load(double{}); break;
  }
  if (!std::isfinite(value)) Fail(Describe(where) + " is not finite");
  position_ += n;
  return value;
}

}  // namespace internal
}  // namespace formats
}  // namespace plucker
