#include "plucker/colmap/io/reconstruction_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

std::set<std::string> FilesIn(const std::string& directory) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    names.insert(entry.path().filename().string());
  return names;
}

TEST(ReconstructionIo, ParseModelFormat) {
  ModelFormat format;
  ASSERT_TRUE(ParseModelFormat("txt", &format));
  EXPECT_EQ(format, ModelFormat::kText);
  ASSERT_TRUE(ParseModelFormat("bin", &format));
  EXPECT_EQ(format, ModelFormat::kBinary);
  EXPECT_FALSE(ParseModelFormat("TXT", &format));
  EXPECT_FALSE(ParseModelFormat("ply", &format));
}

TEST(ReconstructionIo, WriteReadRoundTripsInBothFormats) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  for (ModelFormat format : {ModelFormat::kText, ModelFormat::kBinary}) {
    const std::string out = dir.File(ModelFormatName(format));
    Status status = WriteModel(out, model, format);
    ASSERT_TRUE(status.ok()) << status.message();
    const std::string ext = ModelFormatName(format);
    EXPECT_EQ(FilesIn(out), (std::set<std::string>{"cameras." + ext, "images." + ext, "points3D." + ext, "lines2D.txt",
                                                   "lines3D.txt"}));
    Reconstruction read;
    ModelReadInfo info;
    status = ReadModel(out, &read, &info);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_EQ(info.format, format);
    EXPECT_TRUE(info.has_line_files);
    EXPECT_FALSE(info.has_rig_or_frame_files);
    EXPECT_TRUE(read == model) << ext;
  }
}

// txt → bin → txt: same text bytes; every camera model survives bit-exactly.
TEST(ReconstructionIo, TextToBinaryToTextIsByteIdentical) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel(11);
  ASSERT_TRUE(WriteModel(dir.File("a"), model, ModelFormat::kText).ok());
  Reconstruction a;
  ASSERT_TRUE(ReadModel(dir.File("a"), &a).ok());
  ASSERT_TRUE(WriteModel(dir.File("b"), a, ModelFormat::kBinary).ok());
  Reconstruction b;
  ASSERT_TRUE(ReadModel(dir.File("b"), &b).ok());
  ASSERT_TRUE(WriteModel(dir.File("c"), b, ModelFormat::kText).ok());
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt", "lines2D.txt", "lines3D.txt"}) {
    EXPECT_EQ(ReadFile(dir.File(std::string("a/") + name)), ReadFile(dir.File(std::string("c/") + name))) << name;
  }
}

// Stale files that COLMAP would prefer or that contradict the poses are gone after a write; no
// temporary files are left.
TEST(ReconstructionIo, WritingRemovesContradictingFiles) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  ASSERT_TRUE(WriteModel(dir.path(), model, ModelFormat::kBinary).ok());
  for (const char* name : {"rigs.txt", "frames.bin", "rigs.bin", "frames.txt"}) WriteFile(dir.File(name), "stale");
  Reconstruction read;
  ModelReadInfo info;
  ASSERT_TRUE(ReadModel(dir.path(), &read, &info).ok());
  EXPECT_TRUE(info.has_rig_or_frame_files);

  Reconstruction moved = model;
  moved.images.begin()->second.cam_from_world.translation.x() += 1.0;
  ASSERT_TRUE(WriteModel(dir.path(), moved, ModelFormat::kText).ok());
  EXPECT_EQ(FilesIn(dir.path()),
            (std::set<std::string>{"cameras.txt", "images.txt", "points3D.txt", "lines2D.txt", "lines3D.txt"}));
  ASSERT_TRUE(ReadModel(dir.path(), &read, &info).ok());
  EXPECT_EQ(info.format, ModelFormat::kText);
  EXPECT_TRUE(read == moved);
}

