// What the command line prints, read as a user reads it: progress in a log file (whole lines, one per
// stage as it ends, never a carriage return; a terminal gets one line redrawn in place), and evaluate's
// coverage recall as a share.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

TEST(CliOutputTest, ALogFileGetsOneWholeLinePerStage) {
  const fs::path dir = FreshTestDirectory("plucker_cli_progress");
  ASSERT_EQ(RunPlucker("simulate --quiet --views 6 --lines 30 --points 120 --output " + (dir / "sim").string()).status,
            0);
  const fs::path log = dir / "run.log";
  // stderr to a file, as `plucker run ... 2> run.log` in a batch job.
  const std::string command = std::string(PLUCKER_CLI) + " run --input " + (dir / "sim/input").string() + " --output " +
                              (dir / "out").string() + " > /dev/null 2> " + log.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadWholeFile(log);
  const std::string text = ReadWholeFile(log);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  // The stages of `run` on a model with tracks, each once, at its count: 120 points, 30 lines.
  std::vector<std::string> stages;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("triangulate ", 0) == 0) stages.push_back(line.substr(0, line.find("  ")));
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"triangulate points 120/120", "triangulate lines 30/30"})) << text;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plucker::testing

namespace plucker::testing {
namespace {

// evaluate's coverage line states recall as the share of the reference's length it is (with the
// length beside it), as precision is stated: "recall 96.2 % (31.52 of the reference's length 32.77)".
TEST(CliOutputTest, CoverageRecallIsAShare) {
  const fs::path dir = FreshTestDirectory("plucker_cli_recall");
  ASSERT_EQ(RunPlucker("simulate --quiet --output " + (dir / "sim").string()).status, 0);
  ASSERT_EQ(
      RunPlucker("triangulate --quiet --input " + (dir / "sim/input").string() + " --output " + (dir / "est").string())
          .status,
      0);
  const CommandResult run = RunPlucker("evaluate --match geometric --reference " + (dir / "sim/reference").string() +
                                       " --estimate " + (dir / "est").string());
  ASSERT_EQ(run.status, 0) << run.output;
  std::istringstream lines(run.output);
  int checked = 0;
  for (std::string line; std::getline(lines, line);) {
    double tau = 0, share = 0, covered = 0, length = 0, precision = 0;
    if (std::sscanf(line.c_str(),
                    "  coverage tau %lf: recall %lf %% (%lf of the reference's length %lf)  precision %lf", &tau,
                    &share, &covered, &length, &precision) != 5)
      continue;
    EXPECT_NEAR(share, 100.0 * covered / length, 0.05 + 100.0 * 5e-4) << line;  // printed to 0.1 %, 4 digits
    EXPECT_LE(share, 100.0);
    ++checked;
  }
  EXPECT_GT(checked, 0) << run.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plucker::testing

namespace plucker::testing {
namespace {

// With intrinsics freed, `run` and `refine` name each freed intrinsic the data do not determine, one
// line each, and print no such line when all are determined (intrinsics_constraint.h): lines in the
// middle of the frame leave the distortion at the corners undetermined (issue 18's simulation); held
// intrinsics are not analysed at all.
TEST(CliOutputTest, APoorlyConstrainedIntrinsicIsNamedOnOneLine) {
  const fs::path dir = FreshTestDirectory("plucker_cli_intrinsics");
  ASSERT_EQ(RunPlucker("simulate --quiet --scene box --views 12 --points 0 --lines 200 --camera SIMPLE_RADIAL "
                       "--cameras 1 --output " +
                       (dir / "sim").string())
                .status,
            0);
  const std::string input = (dir / "sim/input").string();
  const CommandResult run = RunPlucker("run --threads 1 --refine-intrinsics --refine-principal-point --input " + input +
                                       " --output " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.output;
  const auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(run.output, "poorly constrained: "), 1u) << run.output;
  EXPECT_NE(run.output.find("poorly constrained: camera 1 (SIMPLE_RADIAL) k = "), std::string::npos) << run.output;
  // The focal length alone freed (and the principal point held) on the same lines: determined, nothing said.
  const CommandResult focal = RunPlucker("refine --threads 1 --refine-focal --input " + (dir / "out").string() +
                                         " --output " + (dir / "focal").string());
  ASSERT_EQ(focal.status, 0) << focal.output;
  EXPECT_EQ(count(focal.output, "poorly constrained"), 0u) << focal.output;
  EXPECT_EQ(count(focal.output, "not analysed"), 0u) << focal.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace plucker::testing
