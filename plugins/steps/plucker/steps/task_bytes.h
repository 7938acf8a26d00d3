#pragma once

// The byte layout of map-lines' cluster tasks (map_lines_tasks.h): values appended in a fixed order,
// numbers as their native bytes (a double's 8 bytes, so that a number read back is the number written,
// bit for bit), strings and arrays with their length first. A reader that runs past the end or finds a
// length larger than what is left fails instead of reading garbage; every read after a failure fails.
// Both ends must be the same plucker build (the tasks carry its version and check it).

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace plucker {
namespace steps {

class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "Put writes the value's bytes");
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void PutString(const std::string& text) {
    Put<uint64_t>(text.size());
    bytes_.append(text);
  }
  template <typename T>
  void PutArray(const T* values, size_t count) {
    static_assert(std::is_trivially_copyable_v<T>, "PutArray writes the values' bytes");
    if (count > 0) bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}

  template <typename T>
  bool Get(T* value) {
    static_assert(std::is_trivially_copyable_v<T>, "Get reads the value's bytes");
    return GetArray(value, 1);
  }
  template <typename T>
  bool GetArray(T* values, size_t count) {
    if (!ok_ || count > (bytes_.size() - offset_) / sizeof(T)) return ok_ = false;
    // memcpy's pointers must not be null even for no bytes, and an empty vector's data() may be.
    if (count > 0) std::memcpy(values, bytes_.data() + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
    return true;
  }
  bool GetString(std::string* text) {
    uint64_t size = 0;
    if (!Get(&size) || size > bytes_.size() - offset_) return ok_ = false;
    text->assign(bytes_, offset_, size);
    offset_ += size;
    return true;
  }
  // A count of elements of `element_bytes` each that must fit in what is left (so that a corrupt count
  // cannot make the caller allocate a huge array).
  bool GetCount(size_t element_bytes, uint64_t* count) {
    if (!Get(count) || *count > (bytes_.size() - offset_) / element_bytes) return ok_ = false;
    return true;
  }
  bool ok() const { return ok_; }
  bool AtEnd() const { return ok_ && offset_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  size_t offset_ = 0;
  bool ok_ = true;
};

}  // namespace steps
}  // namespace plucker
