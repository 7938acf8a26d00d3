#include "plucker/vgg/vgg_line_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace plucker::vgg {
namespace {

std::string SetDirectory(const char* name) { return std::string(PLUCKER_SHARED_DIR) + "/data/vgg/" + name; }

class VggLinesTest : public ::testing::TestWithParam<const char*> {};

TEST_P(VggLinesTest, OptaBeatsLinaAndMatchesTheReferenceReprojection) {
  const std::string dir = SetDirectory(GetParam());
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "VGG data not found at " << dir << " (../shared is absent)";
  std::string error;
  const auto data = ReadVggDataset(dir, &error);
  ASSERT_TRUE(data) << error;
  const std::vector<LineReportRow> rows = ReportLineReprojection(*data, {"lin", "lina", "opta"});
  ASSERT_EQ(rows.size(), 4u) << "expected the reference row too";
  for (const LineReportRow& row : rows) {
    EXPECT_EQ(row.failed, 0) << row.method;
    EXPECT_EQ(row.tracks, rows.back().tracks) << row.method;
    std::cout << GetParam() << " " << row.method << " rms " << row.rms_px << " px\n";
  }
  const double lin = rows[0].rms_px, lina = rows[1].rms_px, opta = rows[2].rms_px, reference = rows[3].rms_px;
  EXPECT_NEAR(lin, lina, 1e-9);      // Lemma 1
  EXPECT_LT(opta, 0.8 * lina);       // the paper's Fig. 9: the optimal solution is clearly better
  EXPECT_LT(opta, 1.1 * reference);  // and within 10% of VGG's own reconstruction
}

INSTANTIATE_TEST_SUITE_P(Sets, VggLinesTest, ::testing::Values("model_house", "corridor"));

TEST(VggDatasetTest, MissingDirectoryAndBadRowsAreNamed) {
  std::string error;
  EXPECT_FALSE(ReadVggDataset("/nonexistent/vgg", &error));
  EXPECT_NE(error.find("/nonexistent/vgg/2D"), std::string::npos) << error;

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "plucker_vgg_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "2D");
  std::filesystem::create_directories(dir / "3D");
  auto write = [&](const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; };
  write("3D/x.000.P", "1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  write("3D/x.001.P", "1 0 0 1\n0 1 0 0\n0 0 1 oops\n");
  write("2D/x.000.lines", "1 2 3 4\n");
  write("2D/x.001.lines", "1 2 3 4\n");
  write("2D/x.nview-lines", "0 0\n");
  EXPECT_FALSE(ReadVggDataset(dir.string(), &error));
  EXPECT_NE(error.find("x.001.P:3"), std::string::npos) << error;
  write("3D/x.001.P", "1 0 0 1\n0 1 0 0\n0 0 1 0\n");
  write("2D/x.nview-lines", "0 *\n0 5\n");
  EXPECT_FALSE(ReadVggDataset(dir.string(), &error));
  EXPECT_NE(error.find("x.nview-lines:2"), std::string::npos) << error;
  write("2D/x.nview-lines", "0 0 0\n");
  EXPECT_FALSE(ReadVggDataset(dir.string(), &error));
  EXPECT_NE(error.find("expected 2 columns"), std::string::npos) << error;
  write("2D/x.nview-lines", "0 *\n");
  EXPECT_TRUE(ReadVggDataset(dir.string(), &error)) << error;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace plucker::vgg
