// Reading images (image_header.h, image_file.h): the header parser against OpenCV's own decoder on files
// OpenCV wrote, files cut short, files that are not images, sizes against the camera and the limit.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "plucker/opencv/image_file.h"
#include "plucker/opencv/image_header.h"
#include "support/synthetic_images.h"
#include "support/test_directory.h"

namespace plucker::opencv {
namespace {

namespace fs = std::filesystem;

// An image with edges, so that JPEG and PNG hold real compressed data.
cv::Mat Picture(int width, int height) {
  return testing::RenderRegion(
      width, height, [](const Eigen::Vector2d& p) { return p.x() + 2 * p.y() < 90; }, 2);
}

std::string Encoded(const std::string& extension, const cv::Mat& image) {
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes)) << extension;
  return std::string(bytes.begin(), bytes.end());
}

class ImageFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_image_file"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// The size the header gives is the size OpenCV decodes, for every format plucker parses.
TEST_F(ImageFileTest, HeaderSizeIsTheDecodedSizeForEveryParsedFormat) {
  for (const auto& [extension, format] : std::vector<std::pair<std::string, std::string>>{
           {".png", "PNG"}, {".jpg", "JPEG"}, {".pgm", "PNM"}, {".ppm", "PNM"}, {".bmp", "BMP"}}) {
    for (const auto& [width, height] : std::vector<std::pair<int, int>>{{97, 61}, {64, 300}, {1, 1}}) {
      cv::Mat image = Picture(width, height);
      if (extension == ".ppm") cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
      const std::string bytes = Encoded(extension, image);
      ImageHeader header;
      std::string error;
      ASSERT_EQ(ParseImageHeader(bytes, &header, &error), HeaderResult::kParsed) << extension << ": " << error;
      const cv::Mat decoded = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
      EXPECT_EQ(header.format, format);
      EXPECT_EQ(header.width, static_cast<uint64_t>(decoded.cols)) << extension;
      EXPECT_EQ(header.height, static_cast<uint64_t>(decoded.rows)) << extension;
      EXPECT_FALSE(header.truncated) << extension << ": " << header.why;
    }
  }
}

TEST_F(ImageFileTest, FilesCutShortAreTruncatedAndRefusedBeforeDecoding) {
  const cv::Mat image = Picture(200, 150);
  for (const std::string extension : {".png", ".jpg", ".pgm"}) {
    const std::string whole = Encoded(extension, image);
    const std::string path = Write("cut" + extension, whole.substr(0, whole.size() / 2));
    cv::Mat read;
    const Status status = ReadImageFile(path, {}, &read);
    EXPECT_FALSE(status.ok()) << extension;
    EXPECT_NE(status.message().find("truncated"), std::string::npos) << status.message();
    EXPECT_TRUE(read.empty());
    // OpenCV alone would have returned an image for the cut JPEG (grey below the cut): the check is ours.
    EXPECT_TRUE(ReadImageFile(Write("whole" + extension, whole), {}, &read).ok()) << extension;
    EXPECT_EQ(read.cols, 200);
  }
}

// Phones append data after a JPEG's end-of-image marker (motion photos, MPF): still a whole image.
TEST_F(ImageFileTest, DataAfterTheJpegEndMarkerIsAllowed) {
  const std::string path = Write("trailer.jpg", Encoded(".jpg", Picture(80, 60)) + std::string(5000, '\x42'));
  cv::Mat read;
  EXPECT_TRUE(ReadImageFile(path, {}, &read).ok());
  EXPECT_EQ(read.rows, 60);
}

