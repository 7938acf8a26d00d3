// The command line's consistency, as a new user reading the docs would test it: --quiet everywhere,
// demo's full option list and --format, the shared option groups reading the same in every subcommand
// that takes them, the command table of docs/cli.md listing every option, usage errors (exit 2 with a
// hint to --help) and --version.
#include <gtest/gtest.h>

#include <ceres/version.h>
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/core/version.hpp>
#endif

#include "plucker/version.h"
#include "support/cli_help.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

class CliOptionsTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_cli_options"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void Simulate() {
    const CommandResult run = RunPlucker("simulate --quiet --views 4 --lines 8 --points 30 --output " + Path("sim"));
    ASSERT_EQ(run.status, 0) << run.output;
  }
  fs::path dir_;
};

std::vector<std::string> Subcommands() { return HelpSubcommands(RunPlucker("--help").output); }

// `plucker <sub> --help`, run once per subcommand.
const std::string& Help(const std::string& sub) {
  static std::map<std::string, std::string> helps;
  const auto it = helps.find(sub);
  if (it != helps.end()) return it->second;
  return helps[sub] = RunPlucker(sub + " --help").output;
}

std::string HelpLine(const std::string& help, const std::string& option) {
  for (const std::string& line : HelpLines(help)) {
    const size_t start = line.find_first_not_of(' ');
    if (start != std::string::npos && start > 0 && line.compare(start, option.size() + 1, option + " ") == 0)
      return line;
  }
  return "";
}

TEST_F(CliOptionsTest, EverySubcommandDocumentsAndAcceptsQuiet) {
  const std::vector<std::string> subs = Subcommands();
  ASSERT_FALSE(subs.empty());
  for (const std::string& sub : subs) {
    EXPECT_NE(FindHelpOption(HelpOptions(Help(sub)), "--quiet"), nullptr) << sub;
    const CommandResult run = RunPlucker(sub + " --quiet --no-such-option");
    EXPECT_EQ(run.status, 2) << sub;
    EXPECT_NE(run.output.find("unknown option --no-such-option"), std::string::npos) << sub << ": " << run.output;
    EXPECT_EQ(run.output.find("--quiet"), std::string::npos) << sub << ": " << run.output;
  }
  // The four that refused it before it was declared once for all.
  Simulate();
  EXPECT_EQ(RunPlucker("convert --quiet --format bin --input " + Path("sim/input") + " --output " + Path("bin")).status,
            0);
  const CommandResult evaluate =
      RunPlucker("evaluate --quiet --reference " + Path("sim/reference") + " --estimate " + Path("sim/reference"));
  EXPECT_EQ(evaluate.status, 0) << evaluate.output;
  const std::string vgg = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (fs::exists(vgg)) {
    for (const char* sub : {"vgg-lines", "vgg-points"}) {
      const CommandResult run = RunPlucker(std::string(sub) + " --quiet --input " + vgg);
      EXPECT_EQ(run.status, 0) << sub << ": " << run.output;
    }
  }
}

TEST_F(CliOptionsTest, DemoHelpListsEveryOptionItAccepts) {
  const std::vector<HelpOption> options = HelpOptions(Help("demo"));
  for (const char* name : {"--output", "--format", "--overwrite", "--scene", "--views", "--lines", "--points",
                           "--noise", "--pose-noise", "--camera", "--seed", "--quiet"}) {
    EXPECT_NE(FindHelpOption(options, name), nullptr) << name;
  }
  const CommandResult run =
      RunPlucker("demo --quiet --views 4 --lines 8 --points 30 --pose-noise 0.2 --camera SIMPLE_RADIAL");
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("8 of 8 matched"), std::string::npos) << run.output;
}

TEST_F(CliOptionsTest, DemoWritesTheChosenFormat) {
  const CommandResult run =
      RunPlucker("demo --quiet --format bin --views 4 --lines 8 --points 30 --output " + Path("demo"));
  ASSERT_EQ(run.status, 0) << run.output;
  for (const char* model : {"input", "reference", "output"}) {
    EXPECT_TRUE(fs::exists(Path("demo/") + model + "/cameras.bin")) << model;
    EXPECT_TRUE(fs::exists(Path("demo/") + model + "/images.bin")) << model;
    EXPECT_FALSE(fs::exists(Path("demo/") + model + "/cameras.txt")) << model;
  }
  EXPECT_EQ(RunPlucker("demo --format bmp").status, 2);
}

