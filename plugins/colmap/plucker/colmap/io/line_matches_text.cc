#include "plucker/colmap/io/line_matches_text.h"

#include <cmath>
#include <limits>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

using internal::AppendDouble;
using internal::AppendUnsigned;
using internal::Fields;
using internal::kMaxU32;
using internal::kMaxU64;
using internal::TextFile;

void AppendSigned(int64_t value, std::string* out) {
  if (value < 0) {
    *out += "-";
    AppendUnsigned(static_cast<uint64_t>(-value), out);
  } else {
    AppendUnsigned(static_cast<uint64_t>(value), out);
  }
}

void ParseLineMatches(TextFile& file, const Reconstruction& model, LineMatches* matches) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    fields.RequireExactly(10,
                          "IMAGE_ID1, SEGMENT_ID1, IMAGE_ID2, SEGMENT_ID2, SCORE, SUPPORT_VIEWS, OVERLAP, "
                          "PLANE_ANGLE_DEG, DESCRIPTOR_DISTANCE, LINE3D_ID");
    LineMatch match;
    match.image_id1 = static_cast<image_t>(fields.Unsigned(0, "IMAGE_ID1", kMaxU32));
    match.segment_id1 = static_cast<segment_t>(fields.Unsigned(1, "SEGMENT_ID1", kMaxU32));
    match.image_id2 = static_cast<image_t>(fields.Unsigned(2, "IMAGE_ID2", kMaxU32));
    match.segment_id2 = static_cast<segment_t>(fields.Unsigned(3, "SEGMENT_ID2", kMaxU32));
    match.score = fields.Double(4, "SCORE");
    match.support_views = static_cast<int>(fields.Unsigned(5, "SUPPORT_VIEWS", kMaxU32 >> 1));
    match.overlap = fields.Double(6, "OVERLAP");
    match.plane_angle_deg = fields.Double(7, "PLANE_ANGLE_DEG");
    const uint64_t distance = fields.IdOrNone(8, "DESCRIPTOR_DISTANCE", 256, kMaxU64);
    match.descriptor_distance = distance == kMaxU64 ? -1 : static_cast<int>(distance);
    match.line3D_id = fields.IdOrNone(9, "LINE3D_ID", kMaxU64, kInvalidLine3DId);
    if (match.image_id1 >= match.image_id2) fields.Fail("IMAGE_ID1 must be less than IMAGE_ID2");
    for (const auto& [image_id, segment_id] :
         {std::make_pair(match.image_id1, match.segment_id1), std::make_pair(match.image_id2, match.segment_id2)}) {
      if (model.segments2D.count({image_id, segment_id}) == 0) {
        fields.Fail("segment " + std::to_string(segment_id) + " of image " + std::to_string(image_id) +
                    " is not in the model's lines2D");
      }
    }
    if (match.score < 0.0 || match.overlap < 0.0 || match.overlap > 1.0) {
      fields.Fail("SCORE must be non-negative and OVERLAP in [0, 1]");
    }
    matches->push_back(match);
  }
}

}  // namespace

std::string LineMatchesText(const LineMatches& matches) {
  std::string out;
  out += "# Accepted pairwise 2D segment matches (plucker match-lines), one line of data per match:\n";
  out += "#   IMAGE_ID1, SEGMENT_ID1, IMAGE_ID2, SEGMENT_ID2, SCORE, SUPPORT_VIEWS, OVERLAP, PLANE_ANGLE_DEG,\n";
  out += "#   DESCRIPTOR_DISTANCE, LINE3D_ID\n";
  out += "# SCORE: third-view support, the sum over other views of the best supporting segment's similarity\n";
  out += "#   (0..1 per view); SUPPORT_VIEWS: the number of views that support the match.\n";
  out += "# OVERLAP: symmetric epipolar overlap ratio (0..1). PLANE_ANGLE_DEG: smallest angle between a\n";
  out += "#   viewing ray of one segment's endpoints and the other's back-projected plane (degrees).\n";
  out += "# DESCRIPTOR_DISTANCE: LBD Hamming distance (0..256), -1 without descriptors.\n";
  out += "# LINE3D_ID: the track both segments are in (the LINE3D_ID of lines2D.txt), -1 when the track\n";
  out += "#   builder refused the match or its track was dropped.\n";
  out += "# Number of matches: ";
  AppendUnsigned(matches.size(), &out);
  out += "\n";
  for (const LineMatch& m : matches) {
    AppendUnsigned(m.image_id1, &out);
    out += " ";
    AppendUnsigned(m.segment_id1, &out);
    out += " ";
    AppendUnsigned(m.image_id2, &out);
    out += " ";
    AppendUnsigned(m.segment_id2, &out);
    out += " ";
    AppendDouble(m.score, &out);
    out += " ";
    AppendSigned(m.support_views, &out);
    out += " ";
    AppendDouble(m.overlap, &out);
    out += " ";
    AppendDouble(m.plane_angle_deg, &out);
    out += " ";
    AppendSigned(m.descriptor_distance, &out);
    out += " ";
    if (m.line3D_id == kInvalidLine3DId) {
      out += "-1";
    } else {
      AppendUnsigned(m.line3D_id, &out);
    }
    out += "\n";
  }
  return out;
}

Status WriteLineMatches(const std::string& directory, const LineMatches& matches) {
  for (const LineMatch& m : matches) {
    if (!std::isfinite(m.score) || !std::isfinite(m.overlap) || !std::isfinite(m.plane_angle_deg)) {
      return Status::Error(directory + "/" + kLineMatchesFileName + ": match between segment " +
                           std::to_string(m.segment_id1) + " of image " + std::to_string(m.image_id1) +
                           " and segment " + std::to_string(m.segment_id2) + " of image " +
                           std::to_string(m.image_id2) + " has a non-finite value; nothing written");
    }
  }
  return WriteFilesAtomically({{directory + "/" + kLineMatchesFileName, LineMatchesText(matches)}});
}

Status ReadLineMatches(const std::string& path, const Reconstruction& model, LineMatches* matches) {
  LineMatches read;
  const Status status = internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseLineMatches(file, model, &read);
  });
  if (status.ok()) *matches = std::move(read);
  return status;
}

}  // namespace colmap
}  // namespace plucker
