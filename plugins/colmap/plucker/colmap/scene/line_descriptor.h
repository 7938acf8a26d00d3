#pragma once

#include <array>
#include <cstdint>
#include <map>

#include "plucker/colmap/scene/image.h"
#include "plucker/colmap/scene/line_track.h"

namespace plucker {
namespace colmap {

// The appearance of one 2D segment: an LBD descriptor (Zhang & Koch 2013, OpenCV contrib's
// line_descriptor::BinaryDescriptor), 256 bits as 32 bytes in OpenCV's byte order. Compared by Hamming
// distance (0…256).
using LineDescriptor = std::array<uint8_t, 32>;

// The descriptors of a model's segments, per image and SEGMENT_ID (the keys of
// Reconstruction::segments2D). Stored beside the model as lines2D_descriptors.bin (see
// plucker/colmap/io/line_descriptors_io.h for the file layout).
using LineDescriptors = std::map<image_t, std::map<segment_t, LineDescriptor>>;

// Hamming distance between two descriptors.
inline int HammingDistance(const LineDescriptor& a, const LineDescriptor& b) {
  int bits = 0;
  for (size_t i = 0; i < a.size(); ++i) bits += __builtin_popcount(static_cast<unsigned>(a[i] ^ b[i]));
  return bits;
}

}  // namespace colmap
}  // namespace plucker
