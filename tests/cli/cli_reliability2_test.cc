// The command line under the failures of issue 21: outputs that are, lie inside or alias an input;
// images that cannot be decoded, are not files, claim huge sizes or are cut short; bounds on options
// that allocate; imports that must read back; evaluations that could not align. Each case runs the
// failure the issue reported and checks that it is refused or skipped by name, that nothing aborts
// (exit 134) and that no input changes.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "plucker/colmap/io/reconstruction_io.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

// Every file under `dir` (relative path → contents; directories as "<dir>").
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files[entry.path().lexically_relative(dir).string()] = entry.is_directory()      ? "<dir>"
                                                           : entry.is_regular_file() ? ReadWholeFile(entry.path())
                                                                                     : "<other>";
  }
  return files;
}

bool Has(const CommandResult& run, const std::string& text) { return run.output.find(text) != std::string::npos; }

class CliReliability2Test : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshTestDirectory("plucker_cli_reliability2");
    ASSERT_EQ(
        RunPlucker("simulate --quiet --views 5 --lines 12 --points 40 --width 320 --height 240 --output " + Path("sim"))
            .status,
        0);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// 1. evaluate --json into a file of an input model (directly, through a symlink, or as a hard link) is
// refused without and with --overwrite; an existing --json file needs --overwrite, like every writer.
TEST_F(CliReliability2Test, EvaluateJsonNeverWritesIntoAnInput) {
  ASSERT_EQ(RunPlucker("triangulate --quiet --input " + Path("sim/input") + " --output " + Path("tri")).status, 0);
  const std::string models = " --reference " + Path("sim/reference") + " --estimate " + Path("tri");
  const auto reference = Snapshot(Path("sim/reference")), estimate = Snapshot(Path("tri"));
  fs::create_symlink(Path("sim/reference/images.txt"), Path("link.json"));
  fs::create_hard_link(Path("tri/cameras.txt"), Path("hard.json"));
  for (const std::string& json : {Path("tri/lines3D.txt"), Path("sim/reference/new.json"), Path("link.json"),
                                  Path("hard.json"), Path("tri/../tri/points3D.txt")}) {
    for (const char* overwrite : {"", " --overwrite"}) {
      const CommandResult run = RunPlucker("evaluate" + models + " --json " + json + overwrite);
      EXPECT_EQ(run.status, 1) << json << overwrite << "\n" << run.output;
      EXPECT_TRUE(Has(run, "inputs are never written")) << run.output;
    }
  }
  EXPECT_EQ(Snapshot(Path("sim/reference")), reference);
  EXPECT_EQ(Snapshot(Path("tri")), estimate);
  ASSERT_EQ(RunPlucker("evaluate" + models + " --json " + Path("e.json")).status, 0);
  const CommandResult again = RunPlucker("evaluate" + models + " --json " + Path("e.json"));
  EXPECT_EQ(again.status, 1);
  EXPECT_TRUE(Has(again, "exists (pass --overwrite to replace it)")) << again.output;
  EXPECT_EQ(RunPlucker("evaluate" + models + " --json " + Path("e.json") + " --overwrite").status, 0);
}

// 2. export and render with --overwrite into any file of their input (the descriptors included).
TEST_F(CliReliability2Test, ExportAndRenderNeverWriteIntoTheirInputEvenWithOverwrite) {
  std::ofstream(Path("sim/reference/lines2D_descriptors.bin")) << "not touched";
  const auto before = Snapshot(Path("sim/reference"));
  fs::create_hard_link(Path("sim/reference/lines3D.txt"), Path("hard.ply"));
  std::vector<std::string> commands;
  for (const std::string& output : {Path("sim/reference/lines2D_descriptors.bin"), Path("hard.ply")}) {
    commands.push_back("export --format ply --input " + Path("sim/reference") + " --output " + output);
#ifdef PLUCKER_HAVE_OPENCV
    commands.push_back("render --input " + Path("sim/reference") + " --output " + output);
#endif
  }
  for (const std::string& command : commands) {
    const CommandResult run = RunPlucker(command + " --overwrite");
    EXPECT_EQ(run.status, 1) << command << "\n" << run.output;
    EXPECT_TRUE(Has(run, "inputs are never written")) << run.output;
  }
  EXPECT_EQ(Snapshot(Path("sim/reference")), before);
}

// Model writers: an --output inside the input, or a symlink to it, is refused before the lock file is
// made (it would land inside the input).
TEST_F(CliReliability2Test, ModelOutputsInsideOrAliasingTheInputAreRefused) {
  const auto before = Snapshot(Path("sim/input"));
  fs::create_directory_symlink(Path("sim/input"), Path("alias"));
  for (const std::string& output : {Path("sim/input/refined"), Path("alias"), Path("alias/refined")}) {
    const CommandResult run =
        RunPlucker("triangulate --quiet --input " + Path("sim/input") + " --output " + output + " --overwrite");
    EXPECT_EQ(run.status, 1) << output << "\n" << run.output;
    EXPECT_TRUE(Has(run, "inputs are never written")) << run.output;
  }
  EXPECT_EQ(Snapshot(Path("sim/input")), before);
}

