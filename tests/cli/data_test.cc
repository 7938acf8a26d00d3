// data/ holds what the project makes itself (data/README.md). These tests regenerate it with the
// commands the README gives and check that nothing changed, and that the README's follow-up command
// runs on it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(PLUCKER_SOURCE_DIR) / "data";

class DataTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_data", /*create=*/false); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::set<std::string> RelativeFiles(const fs::path& root) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), root).string());
  }
  return files;
}

TEST_F(DataTest, PlanesIsWhatSimulateWritesToday) {
  const CommandResult run = RunPlucker("simulate --output " + dir_.string() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path committed = kData / "planes";
  ASSERT_EQ(RelativeFiles(committed), RelativeFiles(dir_))
      << "data/planes and a fresh `plucker simulate` differ in files";
  for (const std::string& file : RelativeFiles(dir_)) {
    EXPECT_TRUE(ReadWholeFile(committed / file) == ReadWholeFile(dir_ / file))
        << "data/planes/" << file << " is not what `plucker simulate --output data/planes` writes now; "
        << "regenerate it (data/README.md) if the change is intended";
  }
}

TEST_F(DataTest, RunOnPlanesEvaluatesAgainstItsReference) {
  const CommandResult run =
      RunPlucker("run --input " + (kData / "planes" / "input").string() + " --output " + dir_.string() + " --quiet");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "evaluation.json"));
  EXPECT_NE(run.output.find("lines   40 of 40 matched"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace plucker::testing
