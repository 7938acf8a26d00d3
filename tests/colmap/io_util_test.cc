#include "plucker/colmap/io/io_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace internal {
namespace {

using plucker::colmap::testing::ScratchDirectory;
using plucker::colmap::testing::WriteFile;

std::string Format(double value) {
  std::string out;
  AppendDouble(value, &out);
  return out;
}

TEST(IoUtil, DoublesAreWrittenWith17SignificantDigitsAndReadBackExactly) {
  EXPECT_EQ(Format(0.1), "0.10000000000000001");  // as COLMAP's ostream precision(17)
  EXPECT_EQ(Format(500.0), "500");
  EXPECT_EQ(Format(-0.0), "-0");
  EXPECT_EQ(Format(1e-300), "1e-300");  // printf("%.17g") drops trailing zeros too
  EXPECT_EQ(Format(1.0 / 3.0), "0.33333333333333331");
  const ScratchDirectory dir;
  const double values[] = {
      0.1, -0.0, 1e-300, 4.9406564584124654e-324, std::numeric_limits<double>::max(), 1.0 / 3.0, -123456.78901234567};
  std::string row;
  for (double v : values) row += Format(v) + " ";
  WriteFile(dir.File("row.txt"), row + "\n");
  TextFile file(dir.File("row.txt"));
  std::string_view line;
  ASSERT_TRUE(file.NextDataLine(&line));
  const Fields fields(file, line);
  ASSERT_EQ(fields.size(), std::size(values));
  for (size_t i = 0; i < fields.size(); ++i) {
    const double read = fields.Double(i, "value");
    EXPECT_EQ(std::memcmp(&read, &values[i], sizeof(double)), 0) << fields[i];
  }
}

TEST(IoUtil, FieldParsingIsStrict) {
  const ScratchDirectory dir;
  WriteFile(dir.File("f.txt"), "# comment\n\n   # indented comment\n+1.5 1e999 0x10 12abc -3 4294967296 -1\n");
  TextFile file(dir.File("f.txt"));
  std::string_view line;
  ASSERT_TRUE(file.NextDataLine(&line));
  EXPECT_EQ(file.line_number(), 4);
  const Fields fields(file, line);
  EXPECT_EQ(fields.Double(0, "a"), 1.5);
  EXPECT_THROW(fields.Double(1, "b"), FormatError);  // out of range
  EXPECT_THROW(fields.Double(2, "c"), FormatError);  // hex is not COLMAP's
  EXPECT_THROW(fields.Double(3, "d"), FormatError);
  EXPECT_THROW(fields.Unsigned(4, "e", 100), FormatError);
  EXPECT_THROW(fields.Unsigned(5, "f", std::numeric_limits<uint32_t>::max()), FormatError);
  EXPECT_EQ(fields.IdOrNone(6, "g", 100, 999), 999u);
  try {
    fields.Unsigned(3, "SEGMENT_ID", 100);
    FAIL();
  } catch (const FormatError& error) {
    EXPECT_NE(std::string(error.what()).find("f.txt:4: SEGMENT_ID (field 4): '12abc' is not a non-negative integer"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(file.NextDataLine(&line));
}

TEST(IoUtil, BinaryReadsAreLittleEndianAndBoundsChecked) {
  const ScratchDirectory dir;
  WriteFile(dir.File("b.bin"), std::string("\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c"
                                           "ab\0c",
                                           16));
  BinaryFile file(dir.File("b.bin"));
  EXPECT_EQ(file.U32("a"), 0x04030201u);
  EXPECT_EQ(file.U64("b"), 0x0c0b0a0908070605u);
  EXPECT_EQ(file.NulTerminatedString("name"), "ab");
  EXPECT_EQ(file.offset(), 15u);
  EXPECT_NO_THROW(file.CheckCount(1, 1, "things"));
  EXPECT_THROW(file.CheckCount(2, 1, "things"), FormatError);
  EXPECT_THROW(file.CheckCount(std::numeric_limits<uint64_t>::max(), 8, "things"), FormatError);
  try {
    file.U32("camera_id");
    FAIL();
  } catch (const FormatError& error) {
    EXPECT_NE(
        std::string(error.what()).find("b.bin: byte offset 15: file ends inside camera_id (needs 4 bytes, 1 left)"),
        std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace internal
}  // namespace colmap
}  // namespace plucker
