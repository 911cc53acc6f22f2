// Stage 1: files in, ink masks out, and a clear error for every kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include "media_io/image_file.h"

#include "drawing/image_input.h"

namespace testbed::drawing {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d =
      fs::temp_directory_path() /
      ("drawing_input_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LoadGreyImage, ReadsPngJpegAndBmpAsGrey) {
  const fs::path dir = temp_dir();
  cv::Mat colour(20, 30, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::line(colour, {2, 10}, {27, 10}, cv::Scalar(0, 0, 0), 3);
  for (const char* ext : {".png", ".jpg", ".JPEG", ".bmp"}) {
    const fs::path f = dir / (std::string("img") + ext);
    ASSERT_TRUE(media_io::write_image(f.string(), colour)) << f;
    const cv::Mat g = load_grey_image(f);
    EXPECT_EQ(g.type(), CV_8U);
    EXPECT_EQ(g.size(), cv::Size(30, 20));
    EXPECT_LT(g.at<unsigned char>(10, 15), 40) << ext;  // the line is dark
    EXPECT_GT(g.at<unsigned char>(2, 15), 215) << ext;  // the ground light
  }
}

TEST(LoadGreyImage, NamesTheFileForEveryBadInput) {
  const fs::path dir = temp_dir();
  EXPECT_NE(
      error_of([&] { load_grey_image(dir / "missing.png"); }).find("missing.png: no such file"),
      std::string::npos);
  std::ofstream(dir / "notes.txt") << "hello";
  EXPECT_NE(error_of([&] { load_grey_image(dir / "notes.txt"); }).find("not a PNG, JPEG or BMP"),
            std::string::npos);
  std::ofstream(dir / "fake.png") << "this is not a PNG file";
  const std::string e = error_of([&] { load_grey_image(dir / "fake.png"); });
  EXPECT_NE(e.find("fake.png"), std::string::npos) << e;
  EXPECT_NE(e.find("not a readable png image"), std::string::npos) << e;
}

// A PNG of a few bytes whose header claims 2^31 pixels made OpenCV throw cv::Exception out of
// `testbed validate` (exit 134); a 20000 x 20000 one kept it planning for minutes at 2.9 GB.
// The size is read from the header and refused before anything is decoded.
TEST(LoadGreyImage, RefusesAnImageOverThePixelLimitFromItsHeader) {
  const fs::path dir = temp_dir();
  // Signature, IHDR (65536 x 32768, 8-bit grey), a 10-byte IDAT, IEND: 67 bytes.
  const unsigned char huge_png[] = {
      0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0,    0,   13,  'I',  'H',  'D',  'R', 0,
      1,    0,   0,   0,   0,    0x80, 0,    8,    0,    0,    0,   0,   0,    0,    0,    0,   0,
      0,    0,   10,  'I', 'D',  'A',  'T',  0x78, 0x9c, 0x63, 0,   1,   0,    0,    5,    0,   1,
      0,    0,   0,   0,   0,    0,    0,    0,    'I',  'E',  'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::ofstream(dir / "huge.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(huge_png), sizeof huge_png);
  const std::string e = error_of([&] { load_grey_image(dir / "huge.png"); });
  EXPECT_NE(e.find("huge.png: 65536 x 32768 pixels (2147.5 megapixels) is over the limit of "
                   "40.0 megapixels (task.image.max_megapixels)"),
            std::string::npos)
      << e;
  // Just over and just under a limit, with a real image: 30 x 20 = 600 pixels.
  const cv::Mat small(20, 30, CV_8UC1, cv::Scalar(128));
  ASSERT_TRUE(media_io::write_image(dir / "small.png", small));
  EXPECT_NE(error_of([&] { load_grey_image(dir / "small.png", 599); }).find("over the limit"),
            std::string::npos);
  EXPECT_EQ(load_grey_image(dir / "small.png", 600).size(), cv::Size(30, 20));
}

TEST(Binarize, OtsuSeparatesDarkLinesFromALightGround) {
  cv::Mat g(40, 60, CV_8U, cv::Scalar(210));
  cv::line(g, {5, 20}, {55, 20}, cv::Scalar(40), 3);
  const cv::Mat mask = binarize(g, {});
  EXPECT_EQ(mask.at<unsigned char>(20, 30), 255);
  EXPECT_EQ(mask.at<unsigned char>(5, 30), 0);
  cv::Mat expected;
  cv::compare(g, 125, expected, cv::CMP_LT);
  EXPECT_EQ(cv::countNonZero(mask != expected), 0);
  // Inverted: light lines on dark.
  cv::Mat inv;
  cv::bitwise_not(g, inv);
  BinarizeOptions o;
  o.invert = true;
  EXPECT_EQ(cv::countNonZero(binarize(inv, o) != mask), 0);
  // A fixed threshold.
  o = {};
  o.threshold = 30;  // below the line's grey: nothing is ink
  EXPECT_NE(error_of([&] { binarize(g, o); }).find("no ink"), std::string::npos);
}

TEST(Binarize, RemovesSpecksButKeepsLines) {
  cv::Mat g(40, 60, CV_8U, cv::Scalar(255));
  cv::line(g, {5, 20}, {55, 20}, cv::Scalar(0), 3);
  cv::rectangle(g, {10, 5}, {11, 6}, cv::Scalar(0), cv::FILLED);  // a 2 x 2 speck
  BinarizeOptions o;
  o.min_speck_area_px = 5;
  const cv::Mat mask = binarize(g, o);
  EXPECT_EQ(mask.at<unsigned char>(5, 10), 0);
  EXPECT_EQ(mask.at<unsigned char>(20, 30), 255);
  EXPECT_EQ(cv::countNonZero(mask), cv::countNonZero(binarize(g, {})) - 4);
}

TEST(Binarize, RefusesImagesOfOneGreyLevel) {
  EXPECT_NE(
      error_of([] { binarize(cv::Mat(10, 10, CV_8U, cv::Scalar(255)), {}); }).find("all white"),
      std::string::npos);
  EXPECT_NE(error_of([] { binarize(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), {}); }).find("all black"),
            std::string::npos);
  // Only specks: nothing left.
  cv::Mat g(40, 40, CV_8U, cv::Scalar(255));
  g.at<unsigned char>(10, 10) = 0;
  BinarizeOptions o;
  o.min_speck_area_px = 4;
  EXPECT_NE(error_of([&] { binarize(g, o); }).find("no ink left"), std::string::npos);
}

}  // namespace
}  // namespace testbed::drawing
