#include "plucker/opencv/image_header.h"

#include <cctype>

namespace plucker::opencv {

namespace {

uint32_t BigEndian32(const std::string& b, size_t at) {
  return (uint32_t{static_cast<uint8_t>(b[at])} << 24) | (uint32_t{static_cast<uint8_t>(b[at + 1])} << 16) |
         (uint32_t{static_cast<uint8_t>(b[at + 2])} << 8) | uint32_t{static_cast<uint8_t>(b[at + 3])};
}
uint32_t BigEndian16(const std::string& b, size_t at) {
  return (uint32_t{static_cast<uint8_t>(b[at])} << 8) | uint32_t{static_cast<uint8_t>(b[at + 1])};
}
int64_t LittleEndianSigned32(const std::string& b, size_t at) {
  const uint32_t u = uint32_t{static_cast<uint8_t>(b[at])} | (uint32_t{static_cast<uint8_t>(b[at + 1])} << 8) |
                     (uint32_t{static_cast<uint8_t>(b[at + 2])} << 16) |
                     (uint32_t{static_cast<uint8_t>(b[at + 3])} << 24);
  return static_cast<int32_t>(u);
}
uint32_t LittleEndian16(const std::string& b, size_t at) {
  return uint32_t{static_cast<uint8_t>(b[at])} | (uint32_t{static_cast<uint8_t>(b[at + 1])} << 8);
}

HeaderResult Malformed(const std::string& what, std::string* error) {
  *error = what;
  return HeaderResult::kMalformed;
}

HeaderResult ParsePng(const std::string& b, ImageHeader* h, std::string* error) {
  h->format = "PNG";
  if (b.size() < 33 || b.compare(12, 4, "IHDR") != 0) return Malformed("a PNG without its IHDR header", error);
  h->width = BigEndian32(b, 16);
  h->height = BigEndian32(b, 20);
  // Chunks: length, type, data, CRC; the image is whole when IEND is reached inside the file.
  size_t at = 8;
  while (at + 8 <= b.size()) {
    const uint64_t length = BigEndian32(b, at);
    if (b.compare(at + 4, 4, "IEND") == 0) return HeaderResult::kParsed;
    at += 12 + length;
  }
  h->truncated = true;
  h->why = "the PNG ends before its IEND chunk";
  return HeaderResult::kParsed;
}

bool IsStartOfFrame(uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

HeaderResult ParseJpeg(const std::string& b, ImageHeader* h, std::string* error) {
  h->format = "JPEG";
  bool have_frame = false;
  size_t at = 2;
  while (true) {
    while (at < b.size() && static_cast<uint8_t>(b[at]) != 0xFF) ++at;  // tolerate junk between segments
    while (at < b.size() && static_cast<uint8_t>(b[at]) == 0xFF) ++at;  // fill bytes
    if (at >= b.size()) break;
    const uint8_t marker = static_cast<uint8_t>(b[at++]);
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (marker == 0xD9) break;                                                             // EOI before any scan
    if (at + 2 > b.size()) break;
    const size_t length = BigEndian16(b, at);
    if (length < 2) return Malformed("a JPEG segment of length " + std::to_string(length), error);
    if (IsStartOfFrame(marker) && !have_frame) {
      if (length < 7 || at + 7 > b.size()) return Malformed("a JPEG frame header cut short", error);
      h->height = BigEndian16(b, at + 3);
      h->width = BigEndian16(b, at + 5);
      have_frame = true;
    }
    if (marker == 0xDA) {
      if (!have_frame) return Malformed("a JPEG scan before any frame header", error);
      // Entropy-coded data never holds FF D9 (0xFF is stuffed as FF 00, restarts are FF D0–D7), so the
      // first FF D9 after the first scan is the end of the image.
      if (b.find("\xFF\xD9", at + length) == std::string::npos) {
        h->truncated = true;
        h->why = "the JPEG has no end-of-image marker after its image data";
      }
      return HeaderResult::kParsed;
    }
    at += length;
  }
  if (!have_frame) return Malformed("a JPEG without a frame header (SOF)", error);
  h->truncated = true;
  h->why = "the JPEG ends before its image data";
  return HeaderResult::kParsed;
}

// The next whitespace-separated decimal of a PNM header ('#' comments skipped); false when none.
bool NextPnmNumber(const std::string& b, size_t* at, uint64_t* value) {
  while (*at < b.size()) {
    const char c = b[*at];
    if (c == '#') {
      while (*at < b.size() && b[*at] != '\n' && b[*at] != '\r') ++*at;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++*at;
    } else {
      break;
    }
  }
  if (*at >= b.size() || !std::isdigit(static_cast<unsigned char>(b[*at]))) return false;
  *value = 0;
  // At most 2^40: far above any size or maxval (and so the product of two sizes cannot overflow).
  constexpr uint64_t kMax = uint64_t{1} << 40;
  for (; *at < b.size() && std::isdigit(static_cast<unsigned char>(b[*at])); ++*at) {
    const uint64_t digit = static_cast<uint64_t>(b[*at] - '0');
    if (*value > (kMax - digit) / 10) return false;
    *value = *value * 10 + digit;
  }
  return true;
}

HeaderResult ParsePnm(const std::string& b, ImageHeader* h, std::string* error) {
  h->format = "PNM";
  const char kind = b[1];
  size_t at = 2;
  uint64_t maxval = 1;
  if (!NextPnmNumber(b, &at, &h->width) || !NextPnmNumber(b, &at, &h->height) ||
      (kind != '1' && kind != '4' && !NextPnmNumber(b, &at, &maxval))) {
    return Malformed(std::string("a P") + kind + " header without its width, height and maximum value", error);
  }
  if (kind < '4' || maxval == 0 || maxval > 65535) return HeaderResult::kParsed;  // ASCII rasters: OpenCV checks
  // Binary: one whitespace byte, then the raster.
  const uint64_t bytes_per_sample = maxval > 255 ? 2 : 1;
  const uint64_t row = kind == '4' ? (h->width + 7) / 8 : h->width * (kind == '6' ? 3 : 1) * bytes_per_sample;
  const uint64_t available = b.size() > at + 1 ? b.size() - at - 1 : 0;
  if (h->height != 0 && row > available / h->height) {
    h->truncated = true;
    h->why = "the file holds " + std::to_string(available) + " bytes of a raster of " + std::to_string(row) + " x " +
             std::to_string(h->height);
  }
  return HeaderResult::kParsed;
}

HeaderResult ParseBmp(const std::string& b, ImageHeader* h, std::string* error) {
  h->format = "BMP";
  if (b.size() < 26) return Malformed("a BMP header cut short", error);
  const int64_t info_size = LittleEndianSigned32(b, 14);
  if (info_size == 12) {  // OS/2 BITMAPCOREHEADER
    h->width = LittleEndian16(b, 18);
    h->height = LittleEndian16(b, 20);
    return HeaderResult::kParsed;
  }
  const int64_t width = LittleEndianSigned32(b, 18), height = LittleEndianSigned32(b, 22);
  if (info_size < 40 || width < 0) return Malformed("a BMP with an unknown header", error);
  h->width = static_cast<uint64_t>(width);
  h->height = static_cast<uint64_t>(height < 0 ? -height : height);  // negative: stored top-down
  return HeaderResult::kParsed;
}

}  // namespace

HeaderResult ParseImageHeader(const std::string& bytes, ImageHeader* header, std::string* error) {
  *header = ImageHeader{};
  const std::string& b = bytes;
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1A\n", 8) == 0) return ParsePng(b, header, error);
  if (b.size() >= 3 && b.compare(0, 3, "\xFF\xD8\xFF") == 0) return ParseJpeg(b, header, error);
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' && std::isspace(static_cast<unsigned char>(b[2]))) {
    return ParsePnm(b, header, error);
  }
  if (b.size() >= 2 && b.compare(0, 2, "BM") == 0) return ParseBmp(b, header, error);
  return HeaderResult::kUnknownFormat;
}

}  // namespace plucker::opencv
