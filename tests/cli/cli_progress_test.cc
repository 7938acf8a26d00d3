// The progress lines of the command line when stderr is a log file, not a terminal: whole lines, one
// per stage as it ends, never a carriage return (a terminal gets one line redrawn in place).
#include <gtest/gtest.h>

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

TEST(CliProgressTest, ALogFileGetsOneWholeLinePerStage) {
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
