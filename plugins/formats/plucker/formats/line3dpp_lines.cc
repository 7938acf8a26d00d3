#include "plucker/formats/line3dpp_lines.h"

#include <string_view>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace formats {

Status ReadLine3DppText(const std::string& path, LineMapFile* map) {
  LineMapFile result;
  return colmap::internal::CatchFormatErrors(path, [&] {
    colmap::internal::TextFile file(path);
    std::string_view text;
    int lines = 0;
    while (file.NextDataLine(&text)) {
      const colmap::internal::Fields fields(file, text);
      const char* kColumns = "N, N × (P1X P1Y P1Z P2X P2Y P2Z), M, M × (CAM_ID SEG_ID X1 Y1 X2 Y2)";
      fields.RequireAtLeast(1, kColumns);
      const uint64_t n = fields.Unsigned(0, "N (3D segments)", 1u << 20);
      if (n == 0) fields.Fail("N = 0: a line without 3D segments");
      const size_t m_field = 1 + 6 * n;
      fields.RequireAtLeast(m_field + 1, kColumns);
      const uint64_t m = fields.Unsigned(m_field, "M (2D supports)", 1u << 20);
      fields.RequireExactly(m_field + 1 + 6 * m, kColumns);
      for (size_t k = 0; k < m; ++k) {
        const size_t f = m_field + 1 + 6 * k;
        fields.Unsigned(f, "CAM_ID", UINT32_MAX);
        fields.Unsigned(f + 1, "SEG_ID", UINT32_MAX);
        for (size_t c = 0; c < 4; ++c) fields.Double(f + 2 + c, "2D endpoint");
      }
      for (size_t s = 0; s < n; ++s) {
        const size_t f = 1 + 6 * s;
        LineMapSegment segment;
        segment.id = result.segments.size() + 1;
        segment.p1 = {fields.Double(f, "P1X"), fields.Double(f + 1, "P1Y"), fields.Double(f + 2, "P1Z")};
        segment.p2 = {fields.Double(f + 3, "P2X"), fields.Double(f + 4, "P2Y"), fields.Double(f + 5, "P2Z")};
        if (segment.p1 == segment.p2) fields.Fail("3D segment " + std::to_string(s + 1) + ": its endpoints coincide");
        segment.track_length = static_cast<int>(m);
        result.segments.push_back(segment);
      }
      ++lines;
    }
    if (result.segments.empty()) throw colmap::internal::FormatError(path + ": no 3D lines");
    result.notes.push_back(std::to_string(lines) + " Line3D++ lines as " + std::to_string(result.segments.size()) +
                           " segments; 2D supports not kept (Line3D++'s view ids and pixels)");
    *map = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
