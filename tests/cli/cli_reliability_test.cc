// The command line under the failures of issue 9: a writer killed at every write and rename, two writers
// on one output, inputs that are refused before any work, a disk that fails at every write.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "plucker/colmap/io/directory_lock.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/vgg/vgg_dataset.h"
#include "support/cli_runner.h"
#include "support/vgg_test_set.h"

namespace plucker {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::ReadWholeFile;
using testing::RunPlucker;

// Every entry under `dir` (relative path → contents), or {"<absent>"}.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  if (!fs::exists(dir)) return {{"<absent>", ""}};
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files[entry.path().lexically_relative(dir).string()] = entry.is_directory() ? "<dir>" : ReadWholeFile(entry.path());
  }
  return files;
}

// Hidden temporaries of directory `name` left in `parent`.
int Temporaries(const fs::path& parent, const std::string& name) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string file = entry.path().filename().string();
    n += file.rfind("." + name + ".tmp-", 0) == 0 || file.rfind("." + name + ".old-", 0) == 0;
  }
  return n;
}

class CliReliabilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("plucker_cli_reliability_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A small scene (quick runs) with an image_maps.txt, so that every file of the unit is exercised.
    ASSERT_EQ(RunPlucker("simulate --quiet --views 4 --lines 10 --points 30 --output " + Path("sim")).status, 0);
    std::ofstream(Path("sim/input/image_maps.txt")) << "1 1 0.01 0 0 1 0\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Run(const std::string& output, const std::string& extra = "") const {
    return "run --quiet --no-refine --input " + Path("sim/input") + " --output " + Path(output) + " " + extra;
  }
  fs::path dir_;
};

// kill -9 of `run` at every write and every rename (PLUCKER_TEST_FAULT, write_fault.h): the output is
// absent or the complete new one (first write), the old one or the complete new one (--overwrite).
TEST_F(CliReliabilityTest, RunKilledAtEveryWriteAndRenameLeavesTheOldOrTheCompleteNewOutput) {
  ASSERT_EQ(RunPlucker(Run("expected")).status, 0);
  const auto expected = Snapshot(Path("expected"));
  ASSERT_EQ(expected.count("evaluation.json"), 1u);
  ASSERT_EQ(expected.count("image_maps.txt"), 1u);
  ASSERT_EQ(RunPlucker(Run("old", "--lines opta")).status, 0);
  const auto old_output = Snapshot(Path("old"));
  ASSERT_NE(old_output, expected);
  for (const bool overwrite : {false, true}) {
    int killed = 0;
    for (int step = 1;; ++step) {
      fs::remove_all(Path("out"));
      if (overwrite) fs::copy(Path("old"), Path("out"));
      const std::string command = "PLUCKER_TEST_FAULT=kill:" + std::to_string(step) + " " + std::string(PLUCKER_CLI) +
                                  " " + Run("out", overwrite ? "--overwrite" : "") + " >/dev/null 2>&1";
      const int status = std::system(command.c_str());
      const bool was_killed = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGKILL);
      const auto seen = Snapshot(Path("out"));
      const auto before = overwrite ? old_output : std::map<std::string, std::string>{{"<absent>", ""}};
      EXPECT_TRUE(seen == before || seen == expected)
          << "killed at step " << step << (overwrite ? " (--overwrite)" : "");
      if (!was_killed) {
        EXPECT_EQ(seen, expected) << "step " << step;
        break;
      }
      ++killed;
      ASSERT_LT(step, 200);
    }
    EXPECT_GE(killed, 3 * 7);  // three steps per file (7 files), the temporary, the rename
    // The next run clears what the killed ones left.
    fs::remove_all(Path("out"));
    ASSERT_EQ(RunPlucker(Run("out")).status, 0);
    EXPECT_EQ(Temporaries(dir_, "out"), 0);
  }
}

// The first writer stops (SIGSTOP) at its first write holding the lock; a second is refused, naming it.
TEST_F(CliReliabilityTest, ASecondWriterOnTheSameOutputIsRefused) {
  const pid_t first = ::fork();
  ASSERT_GE(first, 0);
  if (first == 0) {
    ::setenv("PLUCKER_TEST_FAULT", "stop:1", 1);
    const std::string args = Run("out");
    ::execl("/bin/sh", "sh", "-c", (std::string("exec ") + PLUCKER_CLI + " " + args + " >/dev/null 2>&1").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, WUNTRACED), first);
  ASSERT_TRUE(WIFSTOPPED(status)) << "the first writer did not stop at its first write";
  const CommandResult second = RunPlucker(Run("out"));
  EXPECT_EQ(second.status, 1) << second.output;
  EXPECT_NE(second.output.find(Path("out") + " is being written by another plucker process (pid " +
                               std::to_string(first) + ")"),
            std::string::npos)
      << second.output;
  const CommandResult overwriting = RunPlucker(Run("out", "--overwrite"));
  EXPECT_EQ(overwriting.status, 1) << overwriting.output;
  ::kill(first, SIGCONT);
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(fs::exists(Path("out/evaluation.json")));
  // Once the first is done, the lock is free again.
  EXPECT_EQ(RunPlucker(Run("out", "--overwrite")).status, 0);
}

