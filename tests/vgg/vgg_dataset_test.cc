#include "plucker/vgg/vgg_dataset.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plucker/vgg/vgg_import.h"
#include "support/vgg_test_set.h"

namespace plucker::vgg {
namespace {

namespace fs = std::filesystem;

// Model House rewritten in the variant layout of the other VGG sets (Merton, Library, Wadham): camera
// matrices in 2D/, no file-name prefix, views numbered from 001. Both must read the same.
TEST(VggDatasetTest, VariantLayoutReadsLikeTheStandardOne) {
  const std::string dir = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(dir)) GTEST_SKIP() << "VGG data not found at " << dir << " (../shared is absent)";
  std::string error;
  const auto standard = ReadVggDataset(dir, &error);
  ASSERT_TRUE(standard) << error;

  const fs::path variant = fs::temp_directory_path() / ("plucker_vgg_variant_" + std::to_string(::getpid()));
  fs::remove_all(variant);
  fs::create_directories(variant / "2D");
  fs::create_directories(variant / "3D");
  for (size_t v = 0; v < standard->views.size(); ++v) {
    char from[32], to[32];
    std::snprintf(from, sizeof(from), "house.%03zu.", v);
    std::snprintf(to, sizeof(to), "%03zu.", v + 1);
    fs::copy_file(dir + "/3D/" + from + "P", variant / "2D" / (std::string(to) + "P"));
    fs::copy_file(dir + "/2D/" + from + "lines", variant / "2D" / (std::string(to) + "lines"));
    fs::copy_file(dir + "/2D/" + from + "corners", variant / "2D" / (std::string(to) + "corners"));
  }
  fs::copy_file(dir + "/2D/house.nview-lines", variant / "2D" / "nview-lines");
  fs::copy_file(dir + "/2D/house.nview-corners", variant / "2D" / "nview-corners");
  fs::copy_file(dir + "/3D/house.l3d", variant / "3D" / "l3d");
  fs::copy_file(dir + "/3D/house.p3d", variant / "3D" / "p3d");

