// The generated --help of `plucker` and every subcommand, read as a script would (support/cli_help.h):
// every subcommand listed by `plucker --help` has a help, and every option a help lists is accepted
// when given once with a valid value (its shown default, its first allowed value, or a path into a
// scratch directory with small simulated models made by `plucker simulate`), and every numeric option
// refuses "nan".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "support/cli_help.h"
#include "support/cli_runner.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

// The subcommands that read an Oxford VGG set (or, for overlay, detect-lines and map-lines, a model with
// its images).
const std::set<std::string> kNeedVgg = {"import-vgg", "vgg-lines",    "vgg-points",
                                        "overlay",    "detect-lines", "map-lines"};

class CliHelpTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = fs::temp_directory_path() / ("plucker_cli_help_" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_ / "out");
    const std::string small = " --views 4 --lines 8 --points 30";
    setup_ = RunPlucker("simulate --quiet" + small + " --output " + Path("sim"));
    if (setup_.status == 0) {
      setup_ = RunPlucker("triangulate --quiet --input " + Path("sim/input") + " --output " + Path("est"));
    }
    if (setup_.status == 0) {  // a line map file for import-lines
      setup_ = RunPlucker("export --quiet --input " + Path("est") + " --output " + Path("est.obj"));
    }
    // A mesh (and, its vertices, a cloud) for evaluate's dense ground truth.
    std::ofstream(Path("walls.obj")) << "v 0 0 0\nv 0 2 0\nv 0 2 2\nv 2 0 0\nv 2 0 2\nf 1 2 3\nf 1 4 5\n";
    vgg_ = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
    have_vgg_ = fs::exists(vgg_);
    if (setup_.status == 0 && have_vgg_) {
      setup_ = RunPlucker("import-vgg --quiet --input " + vgg_ + " --output " + Path("house"));
      if (setup_.status == 0) {
        setup_ =
            RunPlucker("run --quiet --no-refine --input " + Path("house/input") + " --output " + Path("house/est"));
      }
    }
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_); }
  static std::string Path(const std::string& name) { return (scratch_ / name).string(); }

  // A valid value for `option` of `sub` that the help cannot give: paths (a fresh output per run) and
  // sizes that keep the runs short. Empty when the help's default or allowed values will do.
  static std::string ContextValue(const std::string& sub, const std::string& option, int run) {
    const std::string fresh = Path("out/" + sub + "-" + std::to_string(run));
    const bool vgg_input = sub == "import-vgg" || sub == "vgg-lines" || sub == "vgg-points";
    // The line map subcommands read and write files, and need triangulated lines.
    if (sub == "export" || sub == "render") {
      if (option == "--input") return Path("est");
      if (option == "--output") return fresh + (sub == "render" ? ".png" : ".obj");
    }
    if (sub == "import-lines") {
      if (option == "--input") return Path("est.obj");
      if (option == "--format") return "obj";
    }
    if (sub == "evaluate" && option == "--tau") return "0.01,0.05";
    if (sub == "evaluate" && (option == "--reference-mesh" || option == "--reference-points")) {
      return Path("walls.obj");
    }
    if (option == "--output") return fresh;
    if (option == "--json") return fresh + ".json";
    if (option == "--input" && (sub == "detect-lines" || sub == "map-lines")) {
      return have_vgg_ ? Path("house/input") : Path("sim/input");
    }
    if (option == "--input") return vgg_input ? (have_vgg_ ? vgg_ : Path("no-vgg-data")) : Path("sim/input");
    if (option == "--reference") return Path("sim/reference");
    if (option == "--estimate") return Path("est");
    if (option == "--model") return have_vgg_ ? Path("house/est") : Path("est");
    if (option == "--images") return have_vgg_ ? vgg_ + "/images" : Path("no-images");
    if (sub == "demo" || sub == "simulate") {
      if (option == "--views") return "4";
      if (option == "--lines") return "8";
      if (option == "--points") return "30";
    }
    if (sub == "experiment" && option == "--trials") return "1";
    // Each image's 40 longest segments: a map-lines run on the house takes ~1 s under the sanitizers
    // instead of ~5 s with all of them (26 such runs).
    if (option == "--max-segments") return "40";
    if (option == "--point-loss" || option == "--line-loss") return "cauchy:1";  // default: --loss's
    return "";
  }

  // The value `option` is given: the context's, else the help's default, else its first allowed value.
  static std::string ValueOf(const std::string& sub, const HelpOption& option, int run) {
    std::string value = ContextValue(sub, option.name, run);
    if (value.empty()) value = option.default_value;
    if (value.empty() && !option.allowed.empty()) value = option.allowed.front();
    return value;
  }

  static fs::path scratch_;
  static CommandResult setup_;
  static std::string vgg_;
  static bool have_vgg_;
};

fs::path CliHelpTest::scratch_;
CommandResult CliHelpTest::setup_;
std::string CliHelpTest::vgg_;
bool CliHelpTest::have_vgg_ = false;

