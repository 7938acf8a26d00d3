#include "plucker/colmap/io/io_util.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "plucker/colmap/io/atomic_file.h"

namespace plucker {
namespace colmap {
namespace internal {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

std::string Quoted(std::string_view s) {
  constexpr size_t kMaxShown = 40;
  std::string shown(s.substr(0, kMaxShown));
  if (s.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

std::string ReadOrThrow(const std::string& path) {
  std::string contents;
  const Status status = ReadWholeFile(path, &contents);
  if (!status.ok()) throw FormatError(status.message());
  return contents;
}

}  // namespace

// ---- Text ----------------------------------------------------------------------------------------

TextFile::TextFile(std::string path) : path_(std::move(path)), contents_(ReadOrThrow(path_)) {}

bool TextFile::NextLine(std::string_view* line) {
  if (position_ >= contents_.size()) return false;
  size_t end = contents_.find('\n', position_);
  if (end == std::string::npos) end = contents_.size();
  std::string_view view(contents_.data() + position_, end - position_);
  if (!view.empty() && view.back() == '\r') view.remove_suffix(1);
  position_ = end + 1;
  ++line_number_;
  *line = view;
  return true;
}

bool TextFile::NextDataLine(std::string_view* line) {
  std::string_view candidate;
  while (NextLine(&candidate)) {
    const std::string_view trimmed = Trim(candidate);
    if (trimmed.empty() || trimmed.front() == '#') continue;
    *line = candidate;
    return true;
  }
  return false;
}

void TextFile::Fail(const std::string& message) const {
  throw FormatError(path_ + ":" + std::to_string(line_number_) + ": " + message);
}

Fields::Fields(const TextFile& file, std::string_view line) : file_(file) {
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) fields_.push_back(line.substr(start, i - start));
  }
}

void Fields::RequireAtLeast(size_t n, const char* columns) const {
  if (fields_.size() < n) {
    Fail("expected at least " + std::to_string(n) + " fields (" + columns + "), found " +
         std::to_string(fields_.size()));
  }
}

void Fields::RequireExactly(size_t n, const char* columns) const {
  if (fields_.size() != n) {
    Fail("expected " + std::to_string(n) + " fields (" + columns + "), found " + std::to_string(fields_.size()));
  }
}

double Fields::Double(size_t i, const char* name) const {
  const std::string_view field = fields_.at(i);
  double value = 0.0;
  const char* begin = field.data();
  const char* end = begin + field.size();
  // from_chars does not take a leading '+', which some writers emit.
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || ptr != end) {
    Fail(std::string(name) + " (field " + std::to_string(i + 1) + "): " + Quoted(field) + " is not a number");
  }
  if (!std::isfinite(value)) {
    Fail(std::string(name) + " (field " + std::to_string(i + 1) + "): " + Quoted(field) + " is not finite");
  }
  return value;
}

uint64_t Fields::Unsigned(size_t i, const char* name, uint64_t max) const {
  const std::string_view field = fields_.at(i);
  uint64_t value = 0;
  const auto [ptr, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error == std::errc::result_out_of_range ||
      (error == std::errc() && ptr == field.data() + field.size() && value > max)) {
    Fail(std::string(name) + " (field " + std::to_string(i + 1) + "): " + Quoted(field) + " is out of range (max " +
         std::to_string(max) + ")");
  }
  if (error != std::errc() || ptr != field.data() + field.size()) {
    Fail(std::string(name) + " (field " + std::to_string(i + 1) + "): " + Quoted(field) +
         " is not a non-negative integer");
  }
  return value;
}

uint64_t Fields::IdOrNone(size_t i, const char* name, uint64_t max, uint64_t none) const {
  if (fields_.at(i) == "-1") return none;
  const uint64_t value = Unsigned(i, name, max);
  if (value == none) Fail(std::string(name) + " (field " + std::to_string(i + 1) + "): reserved value");
  return value;
}

void AppendDouble(double value, std::string* out) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  out->append(buffer, result.ptr);
}

void AppendUnsigned(uint64_t value, std::string* out) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

bool IsSingleField(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (IsSpace(c) || c == '\0') return false;
  }
  return true;
}

std::string SiblingPath(const std::string& path, const std::string& file_name) {
  return (std::filesystem::path(path).parent_path() / file_name).string();
}

// ---- Binary --------------------------------------------------------------------------------------

BinaryFile::BinaryFile(std::string path) : path_(std::move(path)), contents_(ReadOrThrow(path_)) {}

const char* BinaryFile::Bytes(size_t n, const char* what) {
  if (remaining() < n) {
    Fail(std::string("file ends inside ") + what + " (needs " + std::to_string(n) + " bytes, " +
         std::to_string(remaining()) + " left)");
  }
  const char* p = contents_.data() + offset_;
  offset_ += n;
  return p;
}

uint32_t BinaryFile::U32(const char* what) {
  const unsigned char* p = reinterpret_cast<const unsigned char*>(Bytes(4, what));
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

uint64_t BinaryFile::U64(const char* what) {
  const unsigned char* p = reinterpret_cast<const unsigned char*>(Bytes(8, what));
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = value << 8 | p[i];
  return value;
}

double BinaryFile::FiniteDouble(const char* what) {
  const size_t start = offset_;
  const uint64_t bits = U64(what);
  double value;
  static_assert(sizeof(value) == sizeof(bits), "IEEE-754 binary64 expected");
  std::memcpy(&value, &bits, sizeof(value));
  if (!std::isfinite(value)) FailAt(start, std::string(what) + " is not finite");
  return value;
}

std::string BinaryFile::NulTerminatedString(const char* what) {
  const size_t end = contents_.find('\0', offset_);
  if (end == std::string::npos) Fail(std::string("file ends inside ") + what + " (no NUL terminator)");
  std::string value = contents_.substr(offset_, end - offset_);
  offset_ = end + 1;
  return value;
}

void BinaryFile::CheckCount(uint64_t count, uint64_t min_record_bytes, const char* what) const {
  if (min_record_bytes > 0 && count > remaining() / min_record_bytes) {
    Fail(std::string("count of ") + what + " " + std::to_string(count) + " needs at least " +
         std::to_string(min_record_bytes) + " bytes each, but only " + std::to_string(remaining()) +
         " bytes are left (truncated or corrupt file)");
  }
}

void BinaryFile::FailAt(size_t offset, const std::string& message) const {
  throw FormatError(path_ + ": byte offset " + std::to_string(offset) + ": " + message);
}

void AppendU8(uint8_t value, std::string* out) { out->push_back(static_cast<char>(value)); }

void AppendU32(uint32_t value, std::string* out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void AppendI32(int32_t value, std::string* out) { AppendU32(static_cast<uint32_t>(value), out); }

void AppendU64(uint64_t value, std::string* out) {
  for (int i = 0; i < 8; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

void AppendDoubleBinary(double value, std::string* out) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  AppendU64(bits, out);
}

}  // namespace internal
}  // namespace colmap
}  // namespace plucker
