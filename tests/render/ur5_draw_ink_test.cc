// The ink texture of the real drawing cell (models/ur5_draw.xml): the sheet is turned 90 degrees
// about z and lies on the table, so this checks the mapping where the videos use it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include "media_io/image_file.h"

#include "render/offscreen_renderer.h"
#include "render/paper_ink_texture.h"
#include "tests/render/test_scene.h"

namespace testbed::render {
namespace {

using test_scene::DataPtr;
using test_scene::ModelPtr;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// The cell's MJCF with one extra camera 0.55 m straight above the sheet (image right = world +x,
// image up = world +y), so the test can project world points by hand. The arm at q = 0 reaches
// away from the sheet (toward -x) and hides none of it.
ModelPtr load_cell_with_top_camera() {
  std::ifstream file(std::string(TESTBED_MODELS_DIR) + "/ur5_draw.xml");
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  const std::string end = "</worldbody>";
  const std::size_t at = xml.rfind(end);
  if (at == std::string::npos) {
    throw std::runtime_error("ur5_draw.xml: no </worldbody>");
  }
  xml.insert(at, R"(<camera name="ink_top" pos="0.45 0 1.302" xyaxes="1 0 0 0 1 0" fovy="45"/>)");
  return test_scene::load_model_from_string(xml);
}

// The sheet's frame: the paper_center site, on the top face, x along the long side.
Eigen::Isometry3d site_pose_W(const mjModel* m, const mjData* d, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * id);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * id);
  return X;
}

cv::Mat dark_mask(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray < 110;
}

class Ur5DrawInkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = load_cell_with_top_camera();
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    X_W_paper_ = site_pose_W(model_.get(), data_.get(), "paper_center");
  }

  // A point on the sheet given in the paper frame (metres), in the world.
  Eigen::Vector3d on_sheet(double x, double y) const {
    return X_W_paper_ * Eigen::Vector3d(x, y, 0.0);
  }

  ModelPtr model_;
  DataPtr data_;
  Eigen::Isometry3d X_W_paper_;
};

TEST_F(Ur5DrawInkTest, SheetHasAnA4TextureAtFiveTexelsPerMmInPaperPngOrientation) {
  const auto sheet = PaperInkTexture::find(model_.get());
  ASSERT_TRUE(sheet.has_value());
  EXPECT_EQ(sheet->image_rgb().cols, 1485);
  EXPECT_EQ(sheet->image_rgb().rows, 1050);
  EXPECT_NEAR(sheet->texels_per_m_x(), 5000.0, 1e-9);
  EXPECT_NEAR(sheet->texels_per_m_y(), 5000.0, 1e-9);
  const Eigen::Isometry3d X_W_geom =
      PaperInkTexture::geom_pose_W(model_.get(), data_.get(), sheet->geom_id());
  // outputs/paper_image.cc's convention (paper frame: column = x + width / 2, row = height / 2 - y,
  // row 0 at the top) at 5 px/mm: the texture is paper.png, scaled.
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0.05), Eigen::Vector2d(-0.14, -0.1)}) {
    const Eigen::Vector2d expected((p.x() + 0.1485) * 5000.0, (0.105 - p.y()) * 5000.0);
    EXPECT_LT((sheet->texel_of(on_sheet(p.x(), p.y()), X_W_geom) - expected).norm(), 1e-6)
        << p.transpose();
  }
}

// A 50 mm square (3 mm strokes for a clear mask) painted into the texture covers the pixels the
// decor-geom path covers, and its corners are where the camera sees them.
TEST_F(Ur5DrawInkTest, SquarePaintedIntoTheSheetMatchesTheGeomInkAndTheCamera) {
  // Off the sheet's centre (paper x 60 mm, y 30 mm), so a mirrored axis would move it.
  const double h = 0.025, cx = 0.06, cy = 0.03;
  const std::vector<Eigen::Vector3d> corners{on_sheet(cx - h, cy - h), on_sheet(cx + h, cy - h),
                                             on_sheet(cx + h, cy + h), on_sheet(cx - h, cy + h)};
  std::vector<InkSegment> square;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    square.push_back({corners[i], corners[(i + 1) % corners.size()], 0.003});
  }
  OffscreenRenderer geoms(model_.get(), kWidth, kHeight);
  const cv::Mat by_geoms = geoms.render(data_.get(), "ink_top", square);
  OffscreenRenderer texture(model_.get(), kWidth, kHeight);
  ASSERT_TRUE(texture.has_ink_texture());
  texture.paint_ink(data_.get(), square);
  const cv::Mat by_texture = texture.render(data_.get(), "ink_top");
  if (const char* dir = std::getenv("TESTBED_RENDER_DUMP_DIR")) {
    media_io::write_image(std::string(dir) + "/ur5_square_geoms.png", by_geoms);
    media_io::write_image(std::string(dir) + "/ur5_square_texture.png", by_texture);
  }

  const cv::Mat a = dark_mask(by_geoms), b = dark_mask(by_texture);
  ASSERT_GT(cv::countNonZero(a), 200);
  const int inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  EXPECT_GT(static_cast<double>(inter) / uni, 0.7) << "IoU of the ink masks";
  cv::Mat a_grown, b_grown;
  const cv::Mat one_px = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::dilate(a, a_grown, one_px);
  cv::dilate(b, b_grown, one_px);
  EXPECT_EQ(cv::countNonZero(b & ~a_grown), 0) << "texture ink where the geoms have none";
  EXPECT_EQ(cv::countNonZero(a & ~b_grown), 0) << "geom ink where the texture has none";
  for (const Eigen::Vector3d& corner : corners) {
    const Eigen::Vector2d uv =
        test_scene::project(model_.get(), data_.get(), "ink_top", corner, kWidth, kHeight);
    EXPECT_EQ(b.at<unsigned char>(static_cast<int>(uv.y()), static_cast<int>(uv.x())), 255)
        << "no texture ink at corner " << corner.transpose() << " (pixel " << uv.transpose() << ")";
  }
}

}  // namespace
}  // namespace testbed::render
