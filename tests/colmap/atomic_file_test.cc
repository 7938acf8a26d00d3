#include "plucker/colmap/io/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

size_t NumFiles(const std::string& directory) {
  size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) n += entry.is_regular_file() ? 1 : 0;
  return n;
}

TEST(AtomicFile, ReplacesFilesAndLeavesNoTemporaries) {
  const ScratchDirectory dir;
  WriteFile(dir.File("a"), "old");
  WriteFile(dir.File("stale"), "x");
  const Status status = WriteFilesAtomically({{dir.File("a"), "new a"}, {dir.File("b"), std::string("b\0b", 3)}},
                                             {dir.File("stale"), dir.File("never-existed")});
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(ReadFile(dir.File("a")), "new a");
  EXPECT_EQ(ReadFile(dir.File("b")), std::string("b\0b", 3));
  EXPECT_FALSE(std::filesystem::exists(dir.File("stale")));
  EXPECT_EQ(NumFiles(dir.path()), 2u);
}

// If one file cannot be written, none is replaced and the temporaries are cleaned up.
TEST(AtomicFile, FailureLeavesDestinationsAsTheyWere) {
  const ScratchDirectory dir;
  WriteFile(dir.File("a"), "old");
  const Status status =
      WriteFilesAtomically({{dir.File("a"), "new"}, {dir.File("missing-dir/b"), "b"}}, {dir.File("a")});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("missing-dir/b: cannot create temporary file"), std::string::npos)
      << status.message();
  EXPECT_EQ(ReadFile(dir.File("a")), "old");
  EXPECT_EQ(NumFiles(dir.path()), 1u);
}

TEST(AtomicFile, ReadWholeFileNamesMissingFiles) {
  const ScratchDirectory dir;
  std::string contents;
  const Status status = ReadWholeFile(dir.File("nope"), &contents);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("nope: cannot open for reading"), std::string::npos) << status.message();
  WriteFile(dir.File("yes"), "");
  ASSERT_TRUE(ReadWholeFile(dir.File("yes"), &contents).ok());
  EXPECT_EQ(contents, "");
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
