// media_io's PNG writer (libpng, no plugin) against OpenCV's own codecs in the plugin: the files
// decode to the very pixels written, as cv::imwrite's do, and writing one loads no plugin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "media_io/image_file.h"
#include "media_io/plugin_loader.h"
#include "media_io/png_file.h"

namespace testbed::media_io {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  // Per process: test cases run in parallel, and so may other build trees' tests.
  const fs::path dir =
      fs::temp_directory_path() / ("testbed_media_io_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// Noise over smooth gradients: both kinds of content a plot or a render has.
cv::Mat test_image(int type, unsigned seed) {
  cv::Mat image(37, 53, type);  // odd sizes: no row padding hides a stride error
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(0, 255);
  for (int r = 0; r < image.rows; ++r) {
    auto* row = image.ptr<unsigned char>(r);
    for (int i = 0; i < image.cols * image.channels(); ++i) {
      row[i] = static_cast<unsigned char>(r < image.rows / 2 ? noise(rng) : (3 * r + i) % 256);
    }
  }
  return image;
}

double max_difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return cv::norm(a, b, cv::NORM_INF);
}

TEST(PngFile, GreyBgrAndBgraDecodeToThePixelsWrittenWithoutLoadingThePlugin) {
  const bool loaded_before = plugin_loaded();
  const cv::Mat grey = test_image(CV_8UC1, 1);
  const cv::Mat bgr = test_image(CV_8UC3, 2);
  const cv::Mat bgra = test_image(CV_8UC4, 3);
  ASSERT_TRUE(write_image(temp_file("grey.png"), grey));
  ASSERT_TRUE(write_image(temp_file("bgr.PNG"), bgr));  // the extension in any case
  ASSERT_TRUE(write_image(temp_file("bgra.png"), bgra));
  if (!loaded_before) {
    EXPECT_FALSE(plugin_loaded()) << "a PNG write loaded OpenCV's codecs";
  }
  // OpenCV's decoder, in the plugin, is the independent reader.
  EXPECT_EQ(max_difference(read_image(temp_file("grey.png"), ImageColor::kAsIs), grey), 0.0);
  EXPECT_EQ(max_difference(read_image(temp_file("bgr.PNG"), ImageColor::kAsIs), bgr), 0.0);
  EXPECT_EQ(max_difference(read_image(temp_file("bgra.png"), ImageColor::kAsIs), bgra), 0.0);
  EXPECT_TRUE(plugin_loaded());
}

TEST(PngFile, TheSameFileAsCvImwriteByteForByte) {
  const cv::Mat bgr = test_image(CV_8UC3, 4);
  const fs::path ours = temp_file("ours.png");
  const fs::path opencv = temp_file("opencv.png");
  ASSERT_TRUE(write_png_file(ours, bgr));
  ASSERT_TRUE(plugin_api().write_image(opencv.string(), bgr));  // cv::imwrite itself
  const cv::Mat a = read_image(ours, ImageColor::kAsIs);
  const cv::Mat b = read_image(opencv, ImageColor::kAsIs);
  EXPECT_EQ(max_difference(a, b), 0.0);
  // The same zlib parameters, filter and chunks: the same bytes.
  std::ifstream a_in(ours, std::ios::binary), b_in(opencv, std::ios::binary);
  const std::string a_bytes((std::istreambuf_iterator<char>(a_in)), {});
  const std::string b_bytes((std::istreambuf_iterator<char>(b_in)), {});
  EXPECT_GT(a_bytes.size(), 1000u);
  EXPECT_TRUE(a_bytes == b_bytes) << a_bytes.size() << " vs " << b_bytes.size() << " bytes";
}

TEST(PngFile, AnUnwritablePathIsFalseAndLeavesNoFile) {
  const fs::path missing_dir = temp_file("no_such_dir") / "x.png";
  EXPECT_FALSE(write_image(missing_dir, test_image(CV_8UC3, 5)));
  EXPECT_FALSE(fs::exists(missing_dir));
  EXPECT_FALSE(write_png_file(temp_file("empty.png"), cv::Mat()));
  // Something that is not a regular file is written in place, never removed: a folder fails.
  const fs::path folder = temp_file("a_folder.png");
  fs::create_directories(folder);
  EXPECT_FALSE(write_image(folder, test_image(CV_8UC3, 7)));
  EXPECT_TRUE(fs::is_directory(folder));
}

TEST(PngFile, AWriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = temp_file("replace");
  fs::create_directories(dir);
  const fs::path file = dir / "frame.png";
  ASSERT_TRUE(write_image(file, test_image(CV_8UC3, 8)));
  const cv::Mat second = test_image(CV_8UC3, 9);
  ASSERT_TRUE(write_image(file, second));
  EXPECT_EQ(max_difference(read_image(file, ImageColor::kAsIs), second), 0.0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"frame.png"});
}

TEST(PngFile, OtherDepthsAndFormatsGoThroughOpenCv) {
  cv::Mat deep(20, 30, CV_16UC1);
  cv::randu(deep, 0, 65535);
  EXPECT_FALSE(png_writable(deep));
  ASSERT_TRUE(write_image(temp_file("deep.png"), deep));  // 16-bit PNG: cv::imwrite
  EXPECT_EQ(max_difference(read_image(temp_file("deep.png"), ImageColor::kAsIs), deep), 0.0);
  const cv::Mat bgr = test_image(CV_8UC3, 6);
  ASSERT_TRUE(write_image(temp_file("lossy.jpg"), bgr));
  const cv::Mat jpeg = read_image(temp_file("lossy.jpg"));
  ASSERT_EQ(jpeg.size(), bgr.size());
  EXPECT_GT(max_difference(jpeg, bgr), 0.0);  // JPEG is lossy: it did go through a JPEG encoder
}

}  // namespace
}  // namespace testbed::media_io
