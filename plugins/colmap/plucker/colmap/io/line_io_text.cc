#include "plucker/colmap/io/line_io_text.h"

#include <cmath>
#include <limits>
#include <set>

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

void ParseLines2D(TextFile& file, Reconstruction* reconstruction) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    fields.RequireExactly(7, "IMAGE_ID, SEGMENT_ID, X1, Y1, X2, Y2, LINE3D_ID");
    LineSegment2D segment;
    segment.image_id = static_cast<image_t>(fields.Unsigned(0, "IMAGE_ID", kMaxU32));
    segment.segment_id = static_cast<segment_t>(fields.Unsigned(1, "SEGMENT_ID", kMaxU32));
    segment.p1 = {fields.Double(2, "X1"), fields.Double(3, "Y1")};
    segment.p2 = {fields.Double(4, "X2"), fields.Double(5, "Y2")};
    segment.line3D_id = fields.IdOrNone(6, "LINE3D_ID", kMaxU64, kInvalidLine3DId);
    if (reconstruction->images.count(segment.image_id) == 0) {
      fields.Fail("IMAGE_ID " + std::to_string(segment.image_id) + " is not in the model's images");
    }
    if (!reconstruction->segments2D.emplace(std::make_pair(segment.image_id, segment.segment_id), segment).second) {
      fields.Fail("duplicate SEGMENT_ID " + std::to_string(segment.segment_id) + " in image " +
                  std::to_string(segment.image_id));
    }
  }
}

void ParseLines3D(TextFile& file, Reconstruction* reconstruction) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    constexpr const char* kColumns = "LINE3D_ID, MX, MY, MZ, DX, DY, DZ, P1X, P1Y, P1Z, P2X, P2Y, P2Z, ERROR, TRACK[]";
    fields.RequireAtLeast(14, kColumns);
    if ((fields.size() - 14) % 2 != 0) {
      fields.Fail("TRACK[] must be pairs (IMAGE_ID, SEGMENT_ID), found " + std::to_string(fields.size() - 14) +
                  " fields");
    }
    Line3D line3D;
    line3D.line3D_id = fields.Unsigned(0, "LINE3D_ID", kMaxU64 - 1);
    if (reconstruction->lines3D.count(line3D.line3D_id) != 0) {
      fields.Fail("duplicate LINE3D_ID " + std::to_string(line3D.line3D_id));
    }
    Vector6d coords;
    const char* names[6] = {"MX", "MY", "MZ", "DX", "DY", "DZ"};
    for (int k = 0; k < 6; ++k) coords(k) = fields.Double(1 + static_cast<size_t>(k), names[k]);
    if (std::abs(coords.norm() - 1.0) > kPluckerTolerance) {
      std::string norm;
      AppendDouble(coords.norm(), &norm);
      fields.Fail("Plücker coordinates (M; D) must have unit norm, |(M; D)| = " + norm);
    }
    if (std::abs(coords.head<3>().dot(coords.tail<3>())) > kPluckerTolerance) {
      std::string klein;
      AppendDouble(coords.head<3>().dot(coords.tail<3>()), &klein);
      fields.Fail("Plücker coordinates violate the Klein constraint M·D = 0 (M·D = " + klein + ")");
    }
    if (coords.tail<3>().squaredNorm() == 0.0) fields.Fail("direction D is zero (line at infinity)");
    line3D.line = PluckerLine(coords);
    line3D.p1 = {fields.Double(7, "P1X"), fields.Double(8, "P1Y"), fields.Double(9, "P1Z")};
    line3D.p2 = {fields.Double(10, "P2X"), fields.Double(11, "P2Y"), fields.Double(12, "P2Z")};
    line3D.error = fields.Double(13, "ERROR");
    std::set<LineTrackElement> seen;
    for (size_t i = 14; i < fields.size(); i += 2) {
      LineTrackElement element;
      element.image_id = static_cast<image_t>(fields.Unsigned(i, "IMAGE_ID", kMaxU32));
      element.segment_id = static_cast<segment_t>(fields.Unsigned(i + 1, "SEGMENT_ID", kMaxU32));
      const std::string what =
          "track element (" + std::to_string(element.image_id) + ", " + std::to_string(element.segment_id) + ")";
      if (reconstruction->images.count(element.image_id) == 0) {
        fields.Fail(what + ": IMAGE_ID is not in the model's images");
      }
      const auto segment = reconstruction->segments2D.find({element.image_id, element.segment_id});
      if (segment == reconstruction->segments2D.end()) fields.Fail(what + ": no such segment in lines2D");
      if (segment->second.line3D_id != line3D.line3D_id) {
        fields.Fail(what + ": that segment's LINE3D_ID is not " + std::to_string(line3D.line3D_id));
      }
      if (!seen.insert(element).second) fields.Fail(what + ": listed twice");
      line3D.track.push_back(element);
    }
    reconstruction->lines3D.emplace(line3D.line3D_id, std::move(line3D));
  }
}

}  // namespace

