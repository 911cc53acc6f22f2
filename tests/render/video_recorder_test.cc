#include "render/video_recorder.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include "media_io/image_file.h"
#include "media_io/video_file.h"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

class VideoRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("testbed_render_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

// A moving bright square, so the encoder has real content and frames differ.
cv::Mat test_frame(int i) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(40, 90, 30));
  cv::rectangle(img, cv::Rect(5 * i, 60, 40, 40), cv::Scalar(255, 255, 255), cv::FILLED);
  return img;
}

int decoded_frames(const fs::path& mp4, cv::Size* size) {
  media_io::VideoFileReader cap(mp4.string());
  if (!cap.is_open()) {
    return -1;
  }
  int n = 0;
  cv::Mat frame;
  while (cap.read(frame)) {
    *size = frame.size();
    ++n;
  }
  return n;
}

int count_files(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    n += entry.is_regular_file() && entry.path().extension() == ".png" ? 1 : 0;
  }
  return n;
}

TEST_F(VideoRecorderTest, WritesDecodableMp4AndPngFramesPerCamera) {
  constexpr int kFrames = 30;
  {
    VideoRecorder rec(dir_, {"top", "side"}, 30.0, kWidth, kHeight, /*write_png_frames=*/true);
    for (int i = 0; i < kFrames; ++i) {
      rec.add_frame("top", test_frame(i));
      if (i % 2 == 0) {
        rec.add_frame("side", test_frame(i));
      }
    }
    EXPECT_EQ(rec.frames_written("top"), kFrames);
    EXPECT_EQ(rec.frames_written("side"), kFrames / 2);
    rec.close();
    EXPECT_FALSE(rec.is_open());
  }
  cv::Size size;
  EXPECT_EQ(decoded_frames(dir_ / "top.mp4", &size), kFrames);
  EXPECT_EQ(size, cv::Size(kWidth, kHeight));
  EXPECT_EQ(decoded_frames(dir_ / "side.mp4", &size), kFrames / 2);
  EXPECT_EQ(count_files(dir_ / "frames" / "top"), kFrames);
  EXPECT_EQ(count_files(dir_ / "frames" / "side"), kFrames / 2);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "top" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "top" / "frame_000029.png"));
  const cv::Mat png = media_io::read_image((dir_ / "frames" / "top" / "frame_000007.png").string());
  EXPECT_EQ(cv::norm(png, test_frame(7), cv::NORM_INF), 0.0) << "PNG must be lossless";
}

// The video shows the frames given, in order: each decoded frame is nearest (PSNR) to the
// frame of its own index among its neighbours, and close to it (H.264 at CRF 23 on flat colour
// and sharp edges: well above 30 dB; a swapped colour order or a shifted frame is far below).
TEST_F(VideoRecorderTest, TheVideoShowsTheFramesInOrderAndInTheirColours) {
  constexpr int kFrames = 24;
  {
    VideoRecorder rec(dir_, {"top"}, 30.0, kWidth, kHeight, false);
    for (int i = 0; i < kFrames; ++i) rec.add_frame("top", test_frame(i));
  }
  media_io::VideoFileReader video(dir_ / "top.mp4");
  ASSERT_TRUE(video.is_open());
  cv::Mat frame;
  int i = 0;
  double worst_db = 1e9;
  for (; video.read(frame) && i < 1000; ++i) {
    const double own = cv::PSNR(frame, test_frame(i));
    worst_db = std::min(worst_db, own);
    if (i > 0) {
      EXPECT_GT(own, cv::PSNR(frame, test_frame(i - 1)) + 3.0) << "frame " << i;
    }
    if (i + 1 < kFrames) {
      EXPECT_GT(own, cv::PSNR(frame, test_frame(i + 1)) + 3.0) << "frame " << i;
    }
  }
  EXPECT_EQ(i, kFrames);
  EXPECT_GT(worst_db, 32.0);
  // The background's colour, BGR (40, 90, 30), within 4:2:0 YUV's rounding (blue reads 36);
  // swapped channels would read (30, 90, 40).
  media_io::VideoFileReader again(dir_ / "top.mp4");
  ASSERT_TRUE(again.read(frame));
  const cv::Scalar background = cv::mean(frame(cv::Rect(0, 0, 40, 40)));
  EXPECT_NEAR(background[0], 40.0, 5.0);
  EXPECT_NEAR(background[1], 90.0, 5.0);
  EXPECT_NEAR(background[2], 30.0, 5.0);
}

TEST_F(VideoRecorderTest, AbortByExceptionStillLeavesPlayableFile) {
  try {
    VideoRecorder rec(dir_, {"top"}, 30.0, kWidth, kHeight, false);
    for (int i = 0; i < 10; ++i) {
      rec.add_frame("top", test_frame(i));
    }
    throw std::runtime_error("simulated crash mid-run");
  } catch (const std::runtime_error&) {
  }
  cv::Size size;
  EXPECT_EQ(decoded_frames(dir_ / "top.mp4", &size), 10);
  EXPECT_FALSE(fs::exists(dir_ / "frames"));
}

TEST_F(VideoRecorderTest, RejectsBadFramesAndUnknownCameras) {
  VideoRecorder rec(dir_, {"top"}, 30.0, kWidth, kHeight, false);
  EXPECT_THROW(rec.add_frame("nope", test_frame(0)), std::runtime_error);
  EXPECT_THROW(rec.frames_written("nope"), std::runtime_error);
  EXPECT_THROW(rec.add_frame("top", cv::Mat(10, 10, CV_8UC3)), std::runtime_error);
  cv::Mat gray;
  cv::cvtColor(test_frame(0), gray, cv::COLOR_BGR2GRAY);
  EXPECT_THROW(rec.add_frame("top", gray), std::runtime_error);
  rec.close();
  rec.close();  // idempotent
  EXPECT_THROW(rec.add_frame("top", test_frame(0)), std::runtime_error);
}

TEST_F(VideoRecorderTest, UnopenableWriterNamesPathAndFourcc) {
  fs::create_directories(dir_ / "top.mp4");  // a directory where the file should go
  try {
    VideoRecorder rec(dir_, {"top"}, 30.0, kWidth, kHeight, false);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("top.mp4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("avc1"), std::string::npos) << msg;
  }
}

TEST_F(VideoRecorderTest, RejectsOddSizesAndBadNames) {
  EXPECT_THROW(VideoRecorder(dir_, {"top"}, 30.0, 321, 240, false), std::runtime_error);
  EXPECT_THROW(VideoRecorder(dir_, {"a/b"}, 30.0, kWidth, kHeight, false), std::runtime_error);
  EXPECT_THROW(VideoRecorder(dir_, {"top", "top"}, 30.0, kWidth, kHeight, false),
               std::runtime_error);
  EXPECT_THROW(VideoRecorder(dir_, {"top"}, 0.0, kWidth, kHeight, false), std::runtime_error);
}

}  // namespace
}  // namespace testbed::render
