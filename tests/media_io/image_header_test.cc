// Image sizes from headers: hand-written bytes from each format's specification, files that
// OpenCV's encoders wrote (an independent writer), and every cut-short prefix.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "media_io/image_file.h"
#include "media_io/image_header.h"

namespace testbed::media_io {
namespace {

namespace fs = std::filesystem;
using HeaderBytes = std::vector<std::uint8_t>;

void put_be32(HeaderBytes& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}
void put_le32(HeaderBytes& b, std::uint32_t v) {
  for (int s = 0; s <= 24; s += 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}

// The PNG signature and an IHDR chunk (length 13, type, width, height, depth 8, grey).
HeaderBytes png_header(std::uint32_t width, std::uint32_t height) {
  HeaderBytes b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  put_be32(b, width);
  put_be32(b, height);
  b.insert(b.end(), {8, 0, 0, 0, 0, 0, 0, 0, 0});  // depth, colour, methods, CRC (unchecked)
  return b;
}

// SOI, an APP0 (JFIF) segment of 16 bytes, a DHT marker segment (C4: not a frame), then SOF2
// (progressive) with height 0x0123 and width 0x0456.
HeaderBytes jpeg_header() {
  HeaderBytes b = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 'J', 'F', 'I', 'F',
                   0,    1,    1,    0,    0,    1,    0,   1,   0,   0};
  b.insert(b.end(), {0xff, 0xc4, 0x00, 0x04, 0x00, 0x00});
  b.insert(b.end(),
           {0xff, 0xff, 0xc2, 0x00, 0x0b, 0x08, 0x01, 0x23, 0x04, 0x56, 0x01, 0x01, 0x11, 0x00});
  return b;
}

// BITMAPFILEHEADER (14 bytes) and a 40-byte BITMAPINFOHEADER with a top-down (negative) height.
HeaderBytes bmp_header(std::int32_t width, std::int32_t height) {
  HeaderBytes b = {'B', 'M'};
  put_le32(b, 0);
  put_le32(b, 0);
  put_le32(b, 54);
  put_le32(b, 40);
  put_le32(b, static_cast<std::uint32_t>(width));
  put_le32(b, static_cast<std::uint32_t>(height));
  b.insert(b.end(), {1, 0, 24, 0});
  for (int i = 0; i < 24; ++i) b.push_back(0);
  return b;
}

TEST(ImageHeader, ReadsTheSizeOfHandWrittenHeaders) {
  auto png = image_size_from_header(png_header(70000, 40000));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->width_px, 70000u);
  EXPECT_EQ(png->height_px, 40000u);
  EXPECT_DOUBLE_EQ(png->pixels(), 2.8e9);
  auto jpeg = image_size_from_header(jpeg_header());
  ASSERT_TRUE(jpeg);
  EXPECT_EQ(jpeg->width_px, 0x456u);
  EXPECT_EQ(jpeg->height_px, 0x123u);
  auto bmp = image_size_from_header(bmp_header(640, -480));
  ASSERT_TRUE(bmp);
  EXPECT_EQ(bmp->width_px, 640u);
  EXPECT_EQ(bmp->height_px, 480u);
}

TEST(ImageHeader, EveryCutShortOrZeroSizedHeaderHasNoSize) {
  // The size's last byte: IHDR's height (PNG), SOF2's width after the APP0, DHT and a fill
  // byte (JPEG), the DIB header's height (BMP). Every prefix short of it has no size.
  const std::pair<HeaderBytes, std::size_t> cases[] = {
      {png_header(3, 2), 24}, {jpeg_header(), 36}, {bmp_header(3, 2), 26}};
  for (const auto& [whole, needed] : cases) {
    for (std::size_t n = 0; n <= whole.size(); ++n) {
      EXPECT_EQ(image_size_from_header(std::span(whole.data(), n)).has_value(), n >= needed)
          << "prefix of " << n << " bytes, " << needed << " needed";
    }
  }
  EXPECT_FALSE(image_size_from_header(png_header(0, 10)));
  EXPECT_FALSE(image_size_from_header(bmp_header(-5, 10)));
  HeaderBytes no_frame = {0xff, 0xd8, 0xff, 0xda, 0x00, 0x02};  // a scan before any frame header
  EXPECT_FALSE(image_size_from_header(no_frame));
  HeaderBytes zero_length = {0xff, 0xd8, 0xff, 0xe1,
                             0x00, 0x00, 0xff, 0xc0};  // length < 2: no loop
  EXPECT_FALSE(image_size_from_header(zero_length));
  // Stray bytes between two segments (libjpeg warns and goes on): the frame is still found.
  HeaderBytes stray = jpeg_header();
  stray.insert(stray.begin() + 20, {0x00, 0x12, 0x34});
  const auto found = image_size_from_header(stray);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->width_px, 0x456u);
}

TEST(ImageHeader, AgreesWithTheFilesOpenCvWrites) {
  const fs::path dir = fs::temp_directory_path() / ("image_header_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const cv::Mat image(37, 91, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const char* name : {"a.png", "a.jpg", "a.bmp"}) {
    ASSERT_TRUE(write_image(dir / name, image)) << name;
    const auto size = image_size(dir / name);
    ASSERT_TRUE(size) << name;
    EXPECT_EQ(size->width_px, 91u) << name;
    EXPECT_EQ(size->height_px, 37u) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::media_io
