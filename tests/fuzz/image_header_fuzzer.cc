// libFuzzer harness: the image header parser every command reads images through (image_header.h) before
// OpenCV sees a byte. Whatever the bytes, it returns (never crashes, reads nothing out of bounds), and
// a parsed header names its format; sizes are what the header's fields can hold.
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "plucker/opencv/image_header.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker::opencv;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  ImageHeader header;
  std::string error;
  const HeaderResult result = ParseImageHeader(bytes, &header, &error);
  if (result == HeaderResult::kMalformed) plucker::fuzz::Require(!error.empty(), "a malformed header says why");
  if (result != HeaderResult::kParsed) return 0;
  plucker::fuzz::Require(!header.format.empty(), "a parsed header names its format");
  if (header.format == "JPEG") {
    plucker::fuzz::Require(header.width <= 65535 && header.height <= 65535, "JPEG sizes are 16-bit");
  }
  plucker::fuzz::Require(header.width <= (uint64_t{1} << 41) && header.height <= (uint64_t{1} << 41),
                         "sizes are what a header field holds");
  plucker::fuzz::Require(!header.truncated || !header.why.empty(), "a truncated image says how it was seen");
  return 0;
}