TEST_F(CliOptionsTest, EveryModelWritingSubcommandTakesFormat) {
  Simulate();
  const std::string in = " --input " + Path("sim/input") + " --output ";
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"simulate", "simulate --quiet --views 4 --lines 8 --points 30 --output " + Path("simulate")},
      {"triangulate", "triangulate --quiet" + in + Path("triangulate")},
      {"refine", "refine --quiet" + in + Path("refine")},
      {"run", "run --quiet" + in + Path("run")},
      {"convert", "convert --quiet" + in + Path("convert")}};
  for (const auto& [sub, line] : runs) {
    const std::vector<HelpOption> options = HelpOptions(Help(sub));
    const HelpOption* format = FindHelpOption(options, "--format");
    ASSERT_NE(format, nullptr) << sub;
    EXPECT_EQ(format->allowed, (std::vector<std::string>{"txt", "bin"})) << sub;
    const CommandResult run = RunPlucker(line + " --format bin");
    ASSERT_EQ(run.status, 0) << line << "\n" << run.output;
    const std::string model = Path(sub) + (sub == "simulate" ? "/input" : "");
    EXPECT_TRUE(fs::exists(model + "/points3D.bin")) << sub;
    EXPECT_FALSE(fs::exists(model + "/points3D.txt")) << sub;
  }
  EXPECT_NE(FindHelpOption(HelpOptions(Help("import-vgg")), "--format"), nullptr);
}

// One declaration per group: the help lines are identical wherever the group is used.
TEST_F(CliOptionsTest, SharedOptionGroupsReadTheSameEverywhere) {
  struct Group {
    std::vector<std::string> subs;
    std::vector<std::string> options;
  };
  const std::vector<Group> groups = {
      {{"triangulate", "refine", "run", "import-vgg", "convert"}, {"--input"}},
      {{"triangulate", "refine", "run", "import-vgg", "simulate", "demo"}, {"--format", "--overwrite"}},
      {{"triangulate", "run"}, {"--lines", "--points"}},
      {{"refine", "run"}, {"--refine-poses", "--refine-intrinsics", "--loss", "--solver", "--threads"}},
      {{"simulate", "demo"}, {"--scene", "--views", "--lines", "--points", "--noise", "--camera", "--seed"}},
  };
  // The demo's input poses are perturbed by default (simulate's are exact): the same option, its own default.
  const auto default_of = [](const std::string& line) {
    const size_t eq = line.find('=');
    return eq == std::string::npos ? std::string() : line.substr(eq + 1, line.find(' ', eq) - eq - 1);
  };
  for (const char* option : {"--pose-noise", "--pose-shift"}) {
    const std::string simulate = HelpLine(Help("simulate"), option);
    const std::string demo = HelpLine(Help("demo"), option);
    ASSERT_FALSE(simulate.empty()) << option;
    EXPECT_EQ(demo.substr(0, demo.find('=')), simulate.substr(0, simulate.find('='))) << option;
    EXPECT_EQ(default_of(simulate), "0") << simulate;
  }
  EXPECT_EQ(default_of(HelpLine(Help("demo"), "--pose-noise")), "1");
  EXPECT_EQ(default_of(HelpLine(Help("demo"), "--pose-shift")), "0.005");
  const std::vector<std::string> subs = Subcommands();
  const std::string quiet = HelpLine(Help("run"), "--quiet");
  ASSERT_FALSE(quiet.empty());
  for (const std::string& sub : subs) {
    EXPECT_EQ(HelpLine(Help(sub), "--quiet").rfind(quiet, 0), 0u) << sub << " (a note may follow)";
  }
  for (const Group& group : groups) {
    const std::string first = Help(group.subs.front());
    for (const std::string& option : group.options) {
      const std::string expected = HelpLine(first, option);
      ASSERT_FALSE(expected.empty()) << group.subs.front() << " " << option;
      for (const std::string& sub : group.subs) {
        EXPECT_EQ(HelpLine(Help(sub), option), expected) << sub << " " << option;
      }
    }
  }
}

