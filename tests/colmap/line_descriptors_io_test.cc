#include "plucker/colmap/io/line_descriptors_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "plucker/colmap/io/reconstruction_io.h"
#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

LineDescriptors RandomDescriptors(const Reconstruction& model, unsigned seed) {
  std::mt19937 rng(seed);
  LineDescriptors descriptors;
  for (const auto& [key, segment] : model.segments2D) {
    LineDescriptor& d = descriptors[key.first][key.second];
    for (uint8_t& byte : d) byte = static_cast<uint8_t>(rng());
  }
  return descriptors;
}

// Two images with segments (ids out of order in the map's construction), one image without.
Reconstruction SmallModel() {
  Reconstruction model;
  model.cameras[1] = Camera{1, PinholeCameraModel::kModelId, 640, 480, {500.0, 500.0, 320.0, 240.0}};
  for (image_t id : {2u, 4u, 9u}) {
    Image image;
    image.image_id = id;
    image.name = "im" + std::to_string(id) + ".png";
    image.camera_id = 1;
    model.images[id] = image;
  }
  for (const auto& [image_id, segment_id] : std::vector<std::pair<image_t, segment_t>>{{2, 5}, {9, 0}, {2, 1}}) {
    LineSegment2D segment;
    segment.image_id = image_id;
    segment.segment_id = segment_id;
    segment.p1 = {1.0, 2.0};
    segment.p2 = {30.0, 40.0};
    model.segments2D[{image_id, segment_id}] = segment;
  }
  return model;
}

LineDescriptor Filled(uint8_t first) {
  LineDescriptor d;
  for (size_t i = 0; i < d.size(); ++i) d[i] = static_cast<uint8_t>(first + i);
  return d;
}

void AppendLe(uint64_t value, int bytes, std::string* out) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

std::string Header(uint64_t num_records) {
  std::string out = "PLKLBD2D";
  AppendLe(1, 4, &out);
  AppendLe(32, 4, &out);
  AppendLe(num_records, 8, &out);
  return out;
}

void AppendRecord(image_t image_id, const std::vector<LineDescriptor>& descriptors, std::string* out,
                  uint64_t count_override = ~0ull) {
  AppendLe(image_id, 4, out);
  AppendLe(count_override != ~0ull ? count_override : descriptors.size(), 8, out);
  for (const LineDescriptor& d : descriptors) out->append(reinterpret_cast<const char*>(d.data()), d.size());
}

Status ReadBytes(const ScratchDirectory& dir, const std::string& bytes, const Reconstruction& model,
                 LineDescriptors* descriptors) {
  WriteFile(dir.File(kLineDescriptorsFileName), bytes);
  return ReadLineDescriptorsBinary(dir.File(kLineDescriptorsFileName), model, descriptors);
}

void ExpectErrorContains(const Status& status, const std::string& text) {
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find(text), std::string::npos) << status.message();
}

TEST(LineDescriptorsIo, RoundTripIsBitExact) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  const LineDescriptors descriptors = RandomDescriptors(model, 3);
  const std::string path = dir.File(kLineDescriptorsFileName);
  ASSERT_TRUE(WriteLineDescriptorsBinary(path, model, descriptors).ok());
  LineDescriptors read;
  const Status status = ReadLineDescriptorsBinary(path, model, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(read, descriptors);
  std::string again;
  ASSERT_TRUE(LineDescriptorsBinary(model, read, &again).ok());
  EXPECT_EQ(again, ReadFile(path));
}

// The layout written out by hand: descriptors follow ascending SEGMENT_ID within ascending IMAGE_ID,
// and an image without segments has no record.
TEST(LineDescriptorsIo, LayoutIsTheDocumentedOne) {
  const Reconstruction model = SmallModel();
  LineDescriptors descriptors;
  descriptors[2][5] = Filled(50);
  descriptors[2][1] = Filled(10);
  descriptors[9][0] = Filled(90);
  std::string expected = Header(2);
  AppendRecord(2, {Filled(10), Filled(50)}, &expected);
  AppendRecord(9, {Filled(90)}, &expected);
  std::string bytes;
  ASSERT_TRUE(LineDescriptorsBinary(model, descriptors, &bytes).ok());
  EXPECT_EQ(bytes, expected);
  EXPECT_EQ(bytes.size(), 24u + 2 * 12 + 3 * 32);
}

TEST(LineDescriptorsIo, ReaderTakesRecordsInAnyOrderAndEmptyRecords) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  std::string bytes = Header(3);
  AppendRecord(9, {Filled(90)}, &bytes);
  AppendRecord(4, {}, &bytes);  // image 4 has no segments: count 0 is consistent
  AppendRecord(2, {Filled(10), Filled(50)}, &bytes);
  LineDescriptors read;
  const Status status = ReadBytes(dir, bytes, model, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read.at(2).at(1), Filled(10));
  EXPECT_EQ(read.at(2).at(5), Filled(50));
  EXPECT_EQ(read.at(9).at(0), Filled(90));
}

TEST(LineDescriptorsIo, RefusesABadHeader) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  std::string good = Header(2);
  AppendRecord(2, {Filled(10), Filled(50)}, &good);
  AppendRecord(9, {Filled(90)}, &good);
  LineDescriptors read;
  read[7][7] = Filled(7);
  const LineDescriptors before = read;

  std::string bytes = good;
  bytes[3] = 'x';
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "byte offset 0: not a plucker line descriptor file");
  bytes = good;
  bytes[8] = 2;
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "byte offset 8: version 2 (this plucker reads version 1)");
  bytes = good;
  bytes[12] = 16;
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "byte offset 12: descriptors of 16 bytes (expected 32");
  ExpectErrorContains(ReadBytes(dir, "PLK", model, &read), "file ends inside magic");
  EXPECT_EQ(read, before);  // untouched on failure
  ExpectErrorContains(ReadLineDescriptorsBinary(dir.File("absent.bin"), model, &read), "absent.bin: cannot open");
}

