#include "render/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>
#include "media_io/image_file.h"

#include "tests/render/test_scene.h"

namespace testbed::render {
namespace {

using test_scene::DataPtr;
using test_scene::ModelPtr;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

class OffscreenRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test_scene::load_model_from_string(test_scene::kSceneXml);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }

  cv::Vec3b pixel_at(const cv::Mat& img, const Eigen::Vector3d& p_W) const {
    const Eigen::Vector2d uv =
        test_scene::project(model_.get(), data_.get(), "top", p_W, img.cols, img.rows);
    return img.at<cv::Vec3b>(static_cast<int>(uv.y()), static_cast<int>(uv.x()));
  }

  ModelPtr model_;
  DataPtr data_;
};

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3.0;
}

double changed_fraction(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff, gray;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, gray, cv::COLOR_BGR2GRAY);
  return static_cast<double>(cv::countNonZero(gray > 10)) / static_cast<double>(gray.total());
}

// Set TESTBED_RENDER_DUMP_DIR to look at what the tests rendered.
void dump(const std::string& name, const cv::Mat& img) {
  if (const char* dir = std::getenv("TESTBED_RENDER_DUMP_DIR")) {
    media_io::write_image(std::string(dir) + "/" + name + ".png", img);
  }
}

std::string error_of(const auto& fn) {
  try {
    fn();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST_F(OffscreenRendererTest, FrameIsNotBlankAndIsBgrTopRowFirst) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  RecordProperty("gl", renderer.gl_description());
  std::printf("%s\n", renderer.gl_description().c_str());
  const cv::Mat img = renderer.render(data_.get(), "top");
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.cols, kWidth);
  ASSERT_EQ(img.rows, kHeight);

  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 15.0) << "frame looks flat";
  double min_v = 0, max_v = 0;
  cv::minMaxLoc(img.reshape(1), &min_v, &max_v);
  EXPECT_GT(max_v - min_v, 50.0) << "frame is (nearly) one colour";

  // The red box sits at +x,+y, i.e. in the top-right quadrant. Red in BGR is channel 2; a wrong
  // row order or channel order would show the grey floor or a blue box here.
  const cv::Vec3b box = pixel_at(img, {0.1, 0.1, 0.1});
  EXPECT_GT(box[2], 100) << "box pixel BGR=" << box;
  EXPECT_GT(box[2], 2 * box[0]) << "box pixel BGR=" << box;
  const cv::Vec3b floor = pixel_at(img, {-0.2, -0.2, 0.0});
  EXPECT_LT(std::abs(floor[2] - floor[0]), 30) << "floor pixel BGR=" << floor;
}

TEST_F(OffscreenRendererTest, SameStateIsBitIdenticalAndMovingTheBoxChangesTheFrame) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const cv::Mat a = renderer.render(data_.get(), "top");
  const cv::Mat b = renderer.render(data_.get(), "top");
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);

  data_->qpos[0] = -0.15;  // free joint: x, y, z, then quaternion
  data_->qpos[1] = -0.05;
  mj_forward(model_.get(), data_.get());
  const cv::Mat moved = renderer.render(data_.get(), "top");
  // The box covers ~1% of the frame, so judge the changed area rather than only the mean.
  EXPECT_GT(mean_abs_diff(a, moved), 0.5);
  EXPECT_GT(changed_fraction(a, moved), 0.01);

  const cv::Mat side = renderer.render(data_.get(), "side");
  dump("moved_top", moved);
  dump("moved_side", side);
  EXPECT_GT(mean_abs_diff(moved, side), 2.0) << "camera name seems ignored";
}

TEST_F(OffscreenRendererTest, InkDarkensThePaperWhereItIsDrawn) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const cv::Mat plain = renderer.render(data_.get(), "top");
  const InkSegment stroke{{-0.3, -0.15, 0.0}, {-0.05, -0.15, 0.0}, 0.01};
  const std::vector<InkSegment> ink{stroke};
  const cv::Mat inked = renderer.render(data_.get(), "top", ink);
  EXPECT_EQ(renderer.last_ink_stats().drawn, 1u);
  dump("plain", plain);
  dump("inked", inked);

  const Eigen::Vector3d mid = 0.5 * (stroke.from_W + stroke.to_W);
  const cv::Vec3b before = pixel_at(plain, mid);
  const cv::Vec3b after = pixel_at(inked, mid);
  EXPECT_GT(before[0] + before[1] + before[2], 3 * 120) << "floor BGR=" << before;
  EXPECT_LT(after[0] + after[1] + after[2], 3 * 80) << "ink BGR=" << after;
  EXPECT_GE(after[0], after[2]) << "ink should be blue-black, BGR=" << after;
  // Far from the stroke nothing changes.
  EXPECT_EQ(pixel_at(plain, {0.3, -0.3, 0.0}), pixel_at(inked, {0.3, -0.3, 0.0}));
  EXPECT_GT(mean_abs_diff(plain, inked), 0.1);

  renderer.set_ink_shape(InkShape::kBox);
  const cv::Mat boxed = renderer.render(data_.get(), "top", ink);
  const cv::Vec3b box_ink = pixel_at(boxed, mid);
  EXPECT_LT(box_ink[0] + box_ink[1] + box_ink[2], 3 * 80) << "box ink BGR=" << box_ink;
}

