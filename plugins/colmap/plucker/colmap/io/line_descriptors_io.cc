#include "plucker/colmap/io/line_descriptors_io.h"

#include <cstring>
#include <set>

#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/io_util.h"

namespace plucker {
namespace colmap {
namespace {

using internal::BinaryFile;

constexpr char kMagic[8] = {'P', 'L', 'K', 'L', 'B', 'D', '2', 'D'};
constexpr uint64_t kDescriptorBytes = sizeof(LineDescriptor);
constexpr uint64_t kRecordHeaderBytes = 4 + 8;
static_assert(kDescriptorBytes == 32, "LBD descriptors are 256 bits");

// Segments per image, in ascending (image, segment) order as the model's map holds them.
std::map<image_t, uint64_t> SegmentCounts(const Reconstruction& model) {
  std::map<image_t, uint64_t> counts;
  for (const auto& [key, segment] : model.segments2D) ++counts[key.first];
  return counts;
}

std::string SegmentName(image_t image_id, segment_t segment_id) {
  return "segment " + std::to_string(segment_id) + " of image " + std::to_string(image_id);
}

void ParseHeader(BinaryFile& file) {
  std::string magic;
  for (size_t i = 0; i < sizeof(kMagic); ++i) magic.push_back(static_cast<char>(file.U8("magic")));
  if (std::memcmp(magic.data(), kMagic, sizeof(kMagic)) != 0) {
    file.FailAt(0, "not a plucker line descriptor file (magic is not \"PLKLBD2D\")");
  }
  const size_t version_offset = file.offset();
  const uint32_t version = file.U32("version");
  if (version != kLineDescriptorsVersion) {
    file.FailAt(version_offset, "version " + std::to_string(version) + " (this plucker reads version " +
                                    std::to_string(kLineDescriptorsVersion) + ")");
  }
  const size_t size_offset = file.offset();
  const uint32_t descriptor_bytes = file.U32("descriptor size");
  if (descriptor_bytes != kDescriptorBytes) {
    file.FailAt(size_offset, "descriptors of " + std::to_string(descriptor_bytes) + " bytes (expected " +
                                 std::to_string(kDescriptorBytes) + ", LBD)");
  }
}

void ParseRecords(BinaryFile& file, const Reconstruction& model, LineDescriptors* descriptors) {
  const std::map<image_t, uint64_t> counts = SegmentCounts(model);
  const uint64_t num_records = file.U64("number of image records");
  file.CheckCount(num_records, kRecordHeaderBytes, "image records");
  std::set<image_t> seen;
  for (uint64_t r = 0; r < num_records; ++r) {
    const size_t record_offset = file.offset();
    const image_t image_id = file.U32("IMAGE_ID");
    const std::string image = "image " + std::to_string(image_id);
    if (model.images.count(image_id) == 0) file.FailAt(record_offset, image + " is not in the model's images");
    if (!seen.insert(image_id).second) file.FailAt(record_offset, image + " has a second record");
    const uint64_t count = file.U64("descriptor count");
    const auto expected = counts.find(image_id);
    const uint64_t num_segments = expected == counts.end() ? 0 : expected->second;
    if (count != num_segments) {
      file.FailAt(record_offset, image + ": " + std::to_string(count) + " descriptors, but lines2D.txt holds " +
                                     std::to_string(num_segments) + " segments of that image");
    }
    file.CheckCount(count, kDescriptorBytes, "descriptors");
    auto segment = model.segments2D.lower_bound({image_id, 0});
    std::map<segment_t, LineDescriptor>& out = (*descriptors)[image_id];
    for (uint64_t k = 0; k < count; ++k, ++segment) {
      LineDescriptor descriptor;
      for (uint8_t& byte : descriptor) byte = file.U8("descriptor");
      out.emplace_hint(out.end(), segment->first.second, descriptor);
    }
    if (out.empty()) descriptors->erase(image_id);
  }
  if (!file.AtEnd()) file.Fail(std::to_string(file.remaining()) + " unexpected bytes after the last record");
  for (const auto& [image_id, count] : counts) {
    if (seen.count(image_id) == 0) {
      file.Fail("image " + std::to_string(image_id) + " has " + std::to_string(count) +
                " segments in lines2D.txt but no record in this file");
    }
  }
}

}  // namespace

Status CheckLineDescriptors(const Reconstruction& model, const LineDescriptors& descriptors) {
  for (const auto& [key, segment] : model.segments2D) {
    const auto image = descriptors.find(key.first);
    if (image == descriptors.end() || image->second.count(key.second) == 0) {
      return Status::Error(SegmentName(key.first, key.second) + " has no descriptor");
    }
  }
  for (const auto& [image_id, per_segment] : descriptors) {
    for (const auto& [segment_id, descriptor] : per_segment) {
      if (model.segments2D.count({image_id, segment_id}) == 0) {
        return Status::Error("a descriptor is given for " + SegmentName(image_id, segment_id) +
                             ", which is not in the model's segments");
      }
    }
  }
  return Status::Ok();
}

Status LineDescriptorsBinary(const Reconstruction& model, const LineDescriptors& descriptors, std::string* bytes) {
  const Status status = CheckLineDescriptors(model, descriptors);
  if (!status.ok()) return status;
  const std::map<image_t, uint64_t> counts = SegmentCounts(model);
  std::string out(kMagic, sizeof(kMagic));
  internal::AppendU32(kLineDescriptorsVersion, &out);
  internal::AppendU32(static_cast<uint32_t>(kDescriptorBytes), &out);
  internal::AppendU64(counts.size(), &out);
  for (const auto& [image_id, count] : counts) {
    internal::AppendU32(image_id, &out);
    internal::AppendU64(count, &out);
    // Both maps are ordered by SEGMENT_ID and hold the same keys (checked above).
    for (const auto& [segment_id, descriptor] : descriptors.at(image_id)) {
      out.append(reinterpret_cast<const char*>(descriptor.data()), descriptor.size());
    }
  }
  *bytes = std::move(out);
  return Status::Ok();
}

Status ReadLineDescriptorsBinary(const std::string& path, const Reconstruction& model, LineDescriptors* descriptors) {
  LineDescriptors read;
  const Status status = internal::CatchFormatErrors(path, [&] {
    BinaryFile file(path);
    ParseHeader(file);
    ParseRecords(file, model, &read);
  });
  if (!status.ok()) return status;
  *descriptors = std::move(read);
  return Status::Ok();
}

Status WriteLineDescriptorsBinary(const std::string& path, const Reconstruction& model,
                                  const LineDescriptors& descriptors) {
  std::string bytes;
  const Status status = LineDescriptorsBinary(model, descriptors, &bytes);
  if (!status.ok()) return Status::Error(path + ": refusing to write: " + status.message());
  return WriteFilesAtomically({{path, bytes}});
}

}  // namespace colmap
}  // namespace plucker