// The command-line table of docs/cli.md (moved there from the README) has a row per subcommand, and
// each row names every option the subcommand's help lists (--quiet, accepted by all, is stated once
// below the table).
TEST_F(CliOptionsTest, TheCliDocTableListsEveryOption) {
  const std::string doc = ReadWholeFile(fs::path(PLUCKER_SOURCE_DIR) / "docs" / "cli.md");
  ASSERT_FALSE(doc.empty());
  EXPECT_NE(doc.find("--version"), std::string::npos);
  EXPECT_NE(doc.find("`--quiet`"), std::string::npos);
  for (const std::string& sub : Subcommands()) {
    std::string row;
    for (const std::string& line : HelpLines(doc)) {
      if (line.rfind("| `" + sub + "`", 0) == 0 || line.rfind("| `" + sub + " ", 0) == 0) {
        row = line;
        break;  // the command-line table comes first
      }
    }
    ASSERT_FALSE(row.empty()) << "docs/cli.md has no row for " << sub;
    const std::string first_cell = row.substr(0, row.find(" | ", 2));
    for (const HelpOption& option : HelpOptions(Help(sub))) {
      if (option.name == "--help" || option.name == "--quiet") continue;
      EXPECT_NE(first_cell.find(option.name), std::string::npos)
          << "docs/cli.md row of " << sub << " lacks " << option.name;
    }
  }
}

TEST_F(CliOptionsTest, UsageErrorsExitTwoWithAHintToHelp) {
  CommandResult run = RunPlucker("run --input a --output b stray");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("unexpected argument 'stray'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("plucker run --help"), std::string::npos) << run.output;
  run = RunPlucker("run --inptu a --output b");  // the misspelling, not the missing --input, is reported
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("unknown option --inptu"), std::string::npos) << run.output;
  run = RunPlucker("simulate --output " + Path("s") + " --views many");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--views expects an integer, got 'many'"), std::string::npos) << run.output;
  run = RunPlucker("simulate --output " + Path("s") + " --noise nan");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--noise expects a finite number"), std::string::npos) << run.output;
  run = RunPlucker("simulate --output " + Path("s") + " --seed -1");  // would wrap to 2^64 - 1
  EXPECT_EQ(run.status, 2);
  run = RunPlucker("experiment --trials 0 --output " + Path("e"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--trials must be at least 1"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("e")));
  run = RunPlucker("map-lines --input a --images i --output " + Path("m") + " --descriptor-margin -1");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--descriptor-margin must be at least 0, got -1"), std::string::npos) << run.output;
  run = RunPlucker("run --input a --output " + Path("m") + " --descriptor-margin ten");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("--descriptor-margin expects an integer, got 'ten'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("m")));
  run = RunPlucker("run --input a --output b --threads 2 --threads 3");
  EXPECT_EQ(run.status, 2);
  run = RunPlucker("");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("Subcommands:"), std::string::npos) << run.output;
  run = RunPlucker("bogus");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.output.find("unknown subcommand 'bogus'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("s")));
}

TEST_F(CliOptionsTest, VersionNamesPluckerAndTheLibrariesItWasBuiltAgainst) {
  for (const char* flag : {"--version", "-V"}) {
    const CommandResult run = RunPlucker(flag);
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.rfind(std::string("plucker ") + PLUCKER_VERSION_STRING + "\n", 0), 0u) << run.output;
    EXPECT_NE(run.output.find(std::string("Ceres ") + CERES_VERSION_STRING), std::string::npos) << run.output;
    const std::string eigen = "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                              std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
    EXPECT_NE(run.output.find(eigen), std::string::npos) << run.output;
#ifdef PLUCKER_HAVE_OPENCV
    EXPECT_NE(run.output.find(std::string("OpenCV ") + CV_VERSION), std::string::npos) << run.output;
#endif
  }
  // The version is defined once (CMake's project()); the citation metadata must follow it.
  const std::string citation = ReadWholeFile(fs::path(PLUCKER_SOURCE_DIR) / "CITATION.cff");
  if (!citation.empty()) {
    EXPECT_NE(citation.find(std::string("\nversion: ") + PLUCKER_VERSION_STRING + "\n"), std::string::npos)
        << "CITATION.cff's version differs from project(plucker VERSION " << PLUCKER_VERSION_STRING << ")";
  }
}

TEST_F(CliOptionsTest, EvaluateJsonIsStrictJsonWithTheVersion) {
  Simulate();
  ASSERT_EQ(RunPlucker("triangulate --quiet --input " + Path("sim/input") + " --output " + Path("est")).status, 0);
  const CommandResult run = RunPlucker("evaluate --reference " + Path("sim/reference") + " --estimate " + Path("est") +
                                       " --json " + Path("e.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  const nlohmann::json json = nlohmann::json::parse(ReadWholeFile(Path("e.json")));
  EXPECT_EQ(json["plucker_version"], PLUCKER_VERSION_STRING);
  EXPECT_EQ(json["lines"]["count"], 8);
  EXPECT_EQ(json["lines"]["per_line"].size(), 8u);
  EXPECT_TRUE(json["lines"]["rms_qr"].is_number_float());
}

}  // namespace
}  // namespace plucker::testing
