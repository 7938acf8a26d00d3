#include "plucker/colmap/io/segment_samples_text.h"

#include <map>
#include <vector>

#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

using internal::AppendDouble;
using internal::AppendUnsigned;
using internal::Fields;
using internal::kMaxU32;
using internal::TextFile;

using SamplesBySegment = std::map<std::pair<image_t, segment_t>, std::vector<Eigen::Vector2d>>;

void ParseSegmentSamples(TextFile& file, const Reconstruction& model, SamplesBySegment* samples) {
  std::string_view line;
  while (file.NextDataLine(&line)) {
    const Fields fields(file, line);
    fields.RequireAtLeast(3, "IMAGE_ID, SEGMENT_ID, NUM_SAMPLES, SAMPLES[] as (X, Y)");
    const image_t image_id = static_cast<image_t>(fields.Unsigned(0, "IMAGE_ID", kMaxU32));
    const segment_t segment_id = static_cast<segment_t>(fields.Unsigned(1, "SEGMENT_ID", kMaxU32));
    const uint64_t count = fields.Unsigned(2, "NUM_SAMPLES", kMaxSegmentSamples);
    const std::string what = "segment " + std::to_string(segment_id) + " of image " + std::to_string(image_id);
    if (count == 0) fields.Fail(what + ": NUM_SAMPLES must be at least 1 (a segment without samples has no row)");
    if (fields.size() != 3 + 2 * count) {
      fields.Fail(what + ": NUM_SAMPLES " + std::to_string(count) + " needs " + std::to_string(2 * count) +
                  " coordinates, found " + std::to_string(fields.size() - 3));
    }
    if (model.segments2D.count({image_id, segment_id}) == 0) fields.Fail(what + " is not in the model's lines2D");
    std::vector<Eigen::Vector2d>& points = (*samples)[{image_id, segment_id}];
    if (!points.empty()) fields.Fail(what + " is listed twice");
    points.reserve(count);
    for (size_t k = 0; k < count; ++k)
      points.emplace_back(fields.Double(3 + 2 * k, "X"), fields.Double(4 + 2 * k, "Y"));
  }
}

}  // namespace

bool HasSegmentSamples(const Reconstruction& reconstruction) {
  for (const auto& [key, segment] : reconstruction.segments2D) {
    if (!segment.samples.empty()) return true;
  }
  return false;
}

std::string SegmentSamplesText(const Reconstruction& reconstruction) {
  size_t rows = 0;
  for (const auto& [key, segment] : reconstruction.segments2D) rows += segment.samples.empty() ? 0 : 1;
  std::string out;
  out += "# Edge samples of 2D line segments, one line of data per segment that has any:\n";
  out += "#   IMAGE_ID, SEGMENT_ID, NUM_SAMPLES, SAMPLES[] as (X, Y)\n";
  out += "# Points of the segment's edge strictly between its endpoints, in order from (X1, Y1) of\n";
  out += "# lines2D.txt, in pixels as there.\n";
  out += "# Number of segments with samples: ";
  AppendUnsigned(rows, &out);
  out += "\n";
  for (const auto& [key, segment] : reconstruction.segments2D) {
    if (segment.samples.empty()) continue;
    AppendUnsigned(key.first, &out);
    out += " ";
    AppendUnsigned(key.second, &out);
    out += " ";
    AppendUnsigned(segment.samples.size(), &out);
    for (const Eigen::Vector2d& p : segment.samples) {
      out += " ";
      AppendDouble(p.x(), &out);
      out += " ";
      AppendDouble(p.y(), &out);
    }
    out += "\n";
  }
  return out;
}

Status ReadSegmentSamplesText(const std::string& path, Reconstruction* reconstruction) {
  SamplesBySegment samples;
  const Status status = internal::CatchFormatErrors(path, [&] {
    TextFile file(path);
    ParseSegmentSamples(file, *reconstruction, &samples);
  });
  if (!status.ok()) return status;
  for (auto& [key, points] : samples) reconstruction->segments2D.at(key).samples = std::move(points);
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