// Every truncation of a valid file is refused with a message, never read past the end.
TEST(LineDescriptorsIo, RefusesEveryTruncation) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  std::string good = Header(2);
  AppendRecord(2, {Filled(10), Filled(50)}, &good);
  AppendRecord(9, {Filled(90)}, &good);
  LineDescriptors read;
  for (size_t n = 0; n < good.size(); ++n) {
    const Status status = ReadBytes(dir, good.substr(0, n), model, &read);
    EXPECT_FALSE(status.ok()) << n;
    EXPECT_NE(status.message().find("byte offset"), std::string::npos) << status.message();
  }
  EXPECT_TRUE(ReadBytes(dir, good, model, &read).ok());
}

TEST(LineDescriptorsIo, RefusesCountsLargerThanTheFile) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  LineDescriptors read;
  std::string bytes = Header(1ull << 60);
  AppendRecord(2, {Filled(10), Filled(50)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read),
                      "byte offset 24: count of image records 1152921504606846976 needs at least 12 bytes each");
  // A count that matches the model but not the file: caught before the descriptors are read.
  bytes = Header(2);
  AppendRecord(9, {Filled(90)}, &bytes);
  AppendRecord(2, {Filled(10)}, &bytes, 2);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read),
                      "count of descriptors 2 needs at least 32 bytes each, but only 32 bytes are left");
}

TEST(LineDescriptorsIo, NamesTheImageThatDoesNotMatchLines2D) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  LineDescriptors read;

  std::string bytes = Header(2);
  AppendRecord(2, {Filled(10)}, &bytes);
  AppendRecord(9, {Filled(90)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read),
                      "byte offset 24: image 2: 1 descriptors, but lines2D.txt holds 2 segments of that image");

  bytes = Header(3);
  AppendRecord(2, {Filled(10), Filled(50)}, &bytes);
  AppendRecord(9, {Filled(90)}, &bytes);
  AppendRecord(4, {Filled(40)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read),
                      "image 4: 1 descriptors, but lines2D.txt holds 0 segments of that image");

  bytes = Header(2);
  AppendRecord(2, {Filled(10), Filled(50)}, &bytes);
  AppendRecord(77, {Filled(90)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "byte offset 100: image 77 is not in the model's images");

  bytes = Header(2);
  AppendRecord(9, {Filled(90)}, &bytes);
  AppendRecord(9, {Filled(90)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "byte offset 68: image 9 has a second record");

  bytes = Header(1);
  AppendRecord(9, {Filled(90)}, &bytes);
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read),
                      "image 2 has 2 segments in lines2D.txt but no record in this file");

  bytes = Header(2);
  AppendRecord(2, {Filled(10), Filled(50)}, &bytes);
  AppendRecord(9, {Filled(90)}, &bytes);
  bytes += "xyz";
  ExpectErrorContains(ReadBytes(dir, bytes, model, &read), "3 unexpected bytes after the last record");
}

TEST(LineDescriptorsIo, WriterRefusesDescriptorsThatDoNotMatchTheSegments) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  LineDescriptors descriptors;
  descriptors[2][5] = Filled(50);
  descriptors[9][0] = Filled(90);
  ExpectErrorContains(CheckLineDescriptors(model, descriptors), "segment 1 of image 2 has no descriptor");
  descriptors[2][1] = Filled(10);
  EXPECT_TRUE(CheckLineDescriptors(model, descriptors).ok());
  descriptors[9][3] = Filled(93);
  ExpectErrorContains(CheckLineDescriptors(model, descriptors),
                      "a descriptor is given for segment 3 of image 9, which is not in the model's segments");
  const std::string path = dir.File(kLineDescriptorsFileName);
  ExpectErrorContains(WriteLineDescriptorsBinary(path, model, descriptors), "refusing to write");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(LineDescriptorsIo, WriteModelWritesDescriptorsOrDeletesStaleOnes) {
  const ScratchDirectory dir;
  const Reconstruction model = SmallModel();
  const LineDescriptors descriptors = RandomDescriptors(model, 5);
  const std::string out = dir.File("model");
  ASSERT_TRUE(WriteModel(out, model, ModelFormat::kText, &descriptors).ok());
  Reconstruction read_model;
  ASSERT_TRUE(ReadModel(out, &read_model).ok());
  LineDescriptors read;
  const Status status = ReadLineDescriptorsBinary(out + "/" + kLineDescriptorsFileName, read_model, &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(read, descriptors);

  // Descriptors that do not fit: nothing is written (not even the model files).
  LineDescriptors wrong = descriptors;
  wrong.erase(9);
  const std::string out2 = dir.File("model2");
  ExpectErrorContains(WriteModel(out2, model, ModelFormat::kText, &wrong), "segment 0 of image 9 has no descriptor");
  EXPECT_FALSE(std::filesystem::exists(out2 + "/cameras.txt"));

  // Rewriting the model without descriptors removes the old file, which described the old segments;
  // so with line_matches.txt, written with the model as an extra file of the unit.
  ASSERT_TRUE(WriteModel(out, model, ModelFormat::kText, &descriptors, {{"line_matches.txt", "# matches\n"}}).ok());
  EXPECT_TRUE(std::filesystem::exists(out + "/line_matches.txt"));
  ASSERT_TRUE(WriteModel(out, model, ModelFormat::kBinary).ok());
  EXPECT_FALSE(std::filesystem::exists(out + "/" + kLineDescriptorsFileName));
  EXPECT_FALSE(std::filesystem::exists(out + "/line_matches.txt"));
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
