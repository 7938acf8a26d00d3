#include "plucker/formats/limap_tracks.h"

#include <set>
#include <string_view>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace formats {

namespace {

using colmap::internal::Fields;
using colmap::internal::TextFile;

constexpr uint64_t kMaxCount = 1u << 30;

// The next data line, or a failure saying what the file ended inside.
std::string_view Next(TextFile& file, const std::string& inside) {
  std::string_view line;
  if (!file.NextDataLine(&line)) {
    throw colmap::internal::FormatError(file.path() + ": file ends inside " + inside + " (truncated?)");
  }
  return line;
}

Eigen::Vector3d Point(const Fields& fields, const char* what) {
  fields.RequireExactly(3, what);
  return {fields.Double(0, "X"), fields.Double(1, "Y"), fields.Double(2, "Z")};
}

}  // namespace

Status ReadLimapTracks(const std::string& path, LineMapFile* map) {
  LineMapFile result;
  return colmap::internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    const Fields header(file, Next(file, "the header"));
    header.RequireExactly(1, "the number of tracks");
    const uint64_t tracks = header.Unsigned(0, "number of tracks", kMaxCount);
    std::set<colmap::line3D_t> ids;
    for (uint64_t t = 0; t < tracks; ++t) {
      const std::string inside = "track " + std::to_string(t) + " of " + std::to_string(tracks);
      const Fields counts(file, Next(file, inside));
      counts.RequireExactly(3, "TRACK_ID N_LINES N_IMAGES");
      LineMapSegment segment;
      segment.id = counts.Unsigned(0, "TRACK_ID", UINT64_MAX - 1);
      const uint64_t lines = counts.Unsigned(1, "N_LINES", kMaxCount);
      const uint64_t images = counts.Unsigned(2, "N_IMAGES", kMaxCount);
      if (lines == 0 || images == 0 || images > lines) {
        counts.Fail("N_LINES " + std::to_string(lines) + " and N_IMAGES " + std::to_string(images) +
                    " do not make a track (need 1 ≤ N_IMAGES ≤ N_LINES)");
      }
      if (!ids.insert(segment.id).second) counts.Fail("TRACK_ID " + std::to_string(segment.id) + " appears twice");
      segment.p1 = Point(Fields(file, Next(file, inside)), "SX SY SZ");
      segment.p2 = Point(Fields(file, Next(file, inside)), "EX EY EZ");
      if (segment.p1 == segment.p2) file.Fail("the track's start and end coincide: no direction");
      const Fields image_ids(file, Next(file, inside));
      image_ids.RequireExactly(lines, "IMAGE_ID per 2D support (N_LINES of them)");
      std::set<uint64_t> distinct;
      for (size_t i = 0; i < lines; ++i) distinct.insert(image_ids.Unsigned(i, "IMAGE_ID", UINT64_MAX));
      if (distinct.size() != images) {
        image_ids.Fail("the supports are in " + std::to_string(distinct.size()) + " distinct images, N_IMAGES says " +
                       std::to_string(images));
      }
      const Fields line_ids(file, Next(file, inside));
      line_ids.RequireExactly(lines, "LINE_ID per 2D support (N_LINES of them)");
      for (size_t i = 0; i < lines; ++i) line_ids.Unsigned(i, "LINE_ID", UINT64_MAX);
      segment.track_length = static_cast<int>(lines);
      result.segments.push_back(segment);
    }
    std::string_view extra;
    if (file.NextDataLine(&extra)) file.Fail("data after the last of the " + std::to_string(tracks) + " tracks");
    if (result.segments.empty()) throw colmap::internal::FormatError(path + ": no tracks (the file says 0)");
    result.notes.push_back("2D supports not kept (LIMAP's image and segment numbering)");
    *map = std::move(result);
  });
}

}  // namespace formats
}  // namespace plucker
