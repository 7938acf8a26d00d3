#pragma once

#include <string>
#include <utility>

namespace plucker {

// Outcome of a model read or write. The functions of this plugin that touch files return one and do
// not throw. On failure the message names the file and the line (text) or byte offset (binary) at
// fault, e.g. "model/cameras.txt:5: unknown camera model 'FISHEYE42'" or
// "model/images.bin: byte offset 1234: file ends inside image 7 (needs 8 bytes, 3 left)".
class Status {
 public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return ok_; }
  const std::string& message() const { return message_; }

 private:
  Status() = default;
  explicit Status(std::string message) : ok_(false), message_(std::move(message)) {}

  bool ok_ = true;
  std::string message_;
};

}  // namespace plucker