// 5. Options that size an allocation are bounded: a usage error (2), not an abort.
TEST_F(CliReliability2Test, OptionsThatAllocateAreBounded) {
  const std::string model = " --input " + Path("sim/reference") + " --output " + Path("out");
  for (const std::string& args :
       {"render --width 100000" + model, "render --height 100000" + model, "refine --threads 100000" + model,
        "detect-lines --max-image-size 1000000 --images " + Path("sim") + model,
        "simulate --views 2000000000 --output " + Path("out")}) {
    const CommandResult run = RunPlucker(args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.output;
    EXPECT_TRUE(Has(run, "must be at most")) << run.output;
  }
  EXPECT_FALSE(fs::exists(Path("out")));
#ifdef PLUCKER_HAVE_OPENCV
  // Within the bounds, but too wide for its height: the title band would not fit (it used to abort).
  const CommandResult run = RunPlucker("render --width 16384 --height 200 --input " + Path("sim/reference") +
                                       " --output " + Path("wide.png"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_TRUE(Has(run, "needs a height of at least")) << run.output;
  EXPECT_FALSE(fs::exists(Path("wide.png")));
#endif
}

// 6, 7. What import-lines accepts reads back: coordinates beyond ±1e100 and PLY ids beyond 2^32 − 1 are
// refused, naming the file, and nothing is written.
TEST_F(CliReliability2Test, ImportLinesRefusesWhatTheModelReadersWouldRefuse) {
  std::ofstream(Path("far.obj")) << "v 1e300 0 0\nv 0 1 0\nl 1 2\n";
  std::ofstream(Path("id.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                                   "property double z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                                   "property double line3d_id\nend_header\n0 0 0\n1 0 0\n0 1 4294967296\n";
  for (const char* file : {"far.obj", "id.ply"}) {
    const CommandResult run = RunPlucker("import-lines --input " + Path(file) + " --output " + Path("imported"));
    EXPECT_EQ(run.status, 1) << file << "\n" << run.output;
    EXPECT_TRUE(Has(run, Path(file))) << run.output;
    EXPECT_FALSE(fs::exists(Path("imported"))) << file;
  }
  std::ofstream(Path("near.obj")) << "v 1e99 0 0\nv 0 1 0\nl 1 2\n";
  ASSERT_EQ(RunPlucker("import-lines --input " + Path("near.obj") + " --output " + Path("imported")).status, 0);
  colmap::Reconstruction model;
  EXPECT_TRUE(colmap::ReadModel(Path("imported"), &model).ok());
}

// 13. An alignment asked for and impossible says so (stdout and the JSON), instead of a silent false.
TEST_F(CliReliability2Test, AnAlignmentThatCannotBeAppliedSaysWhy) {
  ASSERT_EQ(RunPlucker("export --format obj --input " + Path("sim/reference") + " --output " + Path("map.obj")).status,
            0);
  ASSERT_EQ(RunPlucker("import-lines --quiet --input " + Path("map.obj") + " --output " + Path("bare")).status, 0);
  CommandResult run = RunPlucker("evaluate --match geometric --align cameras --reference " + Path("bare") +
                                 " --estimate " + Path("sim/reference") + " --json " + Path("e.json"));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(Has(run, "NOT aligned (--align cameras): no images (by NAME) are in both models; 3 are needed"))
      << run.output;
  EXPECT_NE(ReadWholeFile(Path("e.json")).find("\"aligned_reason\": \"no images (by NAME)"), std::string::npos);
  run = RunPlucker("evaluate --match geometric --align points --reference " + Path("sim/reference") + " --estimate " +
                   Path("bare"));
  EXPECT_TRUE(Has(run, "NOT aligned (--align points): no 3D points (by POINT3D_ID) are in both models")) << run.output;
}

#ifdef PLUCKER_HAVE_OPENCV
// The simulated model's images, drawn at the camera's size (edges to detect), one per image NAME.
class ImagesTest : public CliReliability2Test {
 protected:
  void SetUp() override {
    CliReliability2Test::SetUp();
    ASSERT_TRUE(colmap::ReadModel(Path("sim/input"), &model_).ok());
    fs::create_directories(Path("images"));
    for (const auto& [id, image] : model_.images) {
      names_.push_back(image.name);
      cv::Mat picture(240, 320, CV_8U, cv::Scalar(40));
      cv::rectangle(picture, {60 + 10 * static_cast<int>(id), 50}, {250, 190}, cv::Scalar(210), cv::FILLED);
      cv::line(picture, {20, 220}, {300, 30}, cv::Scalar(160), 3);
      ASSERT_TRUE(cv::imwrite(Path("images/" + image.name), picture));
    }
    ASSERT_GE(names_.size(), 5u);
  }
  std::string Image(size_t k) const { return Path("images/" + names_[k]); }
  colmap::Reconstruction model_;
  std::vector<std::string> names_;
};

// 3, 4, 9, 10, 12. One good image and three hostile ones (a header claiming 100000 × 100000, a FIFO, a
// JPEG cut to half its bytes): every image command names each for what it is, completes the rest,
// exits 1 (the same code everywhere), never aborts or hangs.
TEST_F(ImagesTest, HostileImagesAreNamedAndSkippedByEveryCommandWithOneExitCode) {
  std::ofstream(Image(1), std::ios::trunc) << "P5 100000 100000 255\n" << std::string(4096, '\0');
  fs::remove(Image(2));
  ASSERT_EQ(::mkfifo(Image(2).c_str(), 0600), 0);
  std::vector<uchar> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", cv::imread(Image(0), cv::IMREAD_GRAYSCALE), jpeg));
  std::ofstream(Image(3), std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(jpeg.size() / 2));
  // A model as COLMAP writes it (no line files), so that run detects and maps lines as map-lines does.
  fs::create_directories(Path("sparse"));
  for (const char* file : {"cameras.txt", "images.txt", "points3D.txt"}) {
    fs::copy_file(Path("sim/input/") + file, Path("sparse/") + file);
  }
  const std::string in = " --input " + Path("sparse") + " --images " + Path("images");
  for (const std::string command : {"detect-lines", "map-lines", "run"}) {
    const CommandResult run = RunPlucker(command + " --quiet" + in + " --output " + Path(command));
    EXPECT_EQ(run.status, 1) << command << "\n" << run.output;
    EXPECT_TRUE(Has(run, "its header says 100000 x 100000 px, above the limit")) << command << "\n" << run.output;
    EXPECT_TRUE(Has(run, names_[2] + " (image")) << run.output;
    EXPECT_TRUE(Has(run, "a FIFO, not an image")) << command << "\n" << run.output;
    EXPECT_TRUE(Has(run, "truncated: the JPEG has no end-of-image marker")) << command << "\n" << run.output;
    EXPECT_TRUE(Has(run, "3 of 5 images were skipped (above)")) << command << "\n" << run.output;  // and written
    EXPECT_TRUE(fs::exists(Path(command + "/lines2D.txt"))) << command;
  }
  EXPECT_TRUE(fs::exists(Path("detect-lines/lines2D.txt")));  // written from the good image
  const CommandResult overlay = RunPlucker("overlay --quiet --model " + Path("detect-lines") + " --images " +
                                           Path("images") + " --output " + Path("overlay"));
  EXPECT_EQ(overlay.status, 1) << overlay.output;
  EXPECT_TRUE(Has(overlay, "a FIFO, not an image")) << overlay.output;
  EXPECT_TRUE(Has(overlay, "its header says 100000 x 100000 px")) << overlay.output;
  EXPECT_TRUE(fs::exists(Path("overlay/" + names_[0] + ".png")));
  EXPECT_FALSE(fs::exists(Path("overlay/" + names_[2] + ".png")));
}

// 8, 12. overlay checks the image size against the camera as detect-lines does; directories, symlink
// loops and devices named like images are named for what they are.
TEST_F(ImagesTest, OverlayChecksSizesAndNamesWhatIsNotAnImage) {
  ASSERT_TRUE(cv::imwrite(Image(1), cv::Mat(1, 1, CV_8U, cv::Scalar(0))));
  fs::remove(Image(2));
  fs::create_directories(Image(2));
  fs::remove(Image(3));
  fs::create_symlink("/dev/zero", Image(3));
  const CommandResult run = RunPlucker("overlay --quiet --model " + Path("sim/input") + " --images " + Path("images") +
                                       " --output " + Path("overlay"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_TRUE(Has(run, "its header says 1 x 1 px, but its camera")) << run.output;
  EXPECT_TRUE(Has(run, "a directory, not an image")) << run.output;
  EXPECT_TRUE(Has(run, "a character device, not an image")) << run.output;
}

// 11. map-lines refuses a broken lines2D_descriptors.bin in its input, as match-lines and run do.
TEST_F(ImagesTest, MapLinesRefusesABrokenDescriptorFile) {
  const std::string in = " --images " + Path("images");
  ASSERT_EQ(
      RunPlucker("detect-lines --quiet --input " + Path("sim/input") + in + " --output " + Path("detected")).status, 0);
  std::string bytes = ReadWholeFile(Path("detected/lines2D_descriptors.bin"));
  ASSERT_GT(bytes.size(), 12u);
  bytes[8] = 2;  // version 2
  std::ofstream(Path("detected/lines2D_descriptors.bin"), std::ios::binary | std::ios::trunc) << bytes;
  const CommandResult run =
      RunPlucker("map-lines --quiet --input " + Path("detected") + in + " --output " + Path("map"));
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_TRUE(Has(run, Path("detected/lines2D_descriptors.bin"))) << run.output;
  EXPECT_FALSE(fs::exists(Path("map")));
}
#endif

}  // namespace
}  // namespace plucker::testing