TEST_F(CliHelpTest, EverySubcommandListedHasItsOwnHelp) {
  const CommandResult top = RunPlucker("--help");
  ASSERT_EQ(top.status, 0) << top.output;
  const std::vector<std::string> subs = HelpSubcommands(top.output);
  EXPECT_GE(subs.size(), 12u) << top.output;
  for (const std::string& sub : subs) {
    const CommandResult help = RunPlucker(sub + " --help");
    EXPECT_EQ(help.status, 0) << sub << ":\n" << help.output;
    EXPECT_NE(help.output.find("Usage: plucker " + sub + " [OPTIONS]"), std::string::npos) << help.output;
    EXPECT_FALSE(HelpOptions(help.output).empty()) << sub;
  }
}

TEST_F(CliHelpTest, EveryListedOptionIsAcceptedOnce) {
  ASSERT_EQ(setup_.status, 0) << setup_.output;
  const std::vector<std::string> subs = HelpSubcommands(RunPlucker("--help").output);
  ASSERT_FALSE(subs.empty());
  int runs = 0;
  for (const std::string& sub : subs) {
    const std::vector<HelpOption> options = HelpOptions(RunPlucker(sub + " --help").output);
    // What every run of `sub` is given: its required options and the context's paths and sizes.
    std::map<std::string, std::string> base;
    for (const HelpOption& option : options) {
      // evaluate's dense ground truth is a mesh or a cloud, not both: every run gets the mesh, the
      // cloud's own run the cloud instead (below).
      if (sub == "evaluate" && option.name == "--reference-points") continue;
      if (option.required || (!ContextValue(sub, option.name, 0).empty() && option.name != "--json")) {
        base[option.name] = "";
        EXPECT_FALSE(ValueOf(sub, option, 0).empty())
            << sub << " " << option.name << ": give it a value in ContextValue";
      }
    }
    const bool expect_success = !kNeedVgg.count(sub) || have_vgg_;
    for (const HelpOption& option : options) {
      if (option.name == "--help") continue;
      ++runs;
      std::map<std::string, std::string> args = base;
      args[option.name] = "";
      if (sub == "evaluate" && option.name == "--reference-points") args.erase("--reference-mesh");
      for (auto& [name, value] : args) value = ValueOf(sub, *FindHelpOption(options, name), runs);  // fresh outputs
      ASSERT_TRUE(!option.takes_value || !args[option.name].empty())
          << sub << " " << option.name << ": no default or allowed value in its help; give one in ContextValue";
      std::string line = sub;
      for (const auto& [name, v] : args)
        line += " " + name + (FindHelpOption(options, name)->takes_value ? " " + v : "");
      const CommandResult run = RunPlucker(line);
      const std::string context = "plucker " + line + "\n" + run.output;
      EXPECT_NE(run.status, 2) << context;  // 2: a usage error
      EXPECT_EQ(run.output.find("unknown option"), std::string::npos) << context;
      if (expect_success && run.output.find("has no OpenCV") == std::string::npos) {
        EXPECT_EQ(run.status, 0) << context;
      } else {
        EXPECT_EQ(run.status, 1) << context;  // no data: a runtime failure, after the options were accepted
      }
    }
  }
  EXPECT_GT(runs, 60);
}

// A number the help shows as a default: "2", "0.01", "1e-6", a list "0.01,0.05".
bool IsNumberList(const std::string& text) {
  if (text.empty()) return false;
  for (size_t at = 0; at <= text.size();) {
    const size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value)) return false;
    at = comma + 1;
  }
  return true;
}

// CLI11 reads "nan" into a double as a number: every numeric option must refuse it itself, before any
// work, as a usage error that names the option (a NaN that got through would reach the outputs). The
// required options get values that pass the parser's own checks (an existing directory or file, a fresh
// output, an allowed value), so that NaN is the only fault; nothing runs, so no model is needed.
TEST(CliNumericOptionTest, EveryNumericOptionRefusesNotANumberNamingIt) {
  const fs::path scratch = fs::temp_directory_path() / ("plucker_cli_nan_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch / "in");
  const std::string existing_dir = (scratch / "in").string();  // outputs go beside it, not into it
  const std::string existing_file = (scratch / "file.txt").string();
  std::ofstream(existing_file) << "\n";
  int checked = 0;
  for (const std::string& sub : HelpSubcommands(RunPlucker("--help").output)) {
    const std::vector<HelpOption> options = HelpOptions(RunPlucker(sub + " --help").output);
    std::string required;
    for (const HelpOption& option : options) {
      if (!option.required) continue;
      std::string value = option.allowed.empty() ? existing_dir : option.allowed.front();
      if (option.name == "--output") value = (scratch / ("out-" + sub)).string();
      if (sub == "import-lines" && option.name == "--input") value = existing_file;
      required += " " + option.name + " " + value;
    }
    for (const HelpOption& option : options) {
      if (!option.takes_value || option.required || !option.allowed.empty() || !IsNumberList(option.default_value)) {
        continue;
      }
      ++checked;
      const std::string line = sub + required + " " + option.name + " nan";
      const CommandResult run = RunPlucker(line);
      const std::string context = "plucker " + line + "\n" + run.output;
      EXPECT_EQ(run.status, 2) << context;
      EXPECT_NE(run.output.find(option.name), std::string::npos) << context;
      EXPECT_EQ(run.output.find("is required"), std::string::npos) << context;
    }
  }
  EXPECT_GT(checked, 30);
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace plucker::testing
