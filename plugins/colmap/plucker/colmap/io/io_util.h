#pragma once

// Internal to plucker: parsing and formatting shared by the text and binary readers/writers of
// plucker_colmap, and by the line map readers of plucker_formats and plucker_vgg (.l3d), so that
// every reader reports bad input the same way (file:line).
// The parsers throw FormatError, which the public functions turn into a Status at their boundary; a
// FormatError's message already names the file and the line or byte offset.

#include <cstdint>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "plucker/base/status.h"

namespace plucker {
namespace colmap {
namespace internal {

// The largest values the text readers accept for 32- and 64-bit ids and counts.
constexpr uint64_t kMaxU32 = std::numeric_limits<uint32_t>::max();
constexpr uint64_t kMaxU64 = std::numeric_limits<uint64_t>::max();

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `body`, turning a FormatError (or an allocation failure) into an error Status.
template <typename Body>
Status CatchFormatErrors(const std::string& path, Body&& body) {
  try {
    body();
  } catch (const FormatError& error) {
    return Status::Error(error.what());
  } catch (const std::bad_alloc&) {
    return Status::Error(path + ": out of memory");
  }
  return Status::Ok();
}

// ---- Text ----------------------------------------------------------------------------------------

// A text file split into lines, with 1-based line numbers for messages. Handles \n and \r\n.
class TextFile {
 public:
  // Throws FormatError if the file cannot be read.
  explicit TextFile(std::string path);

  const std::string& path() const { return path_; }
  // The next line that is neither empty (after trimming) nor a '#' comment. False at the end.
  bool NextDataLine(std::string_view* line);
  // The next line whatever it holds. False at the end.
  bool NextLine(std::string_view* line);
  int line_number() const { return line_number_; }
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  std::string path_;
  std::string contents_;
  size_t position_ = 0;
  int line_number_ = 0;
};

// Whitespace-separated fields of one line, with strict number parsing (the whole field, finite).
class Fields {
 public:
  Fields(const TextFile& file, std::string_view line);

  size_t size() const { return fields_.size(); }
  std::string_view operator[](size_t i) const { return fields_[i]; }
  // Fails unless there are at least `n` fields.
  void RequireAtLeast(size_t n, const char* columns) const;
  void RequireExactly(size_t n, const char* columns) const;

  double Double(size_t i, const char* name) const;
  // An unsigned integer no larger than `max`.
  uint64_t Unsigned(size_t i, const char* name, uint64_t max) const;
  // An id field where -1 means "none": returns `none` for -1.
  uint64_t IdOrNone(size_t i, const char* name, uint64_t max, uint64_t none) const;
  [[noreturn]] void Fail(const std::string& message) const { file_.Fail(message); }

 private:
  const TextFile& file_;
  std::vector<std::string_view> fields_;
};

// Shortest text that reads back to exactly `value` is not what COLMAP writes; COLMAP writes 17
// significant digits (ostream precision 17, i.e. printf "%.17g"). We do the same, so our text files
// look like COLMAP's and round-trip bit-exactly.
void AppendDouble(double value, std::string* out);
void AppendUnsigned(uint64_t value, std::string* out);

// True if `s` is non-empty and contains no whitespace or NUL (safe as a text-format field).
bool IsSingleField(const std::string& s);

// `file_name` in the directory of `path` (for messages about a file's companions).
std::string SiblingPath(const std::string& path, const std::string& file_name);

// ---- Binary --------------------------------------------------------------------------------------

// Little-endian reader over a whole file in memory. Every read checks the remaining size first, and
// counts from the file are checked against the remaining size before anything is allocated for them.
class BinaryFile {
 public:
  explicit BinaryFile(std::string path);  // throws FormatError if the file cannot be read

  const std::string& path() const { return path_; }
  size_t offset() const { return offset_; }
  size_t remaining() const { return contents_.size() - offset_; }
  bool AtEnd() const { return offset_ == contents_.size(); }

  uint8_t U8(const char* what) { return static_cast<uint8_t>(Bytes(1, what)[0]); }
  uint32_t U32(const char* what);
  int32_t I32(const char* what) { return static_cast<int32_t>(U32(what)); }
  uint64_t U64(const char* what);
  // A double that must be finite.
  double FiniteDouble(const char* what);
  // Characters up to a NUL terminator (consumed, not returned).
  std::string NulTerminatedString(const char* what);
  // Fails unless `count` records of at least `min_record_bytes` each fit in the rest of the file.
  void CheckCount(uint64_t count, uint64_t min_record_bytes, const char* what) const;
  [[noreturn]] void Fail(const std::string& message) const { FailAt(offset_, message); }
  [[noreturn]] void FailAt(size_t offset, const std::string& message) const;

 private:
  const char* Bytes(size_t n, const char* what);

  std::string path_;
  std::string contents_;
  size_t offset_ = 0;
};

void AppendU8(uint8_t value, std::string* out);
void AppendU32(uint32_t value, std::string* out);
void AppendI32(int32_t value, std::string* out);
void AppendU64(uint64_t value, std::string* out);
void AppendDoubleBinary(double value, std::string* out);

}  // namespace internal
}  // namespace colmap
}  // namespace plucker
