#pragma once

// What an encoded image's own bytes say about it before it is decoded: its size, from the header, and
// whether the file is whole. Read first so that a header claiming 100000 × 100000 pixels, a size that
// does not match the camera, or a file cut short is named and skipped without OpenCV allocating or
// decoding anything (image_file.h). Parsed here: PNG (IHDR; whole when its IEND chunk is there), JPEG
// (the first SOFn frame header; whole when an end-of-image marker follows the first scan, so data that
// cameras append after it is allowed), binary and ASCII PNM (P1–P6; binary ones whole when the raster
// is complete) and BMP. Other formats (TIFF, WebP, …) are `kUnknownFormat`: decode them and check the
// decoded size.

#include <cstdint>
#include <string>

namespace plucker::opencv {

struct ImageHeader {
  std::string format;  // "PNG", "JPEG", "PNM", "BMP"
  // 0 when the header leaves it to later data (a JPEG with a DNL marker).
  uint64_t width = 0;
  uint64_t height = 0;
  // The file ends before the image data does (e.g. a download cut off); `why` says how it was seen.
  bool truncated = false;
  std::string why;
};

enum class HeaderResult { kParsed, kUnknownFormat, kMalformed };

// Reads the header of `bytes` (the whole file). kMalformed with `*error` when the signature is one of
// the formats above but the header does not parse.
HeaderResult ParseImageHeader(const std::string& bytes, ImageHeader* header, std::string* error);

}  // namespace plucker::opencv