// Bad input found before any work: nothing is written.
TEST_F(CliReliabilityTest, ABadImageMapsFileIsRefusedBeforeAnyWork) {
  std::ofstream(Path("sim/input/image_maps.txt")) << "# maps\n1 1 0 0 0 1 0\n99 1 0 0 0 1 0\n";
  CommandResult run = RunPlucker(Run("out"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("image_maps.txt:3: IMAGE_ID 99 is not an image of the model"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Path("out")));
  std::ofstream(Path("sim/input/image_maps.txt")) << "1 1 0 0 0 1 0 extra\n";
  run = RunPlucker(Run("out"));
  EXPECT_NE(run.output.find("image_maps.txt:1: unexpected field 'extra'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("out")));
}

// A failing disk at every write (image_maps.txt, evaluation.json included): exit 1, the file named with
// the system's text, and no output at all (nor a half one).
TEST_F(CliReliabilityTest, AWriteFailureAtAnyFileLeavesNoOutput) {
  int failures = 0;
  for (int step = 1;; ++step) {
    fs::remove_all(Path("out"));
    const std::string command =
        "PLUCKER_TEST_FAULT=fail:" + std::to_string(step) + " " + std::string(PLUCKER_CLI) + " " + Run("out") + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string output;
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) output.append(buffer, n);
    const int status = ::pclose(pipe);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;  // past the last step that can fail
    ++failures;
    EXPECT_EQ(WEXITSTATUS(status), 1) << output;
    EXPECT_NE(output.find("Input/output error"), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(Path("out"))) << "step " << step << ": " << output;
    EXPECT_EQ(Temporaries(dir_, "out"), 0) << "step " << step;
    ASSERT_LT(step, 200);
  }
  EXPECT_GE(failures, 3 * 7 + 2);
  EXPECT_TRUE(fs::exists(Path("out/evaluation.json")));
}

TEST_F(CliReliabilityTest, AnImageNameWithASpaceIsRefusedForTextBeforeAnyWork) {
  colmap::Reconstruction model;
  ASSERT_TRUE(colmap::ReadModel(Path("sim/input"), &model).ok());
  model.images.begin()->second.name = "my photo.png";
  ASSERT_TRUE(colmap::WriteModel(Path("spaced"), model, colmap::ModelFormat::kBinary).ok());
  const std::string expected = "image " + std::to_string(model.images.begin()->first) +
                               ": name 'my photo.png' contains whitespace, which COLMAP's text layout cannot hold";
  CommandResult run = RunPlucker("convert --input " + Path("spaced") + " --output " + Path("txt") + " --format txt");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("txt")));
  run = RunPlucker("triangulate --quiet --input " + Path("spaced") + " --output " + Path("tri"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("--format bin"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("lines:"), std::string::npos) << "worked before refusing: " << run.output;
  EXPECT_FALSE(fs::exists(Path("tri")));
  EXPECT_EQ(
      RunPlucker("triangulate --quiet --format bin --input " + Path("spaced") + " --output " + Path("tri")).status, 0);
}

std::string WithFirstFocal(std::string cameras, const std::string& focal) {
  const size_t row = cameras.find("\n1 ");
  const size_t f = cameras.find(' ', cameras.find(' ', cameras.find(' ', cameras.find(' ', row + 1) + 1) + 1) + 1);
  const size_t end = cameras.find(' ', f + 1);
  return cameras.replace(f + 1, end - f - 1, focal);
}

TEST_F(CliReliabilityTest, RefineAndEvaluateRefuseUnusableIntrinsicsNamingTheCamera) {
  ASSERT_EQ(RunPlucker(Run("tri")).status, 0);
  const std::string cameras = ReadWholeFile(Path("tri/cameras.txt"));
  for (const char* focal : {"0", "1e300"}) {
    std::ofstream(Path("tri/cameras.txt"), std::ios::trunc) << WithFirstFocal(cameras, focal);
    const CommandResult refine =
        RunPlucker("refine --refine-intrinsics --input " + Path("tri") + " --output " + Path("refined"));
    EXPECT_EQ(refine.status, 1) << refine.output;
    EXPECT_NE(refine.output.find("camera 1 (PINHOLE"), std::string::npos) << refine.output;
    EXPECT_NE(refine.output.find("focal length"), std::string::npos) << refine.output;
    EXPECT_LT(std::count(refine.output.begin(), refine.output.end(), '\n'), 3) << refine.output;  // no Ceres log
    EXPECT_FALSE(fs::exists(Path("refined")));
    const CommandResult evaluate = RunPlucker("evaluate --reference " + Path("sim/reference") + " --estimate " +
                                              Path("tri") + " --json " + Path("e.json"));
    EXPECT_EQ(evaluate.status, 1) << evaluate.output;
    EXPECT_NE(evaluate.output.find(Path("tri") + ": camera 1 (PINHOLE"), std::string::npos) << evaluate.output;
    EXPECT_EQ(evaluate.output.find("nan"), std::string::npos) << evaluate.output;
    EXPECT_FALSE(fs::exists(Path("e.json")));
  }
}

TEST_F(CliReliabilityTest, ImportVggRefusesABadImageSizeNamingTheFile) {
  vgg::testing::SyntheticVggDirectory set("cli");
  ASSERT_TRUE(set.ok()) << set.error();
  fs::create_directories(set.File("images"));
  std::ofstream(set.File("images/toy.000.pgm")) << "P5\n-768 576\n255\n";
  const CommandResult run = RunPlucker("import-vgg --quiet --input " + set.path() + " --output " + Path("vgg"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("images/toy.000.pgm: PGM header: image size -768 x 576"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Path("vgg/input")));
  fs::remove(set.File("images/toy.000.pgm"));
  EXPECT_EQ(RunPlucker("import-vgg --quiet --input " + set.path() + " --output " + Path("vgg")).status, 0);
}

TEST_F(CliReliabilityTest, TwoViewOnLongerTracksUsesTheBestPairAndSaysSo) {
  const CommandResult run =
      RunPlucker("triangulate --points two-view --input " + Path("sim/input") + " --output " + Path("tri"));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("two-view: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("best-conditioned pair"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("points: 30 of 30 triangulated with two-view"), std::string::npos) << run.output;
}

// The model-writing subcommands (the command table of docs/cli.md), each with arguments that would work.
std::vector<std::string> ModelWritingCommands(const std::string& in, const std::string& out, const std::string& images,
                                              const std::string& vgg, const std::string& obj) {
  const std::string paths = " --input " + in + " --output " + out;
  return {"run --quiet" + paths,
          "run --quiet --images " + images + paths,
          "triangulate --quiet" + paths,
          "refine --quiet" + paths,
          "convert --format bin" + paths,
          "match-lines --quiet" + paths,
          "detect-lines --quiet --images " + images + paths,
          "map-lines --quiet --images " + images + paths,
          "simulate --quiet --output " + out,
          "demo --quiet --output " + out,
          "import-vgg --quiet --input " + vgg + " --output " + out,
          "import-lines --quiet --input " + obj + " --output " + out};
}

// Whether this build has the plug-ins a subcommand needs (detect-lines and map-lines need OpenCV).
bool Unavailable(const CommandResult& result) { return result.output.find("this build has no") != std::string::npos; }

// A second writer is refused by every model-writing subcommand, not only run: with the lock held here,
// each exits 1 naming the directory, and writes nothing.
TEST_F(CliReliabilityTest, EveryModelWritingSubcommandTakesTheOutputLock) {
  vgg::testing::SyntheticVggDirectory vgg("lock");
  ASSERT_TRUE(vgg.ok()) << vgg.error();
  std::ofstream(Path("map.obj")) << "v 0 0 0\nv 1 0 0\nl 1 2\n";
  colmap::DirectoryLock lock;
  ASSERT_TRUE(colmap::DirectoryLock::Acquire(Path("out"), &lock).ok());
  for (const std::string& command :
       ModelWritingCommands(Path("sim/input"), Path("out"), Path("sim"), vgg.path(), Path("map.obj"))) {
    const CommandResult result = RunPlucker(command);
    if (Unavailable(result)) continue;
    EXPECT_EQ(result.status, 1) << command << "\n" << result.output;
    EXPECT_NE(result.output.find(Path("out") + " is being written by another plucker process (pid " +
                                 std::to_string(::getpid()) + ")"),
              std::string::npos)
        << command << "\n"
        << result.output;
    EXPECT_FALSE(fs::exists(Path("out"))) << command;
  }
  lock.Release();
  EXPECT_EQ(RunPlucker(ModelWritingCommands(Path("sim/input"), Path("out"), "", "", "")[0]).status, 0);
}

// A bad input image_maps.txt is refused before any work by every subcommand that reads a model and
// writes one (the images folder, which detect-lines and map-lines would read next, is not even there).
TEST_F(CliReliabilityTest, EveryModelToModelSubcommandChecksItsInputBeforeAnyWork) {
  std::ofstream(Path("sim/input/image_maps.txt")) << "99 1 0 0 0 1 0\n";
  const std::vector<std::string> commands =
      ModelWritingCommands(Path("sim/input"), Path("out"), Path("no_images"), "", "");
  for (size_t i = 0; i < 8; ++i) {  // run … map-lines: the ones with a model --input
    const CommandResult result = RunPlucker(commands[i]);
    if (Unavailable(result)) continue;
    EXPECT_EQ(result.status, 1) << commands[i] << "\n" << result.output;
    EXPECT_NE(result.output.find("image_maps.txt:1: IMAGE_ID 99 is not an image of the model"), std::string::npos)
        << commands[i] << "\n"
        << result.output;
    EXPECT_FALSE(fs::exists(Path("out"))) << commands[i];
  }
  // With good maps, the images folder is checked before any work too.
  std::ofstream(Path("sim/input/image_maps.txt")) << "1 1 0.01 0 0 1 0\n";
  for (size_t i : {6, 7}) {  // detect-lines, map-lines
    const CommandResult result = RunPlucker(commands[i]);
    if (Unavailable(result)) continue;
    EXPECT_EQ(result.status, 1) << commands[i] << "\n" << result.output;
    EXPECT_NE(result.output.find(Path("no_images") + ": the images directory does not exist"), std::string::npos)
        << commands[i] << "\n"
        << result.output;
    EXPECT_FALSE(fs::exists(Path("out"))) << commands[i];
  }
}

// match-lines writes the model, image_maps.txt, lines2D_descriptors.bin and line_matches.txt as one
// unit: killed at every write and rename it leaves nothing or the complete output, a failing write at
// any file leaves nothing.
TEST_F(CliReliabilityTest, MatchLinesOutputWithDescriptorsAndMatchesIsOneUnit) {
  colmap::Reconstruction model;
  ASSERT_TRUE(colmap::ReadModel(Path("sim/input"), &model).ok());
  colmap::LineDescriptors descriptors;
  for (const auto& [key, segment] : model.segments2D) {
    colmap::LineDescriptor& d = descriptors[key.first][key.second];
    for (size_t i = 0; i < d.size(); ++i)
      d[i] = static_cast<uint8_t>(segment.line3D_id * 37 + i);  // alike along a track
  }
  ASSERT_TRUE(colmap::WriteModel(Path("described"), model, colmap::ModelFormat::kText, &descriptors,
                                 {{"image_maps.txt", ReadWholeFile(Path("sim/input/image_maps.txt"))}})
                  .ok());
  const std::string match =
      std::string(PLUCKER_CLI) + " match-lines --quiet --input " + Path("described") + " --output " + Path("out");
  ASSERT_EQ(std::system((match + " >/dev/null 2>&1").c_str()), 0);
  const auto expected = Snapshot(Path("out"));
  for (const char* file : {"lines2D_descriptors.bin", "line_matches.txt", "image_maps.txt", "lines2D.txt"}) {
    EXPECT_EQ(expected.count(file), 1u) << file;
  }
  for (const char* fault : {"kill", "fail"}) {
    int faults = 0;
    for (int step = 1;; ++step) {
      fs::remove_all(Path("out"));
      const std::string command =
          "PLUCKER_TEST_FAULT=" + std::string(fault) + ":" + std::to_string(step) + " " + match + " >/dev/null 2>&1";
      const int status = std::system(command.c_str());
      const auto seen = Snapshot(Path("out"));
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        EXPECT_EQ(seen, expected) << fault << " step " << step;
        break;
      }
      ++faults;
      EXPECT_EQ(seen, (std::map<std::string, std::string>{{"<absent>", ""}})) << fault << " at step " << step;
      // A failed writer removes its temporary; a killed one cannot (the next writer does).
      if (std::string(fault) == "fail") {
        EXPECT_EQ(Temporaries(dir_, "out"), 0) << fault << " step " << step;
      }
      ASSERT_LT(step, 200);
    }
    EXPECT_GE(faults, 3 * 8) << fault;  // 8 files
    EXPECT_EQ(Temporaries(dir_, "out"), 0) << fault;
  }
}

}  // namespace
}  // namespace plucker
