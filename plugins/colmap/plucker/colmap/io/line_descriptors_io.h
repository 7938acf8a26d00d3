#pragma once

// lines2D_descriptors.bin: the LBD descriptors of a model's 2D segments (scene/line_descriptor.h),
// beside lines2D.txt. The file carries no segment ids: its records follow the segments of lines2D.txt,
// so it is only meaningful together with that file, and every read checks that the two agree.
//
// Layout (little-endian, no padding):
//   header   8 bytes  magic "PLKLBD2D"
//            uint32   version (1)
//            uint32   bytes per descriptor (32)
//            uint64   number of image records
//   per image record, in ascending IMAGE_ID order (the writer's order; the reader takes any order):
//            uint32   IMAGE_ID
//            uint64   count: the number of segments of that image in lines2D.txt
//            count × 32 bytes: the descriptors, in ascending SEGMENT_ID order of those segments
// The writer emits one record per image that has at least one segment. The reader also accepts a
// record with count 0 for an image without segments, and refuses: a wrong magic, version or descriptor
// size; a count larger than the rest of the file (checked before anything is allocated); an IMAGE_ID
// that is not in the model or appears twice; a count that differs from the image's number of segments
// in lines2D.txt; an image with segments but no record; trailing bytes. Messages name the file, the
// byte offset and the image, e.g.
//   out/lines2D_descriptors.bin: byte offset 24: image 3: 120 descriptors, but lines2D.txt holds 118 segments of that
//   image

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

constexpr const char* kLineDescriptorsFileName = "lines2D_descriptors.bin";
constexpr uint32_t kLineDescriptorsVersion = 1;

// Ok if `descriptors` holds exactly one descriptor per segment of `model` (and nothing else); else an
// error naming the first segment without a descriptor or the first descriptor without a segment.
Status CheckLineDescriptors(const Reconstruction& model, const LineDescriptors& descriptors);

// The file's bytes. Requires CheckLineDescriptors(model, descriptors).ok() (else: an error, no bytes).
Status LineDescriptorsBinary(const Reconstruction& model, const LineDescriptors& descriptors, std::string* bytes);

// Reads `path` against the segments already in `model` (read lines2D.txt first). Replaces
// `*descriptors` on success, leaves it untouched on failure.
Status ReadLineDescriptorsBinary(const std::string& path, const Reconstruction& model, LineDescriptors* descriptors);

// Writes `path` through a temporary file renamed into place (atomic_file.h).
Status WriteLineDescriptorsBinary(const std::string& path, const Reconstruction& model,
                                  const LineDescriptors& descriptors);

}  // namespace colmap
}  // namespace plucker