// A header claiming more pixels than the limit, or a size other than the camera's, is refused without
// decoding (OpenCV would throw, or allocate, for 100000 × 100000).
TEST_F(ImageFileTest, HugeOrMismatchedHeadersAreRefusedBeforeDecoding) {
  const std::string huge = Write("huge.pgm", "P5 100000 100000 255\n" + std::string(1000, '\0'));
  cv::Mat read;
  Status status = ReadImageFile(huge, {}, &read);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("its header says 100000 x 100000 px, above the limit"), std::string::npos)
      << status.message();
  ImageReadOptions camera;
  camera.expected_width = 384;
  camera.expected_height = 288;
  camera.camera = "camera 2";
  status = ReadImageFile(huge, camera, &read);
  EXPECT_FALSE(status.ok());
  const std::string small = Write("small.png", Encoded(".png", Picture(100, 80)));
  status = ReadImageFile(small, camera, &read);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "its header says 100 x 80 px, but its camera 2 is 384 x 288 px");
  ImageReadOptions limit;
  limit.max_pixels = 100 * 80 - 1;
  EXPECT_FALSE(ReadImageFile(small, limit, &read).ok());
  limit.max_pixels = 100 * 80;
  EXPECT_TRUE(ReadImageFile(small, limit, &read).ok());
}

// Found by the image_header fuzzer: a PNM size of 14 digits was read (the bound was checked before the
// last digit was added), beyond what the header fields are documented to hold.
TEST_F(ImageFileTest, PnmSizesBeyondTwoToTheFortyAreMalformed) {
  ImageHeader header;
  std::string error;
  EXPECT_EQ(ParseImageHeader("P5\n01\n\n#\n30005080299000\n069\xFF\xFF", &header, &error), HeaderResult::kMalformed);
  EXPECT_EQ(ParseImageHeader("P5 1099511627776 1 255\n", &header, &error), HeaderResult::kParsed);  // 2^40
  EXPECT_EQ(header.width, uint64_t{1} << 40);
  EXPECT_EQ(ParseImageHeader("P5 1099511627777 1 255\n", &header, &error), HeaderResult::kMalformed);
}

TEST_F(ImageFileTest, WhatIsNotAnImageFileIsNamedForWhatItIs) {
  cv::Mat read;
  auto message = [&](const std::string& path) { return ReadImageFile(path, {}, &read).message(); };
  fs::create_directories(Path("folder.png"));
  EXPECT_EQ(message(Path("folder.png")), "a directory, not an image");
  ASSERT_EQ(::mkfifo(Path("fifo.png").c_str(), 0600), 0);
  EXPECT_EQ(message(Path("fifo.png")), "a FIFO, not an image (not opened: reading it could block)");
  fs::create_symlink(Path("loop_b.png"), Path("loop_a.png"));
  fs::create_symlink(Path("loop_a.png"), Path("loop_b.png"));
  EXPECT_EQ(message(Path("loop_a.png")), "a symlink loop, not an image");
  fs::create_symlink("/dev/zero", Path("zero.png"));
  EXPECT_EQ(message(Path("zero.png")), "a character device, not an image");
  fs::create_symlink(Path("nowhere.png"), Path("dangling.png"));
  EXPECT_EQ(message(Path("dangling.png")), "a dangling symlink");
  EXPECT_EQ(message(Path("absent.png")), "no such file");
  EXPECT_EQ(message(Write("empty.png", "")), "an empty file");
  EXPECT_EQ(message(Write("text.png", "not an image at all")), "OpenCV cannot decode it");
  EXPECT_EQ(message(Write("bad.png", std::string("\x89PNG\r\n\x1A\n", 8) + "xx")),
            "a broken image header: a PNG without its IHDR header");
}

TEST_F(ImageFileTest, ColourAndGreyReadsHaveTheirChannels) {
  const std::string path = Write("picture.png", Encoded(".png", Picture(40, 30)));
  cv::Mat read;
  ASSERT_TRUE(ReadImageFile(path, {}, &read).ok());
  EXPECT_EQ(read.channels(), 1);
  ImageReadOptions colour;
  colour.colour = true;
  ASSERT_TRUE(ReadImageFile(path, colour, &read).ok());
  EXPECT_EQ(read.channels(), 3);
}

}  // namespace
}  // namespace plucker::opencv
