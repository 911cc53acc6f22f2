// The frame writer between the render loop and the encoders: every frame written, in order, even
// when the loop outruns the writer (the queue is bounded: add() then waits, it never drops), and
// a failed write surfaces on the loop's thread.
#include "render/async_frame_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include "media_io/image_file.h"
#include "media_io/video_file.h"

namespace testbed::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 160;
constexpr int kHeight = 120;

fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::temp_directory_path() /
                 ("testbed_async_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// Frame i: a grey level of i (so frames are told apart after the round trip) and a moving square.
cv::Mat frame(int i) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(i, i, i));
  cv::rectangle(img, cv::Rect(2 * i % (kWidth - 20), 40, 20, 20), cv::Scalar(255, 255, 255),
                cv::FILLED);
  return img;
}

TEST(AsyncFrameWriter, WritesEveryFrameInOrderWhenTheLoopOutrunsIt) {
  const fs::path dir = test_dir();
  constexpr int kFrames = 40;
  std::vector<int> png_order;  // the grey level of each still, in the order written
  {
    VideoRecorder recorder(dir, {"cam"}, 30.0, kWidth, kHeight, false);
    // A still writer slower than the loop (2 ms per still): the 4-frame queue fills.
    AsyncFrameWriter writer(
        recorder,
        [&png_order](const fs::path& file, const cv::Mat& img) {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          png_order.push_back(img.at<cv::Vec3b>(0, 0)[0]);
          media_io::write_image(file.string(), img);
        },
        4);
    for (int i = 0; i < kFrames; ++i) {
      writer.add("cam", frame(i), dir / ("still_" + std::to_string(i) + ".png"));
    }
    writer.close();
    EXPECT_EQ(recorder.frames_written("cam"), kFrames);
    EXPECT_LE(writer.max_depth(), 4u);
    EXPECT_GT(writer.waits(), 0u) << "the queue never filled: the test did not outrun the writer";
    recorder.close();
  }
  ASSERT_EQ(png_order.size(), static_cast<size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) EXPECT_EQ(png_order[static_cast<size_t>(i)], i);
  const cv::Mat still = media_io::read_image((dir / "still_17.png").string());
  ASSERT_FALSE(still.empty());
  EXPECT_EQ(cv::norm(still, frame(17), cv::NORM_INF), 0.0);  // PNG is lossless
  media_io::VideoFileReader cap((dir / "cam.mp4").string());
  ASSERT_TRUE(cap.is_open());
  int decoded = 0;
  cv::Mat f;
  while (cap.read(f) && decoded < 1000) ++decoded;
  EXPECT_EQ(decoded, kFrames);
  fs::remove_all(dir);
}

TEST(AsyncFrameWriter, AFailedWriteIsRethrownOnTheLoopsThread) {
  const fs::path dir = test_dir();
  VideoRecorder recorder(dir, {"cam"}, 30.0, kWidth, kHeight, false);
  AsyncFrameWriter writer(
      recorder,
      [](const fs::path& file, const cv::Mat&) {
        throw std::runtime_error("cannot write " + file.string() + ": no space left on device");
      },
      2);
  std::string message;
  try {
    // The first still fails on the writer's thread; a later add() (bounded: at most a few
    // hundred) or close() reports it.
    for (int i = 0; i < 500; ++i) {
      writer.add("cam", frame(i), dir / "x.png");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    writer.close();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("no space left on device"), std::string::npos) << message;
  EXPECT_THROW(writer.close(), std::runtime_error);  // and again: the error is not forgotten
  recorder.close();
  fs::remove_all(dir);
}

TEST(AsyncFrameWriter, AFrameAfterCloseIsRefused) {
  const fs::path dir = test_dir();
  VideoRecorder recorder(dir, {"cam"}, 30.0, kWidth, kHeight, false);
  AsyncFrameWriter writer(recorder, [](const fs::path&, const cv::Mat&) {});
  writer.add("cam", frame(1));
  writer.close();
  EXPECT_EQ(recorder.frames_written("cam"), 1);
  EXPECT_THROW(writer.add("cam", frame(2)), std::runtime_error);
  recorder.close();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::render
