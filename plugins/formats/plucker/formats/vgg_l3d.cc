#include "plucker/formats/vgg_l3d.h"

#include <string_view>

#include "plucker/colmap/io/io_util.h"

namespace plucker::formats {

Status ReadVggL3d(const std::string& path, formats::LineMapFile* map) {
  formats::LineMapFile result;
  return colmap::internal::CatchFormatErrors(path, [&] {
    colmap::internal::TextFile file(path);
    std::string_view text;
    while (file.NextDataLine(&text)) {
      const colmap::internal::Fields fields(file, text);
      fields.RequireAtLeast(6, "X0 Y0 Z0 X1 Y1 Z1");
      formats::LineMapSegment segment;
      segment.id = result.segments.size() + 1;
      segment.p1 = {fields.Double(0, "X0"), fields.Double(1, "Y0"), fields.Double(2, "Z0")};
      segment.p2 = {fields.Double(3, "X1"), fields.Double(4, "Y1"), fields.Double(5, "Z1")};
      if (segment.p1 == segment.p2) fields.Fail("the segment's endpoints coincide");
      result.segments.push_back(segment);
    }
    if (result.segments.empty()) throw colmap::internal::FormatError(path + ": no segments");
    *map = std::move(result);
  });
}

}  // namespace plucker::formats