  const auto read = ReadVggDataset(variant.string(), &error);
  ASSERT_TRUE(read) << error;
  ASSERT_EQ(read->views.size(), standard->views.size());
  for (size_t v = 0; v < read->views.size(); ++v) {
    EXPECT_EQ(read->views[v].P, standard->views[v].P) << v;
    EXPECT_EQ(read->views[v].segments, standard->views[v].segments) << v;
    EXPECT_EQ(read->views[v].corners, standard->views[v].corners) << v;
  }
  EXPECT_EQ(read->line_tracks, standard->line_tracks);
  EXPECT_EQ(read->point_tracks, standard->point_tracks);
  EXPECT_EQ(read->reference_lines, standard->reference_lines);
  EXPECT_EQ(read->reference_points, standard->reference_points);
  EXPECT_EQ(read->views[0].image_name, "001.pgm");
  fs::remove_all(variant);
}

TEST(VggDatasetTest, MissingCamerasAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("plucker_vgg_nocams_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "2D");
  {
    std::FILE* f = std::fopen((dir / "2D" / "nview-lines").c_str(), "w");
    std::fclose(f);
  }
  std::string error;
  EXPECT_FALSE(ReadVggDataset(dir.string(), &error));
  EXPECT_NE(error.find("no camera files"), std::string::npos) << error;
  fs::remove_all(dir);
}

using testing::SyntheticVggDirectory;

void WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Replaces line `line` (1-based) of `path`.
void ReplaceLine(const std::string& path, int line, const std::string& text) {
  std::istringstream in(ReadText(path));
  std::string out, row;
  for (int n = 1; std::getline(in, row); ++n) out += (n == line ? text : row) + "\n";
  WriteText(path, out);
}

// Reads the set, and when that succeeds imports it; the first error.
std::string ReadAndImportError(const std::string& dir) {
  std::string error;
  const auto data = ReadVggDataset(dir, &error);
  if (!data) return error;
  VggImport imported;
  if (!ImportVgg(*data, &imported, &error)) return error;
  const Status valid = colmap::ValidateReconstruction(imported.input);
  return valid.ok() ? "" : "imported model invalid: " + valid.message();
}

TEST(VggDatasetTest, WrittenSetsReadBackExactlyAndImport) {
  SyntheticVggDirectory dir("roundtrip");
  ASSERT_TRUE(dir.ok()) << dir.error();
  const VggDataset original = testing::MakeSyntheticVggSet();
  std::string error;
  const auto read = ReadVggDataset(dir.path(), &error);
  ASSERT_TRUE(read) << error;
  ASSERT_EQ(read->views.size(), original.views.size());
  for (size_t v = 0; v < read->views.size(); ++v) {
    EXPECT_EQ(read->views[v].P, original.views[v].P) << v;
    EXPECT_EQ(read->views[v].segments, original.views[v].segments) << v;
    EXPECT_EQ(read->views[v].corners, original.views[v].corners) << v;
  }
  EXPECT_EQ(read->line_tracks, original.line_tracks);
  EXPECT_EQ(read->point_tracks, original.point_tracks);
  EXPECT_EQ(read->reference_lines, original.reference_lines);
  EXPECT_EQ(read->reference_points, original.reference_points);
  EXPECT_EQ(ReadAndImportError(dir.path()), "");
}

TEST(VggDatasetTest, APgmSizeThatIsNotPositiveIsRefusedNamingTheFile) {
  // A PGM header gives the image size; width 0 or −768 became WIDTH 0 or 18446744073709550848.
  for (const char* header : {"P5\n0 576\n255\n", "P5\n-768 576\n255\n", "P5\n# comment\n768 0\n255\n", "P5\n768\n"}) {
    SyntheticVggDirectory dir("pgm");
    ASSERT_TRUE(dir.ok()) << dir.error();
    WriteText(dir.File("images/toy.001.pgm"), header);
    const std::string error = ReadAndImportError(dir.path());
    EXPECT_NE(error.find("images/toy.001.pgm: PGM header"), std::string::npos) << header << ": " << error;
  }
  SyntheticVggDirectory good("pgm_good");
  WriteText(good.File("images/toy.001.pgm"), "P5\n768 576\n255\n");
  std::string error;
  const auto data = ReadVggDataset(good.path(), &error);
  ASSERT_TRUE(data) << error;
  EXPECT_EQ(data->views[1].width, 768.0);
  EXPECT_EQ(data->views[1].height, 576.0);
}

TEST(VggDatasetTest, HugeCoordinatesAreRefusedNamingFileAndLine) {
  struct Case {
    const char* file;
    int line;
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"2D/toy.002.lines", 3, "1e300 20 30 40", "2D/toy.002.lines:3: '1e300' is out of range"},
      {"2D/toy.000.corners", 2, "5 -1e300", "2D/toy.000.corners:2: '-1e300' is out of range"},
      {"3D/toy.001.P", 2, "1e308 0 0 1", "3D/toy.001.P:2: '1e308' is out of range"},
      {"3D/toy.l3d", 4, "1e308 0 0 1 1 1", "3D/toy.l3d:4: '1e308' is out of range"},
      {"3D/toy.p3d", 1, "0 0 1e308", "3D/toy.p3d:1: '1e308' is out of range"},
  };
  for (const Case& c : cases) {
    SyntheticVggDirectory dir("huge");
    ASSERT_TRUE(dir.ok()) << dir.error();
    ReplaceLine(dir.File(c.file), c.line, c.text);
    const std::string error = ReadAndImportError(dir.path());
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.file << ": " << error;
  }
}

TEST(VggDatasetTest, SingularOrZeroCamerasAreRefusedNamingTheFile) {
  // These gave "VGG cameras disagree on handedness", naming nothing.
  for (const char* camera : {"0 0 0 0\n0 0 0 0\n0 0 0 0\n", "1 2 3 4\n2 4 6 8\n0 0 1 5\n"}) {
    SyntheticVggDirectory dir("singular");
    ASSERT_TRUE(dir.ok()) << dir.error();
    WriteText(dir.File("3D/toy.002.P"), camera);
    const std::string error = ReadAndImportError(dir.path());
    EXPECT_NE(error.find("3D/toy.002.P: the left 3x3 block of the camera matrix is singular"), std::string::npos)
        << error;
  }
}

TEST(VggDatasetTest, MixedHandednessNamesTheCameras) {
  SyntheticVggDirectory dir("handedness");
  ASSERT_TRUE(dir.ok()) << dir.error();
  // Mirror one camera (flip its third column): a valid camera, but not the same handedness as the others.
  VggDataset data = testing::MakeSyntheticVggSet();
  data.views[1].P.col(2) *= -1.0;
  std::string error;
  ASSERT_TRUE(WriteVggDataset(dir.path(), data, &error)) << error;
  error = ReadAndImportError(dir.path());
  EXPECT_NE(error.find("disagree on handedness"), std::string::npos) << error;
  EXPECT_NE(error.find("toy.001.P"), std::string::npos) << error;
}

TEST(VggDatasetTest, BadTrackIdsNameFileAndLine) {
  SyntheticVggDirectory dir("ids");
  ASSERT_TRUE(dir.ok()) << dir.error();
  ReplaceLine(dir.File("2D/toy.nview-corners"), 4, "3 17 *");
  EXPECT_NE(ReadAndImportError(dir.path()).find("2D/toy.nview-corners:4: corner 17 of view 1"), std::string::npos)
      << ReadAndImportError(dir.path());
  SyntheticVggDirectory lines("ids_lines");
  ReplaceLine(lines.File("2D/toy.nview-lines"), 2, "1 1 9");
  EXPECT_NE(ReadAndImportError(lines.path()).find("2D/toy.nview-lines:2: segment 9 of view 2"), std::string::npos)
      << ReadAndImportError(lines.path());
}

TEST(VggDatasetTest, CoincidentReferenceEndpointsNameTheRow) {
  SyntheticVggDirectory dir("l3d");
  ASSERT_TRUE(dir.ok()) << dir.error();
  ReplaceLine(dir.File("3D/toy.l3d"), 3, "1 2 3 1 2 3");
  EXPECT_NE(ReadAndImportError(dir.path()).find("3D/toy.l3d: row 3: the segment's two endpoints coincide"),
            std::string::npos)
      << ReadAndImportError(dir.path());
}

}  // namespace
}  // namespace plucker::vgg