Status ReadLines2DText(const std::string& path, Reconstruction* reconstruction) {
  return internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseLines2D(file, reconstruction);
  });
}

Status ReadLines3DText(const std::string& path, Reconstruction* reconstruction) {
  const Status status = internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseLines3D(file, reconstruction);
  });
  if (!status.ok()) return status;
  return internal::CheckSegmentReferences(*reconstruction, internal::SiblingPath(path, "lines2D.txt"), path);
}

std::string Lines2DText(const Reconstruction& reconstruction) {
  std::string out;
  out += "# 2D line segment list with one line of data per segment:\n";
  out += "#   IMAGE_ID, SEGMENT_ID, X1, Y1, X2, Y2, LINE3D_ID\n";
  out += "# Endpoints in pixels, origin at the upper-left image corner (first pixel centre at (0.5, 0.5)).\n";
  out += "# LINE3D_ID = -1: the segment is in no track.\n";
  out += "# Number of segments: ";
  AppendUnsigned(reconstruction.segments2D.size(), &out);
  out += "\n";
  for (const auto& [key, segment] : reconstruction.segments2D) {
    AppendUnsigned(key.first, &out);
    out += " ";
    AppendUnsigned(key.second, &out);
    for (double value : {segment.p1.x(), segment.p1.y(), segment.p2.x(), segment.p2.y()}) {
      out += " ";
      AppendDouble(value, &out);
    }
    out += " ";
    if (segment.HasLine3D()) {
      AppendUnsigned(segment.line3D_id, &out);
    } else {
      out += "-1";
    }
    out += "\n";
  }
  return out;
}

std::string Lines3DText(const Reconstruction& reconstruction) {
  size_t track_sum = 0;
  for (const auto& [id, line3D] : reconstruction.lines3D) track_sum += line3D.track.size();
  const double mean_track_length =
      reconstruction.lines3D.empty() ? 0.0 : static_cast<double>(track_sum) / reconstruction.lines3D.size();
  std::string out;
  out += "# 3D line list with one line of data per line:\n";
  out +=
      "#   LINE3D_ID, MX, MY, MZ, DX, DY, DZ, P1X, P1Y, P1Z, P2X, P2Y, P2Z, ERROR, TRACK[] as (IMAGE_ID, SEGMENT_ID)\n";
  out += "# (M; D): unit-norm Pluecker coordinates of the line (moment, then direction), world frame.\n";
  out += "# P1, P2: endpoints of the 3D segment. ERROR: mean endpoint-to-line reprojection distance in pixels.\n";
  out += "# Number of lines: ";
  AppendUnsigned(reconstruction.lines3D.size(), &out);
  out += ", mean track length: ";
  AppendDouble(mean_track_length, &out);
  out += "\n";
  for (const auto& [id, line3D] : reconstruction.lines3D) {
    AppendUnsigned(id, &out);
    for (int k = 0; k < 6; ++k) {
      out += " ";
      AppendDouble(line3D.line.coords()(k), &out);
    }
    for (const Eigen::Vector3d* p : {&line3D.p1, &line3D.p2}) {
      for (int k = 0; k < 3; ++k) {
        out += " ";
        AppendDouble((*p)(k), &out);
      }
    }
    out += " ";
    AppendDouble(line3D.error, &out);
    for (const LineTrackElement& element : line3D.track) {
      out += " ";
      AppendUnsigned(element.image_id, &out);
      out += " ";
      AppendUnsigned(element.segment_id, &out);
    }
    out += "\n";
  }
  return out;
}

}  // namespace colmap
}  // namespace plucker