TEST(ReconstructionIo, InvalidModelIsNotWritten) {
  const ScratchDirectory dir;
  Reconstruction model = testing::MakeModelWithEveryCameraModel();
  model.images.begin()->second.name = "has space.jpg";
  Status status = WriteModel(dir.path(), model, ModelFormat::kText);
  ASSERT_FALSE(status.ok());
  // The image is named, and the format is blamed, not the output directory.
  EXPECT_NE(status.message().find("image " + std::to_string(model.images.begin()->first) +
                                  ": name 'has space.jpg' contains whitespace, which COLMAP's text layout cannot hold"),
            std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("--format bin"), std::string::npos) << status.message();
  EXPECT_TRUE(FilesIn(dir.path()).empty());
  EXPECT_FALSE(CheckWritable(model, ModelFormat::kText).ok());
  // The binary layout holds it (NUL-terminated names), and reads it back.
  ASSERT_TRUE(CheckWritable(model, ModelFormat::kBinary).ok());
  ASSERT_TRUE(WriteModel(dir.File("bin"), model, ModelFormat::kBinary).ok());
  Reconstruction read;
  ASSERT_TRUE(ReadModel(dir.File("bin"), &read).ok());
  EXPECT_EQ(read.images.begin()->second.name, "has space.jpg");

  model = testing::MakeModelWithEveryCameraModel();
  model.cameras.begin()->second.params.pop_back();
  status = WriteModel(dir.path(), model, ModelFormat::kBinary);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("parameters, not"), std::string::npos) << status.message();

  model = testing::MakeModelWithEveryCameraModel();
  model.points3D.begin()->second.xyz.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(WriteModel(dir.path(), model, ModelFormat::kBinary).ok());
  EXPECT_EQ(FilesIn(dir.path()), std::set<std::string>{"bin"});  // only the valid binary model above
}

// A failed read leaves the output untouched and never writes to the input.
TEST(ReconstructionIo, FailedReadChangesNothing) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  ASSERT_TRUE(WriteModel(dir.path(), model, ModelFormat::kText).ok());
  std::string lines3D = ReadFile(dir.File("lines3D.txt"));
  lines3D += "99 0 0 0 0 0 1 0 0 0 0 0 1 0.5 3 999\n";
  WriteFile(dir.File("lines3D.txt"), lines3D);
  const auto before = std::filesystem::last_write_time(dir.File("images.txt"));
  Reconstruction read;
  read.cameras[77] = Camera{77, 0, 1, 1, {1, 0, 0}};
  const Status status = ReadModel(dir.path(), &read);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("lines3D.txt:"), std::string::npos) << status.message();
  EXPECT_EQ(read.cameras.size(), 1u);
  EXPECT_EQ(ReadFile(dir.File("lines3D.txt")), lines3D);
  EXPECT_EQ(std::filesystem::last_write_time(dir.File("images.txt")), before);
}

TEST(ReconstructionIo, LinesAreOptionalAndSegmentsWithoutLinesAreUntriangulatedTracks) {
  const ScratchDirectory dir;
  Reconstruction model = testing::MakeModelWithEveryCameraModel();
  ASSERT_TRUE(WriteModel(dir.path(), model, ModelFormat::kBinary).ok());
  std::filesystem::remove(dir.File("lines2D.txt"));
  std::filesystem::remove(dir.File("lines3D.txt"));
  Reconstruction read;
  ModelReadInfo info;
  ASSERT_TRUE(ReadModel(dir.path(), &read, &info).ok());
  EXPECT_FALSE(info.has_line_files);
  EXPECT_TRUE(read.segments2D.empty());

  // Without lines3D.txt the segments' LINE3D_IDs are tracks still to triangulate: read as such.
  ASSERT_TRUE(WriteModel(dir.path(), model, ModelFormat::kBinary).ok());
  std::filesystem::remove(dir.File("lines3D.txt"));
  const Status status = ReadModel(dir.path(), &read);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_TRUE(read.lines3D.empty());
  EXPECT_EQ(read.segments2D, model.segments2D);
}

// Like COLMAP, a directory holding both layouts is read from the binary files.
TEST(ReconstructionIo, BinaryIsPreferredWhenBothLayoutsArePresent) {
  const ScratchDirectory dir;
  const Reconstruction model = testing::MakeModelWithEveryCameraModel();
  ASSERT_TRUE(WriteModel(dir.File("txt"), testing::MakeModelWithEveryCameraModel(99), ModelFormat::kText).ok());
  ASSERT_TRUE(WriteModel(dir.path(), model, ModelFormat::kBinary).ok());
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt"}) {
    std::filesystem::copy_file(dir.File(std::string("txt/") + name), dir.File(name));
  }
  Reconstruction read;
  ModelReadInfo info;
  ASSERT_TRUE(ReadModel(dir.path(), &read, &info).ok());
  EXPECT_EQ(info.format, ModelFormat::kBinary);
  EXPECT_TRUE(read == model);
}

TEST(ReconstructionIo, NotAModel) {
  const ScratchDirectory dir;
  WriteFile(dir.File("cameras.txt"), "");
  Reconstruction read;
  const Status status = ReadModel(dir.path(), &read);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("not a COLMAP model"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