TEST_F(OffscreenRendererTest, TooMuchInkIsMergedOrThinnedButNewestInkShows) {
  constexpr int kExtra = 50;
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight, kExtra);
  // 2000 collinear pieces of one 20 cm stroke: must merge, not drop.
  std::vector<InkSegment> line;
  for (int i = 0; i < 2000; ++i) {
    line.push_back({{-0.3 + 1e-4 * i, -0.2, 0.0}, {-0.3 + 1e-4 * (i + 1), -0.2, 0.0}, 0.01});
  }
  const cv::Mat img = renderer.render(data_.get(), "top", line);
  EXPECT_EQ(renderer.last_ink_stats().dropped, 0u);
  EXPECT_LE(renderer.last_ink_stats().drawn, static_cast<std::size_t>(kExtra));
  for (const double x : {-0.29, -0.2, -0.11}) {
    const cv::Vec3b p = pixel_at(img, {x, -0.2, 0.0});
    EXPECT_LT(p[0] + p[1] + p[2], 3 * 80) << "x=" << x << " BGR=" << p;
  }

  // 500 separate dots cannot merge: the oldest go, the newest must still be drawn.
  std::vector<InkSegment> dots;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(-0.3 + 0.0012 * i, 0.25, 0.0);
    dots.push_back({p, p, 0.001});
  }
  dots.push_back({{-0.05, -0.3, 0.0}, {0.05, -0.3, 0.0}, 0.01});  // the newest: a bold line
  const cv::Mat dotted = renderer.render(data_.get(), "top", dots);
  dump("merged_line", img);
  dump("dropped_dots", dotted);
  EXPECT_GT(renderer.last_ink_stats().dropped, 0u);
  const cv::Vec3b newest = pixel_at(dotted, {0.0, -0.3, 0.0});
  EXPECT_LT(newest[0] + newest[1] + newest[2], 3 * 80) << "BGR=" << newest;
}

TEST_F(OffscreenRendererTest, UnknownCameraErrorListsTheModelsCameras) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const std::string msg = error_of([&] { renderer.render(data_.get(), "nope"); });
  EXPECT_NE(msg.find("\"nope\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("top"), std::string::npos) << msg;
  EXPECT_NE(msg.find("side"), std::string::npos) << msg;
}

TEST_F(OffscreenRendererTest, OversizeRequestNamesBothSizes) {
  const std::string msg = error_of([&] { OffscreenRenderer renderer(model_.get(), 1920, 1080); });
  EXPECT_NE(msg.find("1920x1080"), std::string::npos) << msg;
  EXPECT_NE(msg.find("640x480"), std::string::npos) << msg;
}

TEST_F(OffscreenRendererTest, TwoRenderersCoexist) {
  OffscreenRenderer small(model_.get(), 160, 120);
  OffscreenRenderer big(model_.get(), kWidth, kHeight);
  const cv::Mat a = small.render(data_.get(), "top");
  const cv::Mat b = big.render(data_.get(), "top");
  const cv::Mat a2 = small.render(data_.get(), "top");
  EXPECT_EQ(a.size(), cv::Size(160, 120));
  EXPECT_EQ(b.size(), cv::Size(kWidth, kHeight));
  EXPECT_EQ(cv::norm(a, a2, cv::NORM_INF), 0.0);
}

// outputs.render's speed options do what they say: without shadows the floor under a lifted box
// is brighter (the shadow is gone), without MSAA only edge pixels change, and a bad value is
// refused by name.
TEST_F(OffscreenRendererTest, QualityOptionsChangeTheFrameAsTheySay) {
  data_->qpos[2] = 0.3;  // the box's free joint: lifted, so its shadow falls on the floor
  mj_forward(model_.get(), data_.get());
  OffscreenRenderer looks(model_.get(), kWidth, kHeight);
  OffscreenRenderer no_shadows(model_.get(), kWidth, kHeight, 100, RenderQuality{false});
  OffscreenRenderer no_msaa(model_.get(), kWidth, kHeight, 100, RenderQuality{true, true, -1, 0});
  const cv::Mat a = looks.render(data_.get(), "side");
  const cv::Mat b = no_shadows.render(data_.get(), "side");
  const cv::Mat c = no_msaa.render(data_.get(), "side");
  dump("quality_default", a);
  dump("quality_no_shadows", b);
  dump("quality_no_msaa", c);
  cv::Mat ga, gb;
  cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
  // Pixels the shadow darkened: brighter without shadows, none darker.
  EXPECT_GT(cv::countNonZero(gb > ga + 20), 150);  // the shadow: about 300 px at 320x240
  EXPECT_EQ(cv::countNonZero(ga > gb + 20), 0);
  const double edges = changed_fraction(a, c);
  EXPECT_GT(edges, 0.0) << "4x MSAA and none gave the same frame";
  EXPECT_LT(edges, 0.05) << "without MSAA more than the edges changed";
  const std::string error = error_of([&] {
    OffscreenRenderer bad(model_.get(), kWidth, kHeight, 100, RenderQuality{true, true, 0});
  });
  EXPECT_NE(error.find("shadow_size_px"), std::string::npos) << error;
}

}  // namespace
}  // namespace testbed::render
