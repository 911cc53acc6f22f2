#include "render/paper_ink_texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>
#include "media_io/image_file.h"

#include "render/offscreen_renderer.h"
#include "tests/render/test_scene.h"

namespace testbed::render {
namespace {

using test_scene::DataPtr;
using test_scene::ModelPtr;

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// A 0.2 x 0.12 m sheet at 5 texels/mm, turned 90 degrees about z and off the origin (so a swapped
// or mirrored axis moves the ink): it covers world x in [-0.03, 0.09], y in [-0.12, 0.08]. It is
// seen from 0.5 m straight above by "top" (image right = +x, image up = +y). The checker texture
// comes first so the sheet's texture does not start at tex_rgb[0].
constexpr char kSheetXml[] = R"(
<mujoco model="paper_ink_texture_test">
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.85 0.85 0.85" rgb2="0.7 0.7 0.7"
             width="64" height="64"/>
    <texture name="paper" type="2d" builtin="flat" rgb1="1 1 1" width="1000" height="600"/>
    <material name="floor" texture="floor" texrepeat="4 4"/>
    <material name="paper" texture="paper" texrepeat="1 1" specular="0"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.01" material="floor"/>
    <geom name="paper" type="box" pos="0.03 -0.02 0.01" quat="0.7071067811865476 0 0 0.7071067811865476"
          size="0.1 0.06 0.001" material="paper"/>
    <camera name="top" pos="0.03 -0.02 0.511" xyaxes="1 0 0 0 1 0" fovy="45"/>
  </worldbody>
</mujoco>
)";

// Top face of the sheet: z of the box centre plus its half-thickness.
constexpr double kPaperTopZ = 0.011;

class PaperInkTextureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test_scene::load_model_from_string(kSheetXml);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }

  Eigen::Vector2d project(const Eigen::Vector3d& p_W) const {
    return test_scene::project(model_.get(), data_.get(), "top", p_W, kWidth, kHeight);
  }

  // Image pixels per metre on the paper plane, from the camera model alone.
  double px_per_m() const {
    return (project({1e-2, 0, kPaperTopZ}) - project({0, 0, kPaperTopZ})).norm() / 1e-2;
  }

  ModelPtr model_;
  DataPtr data_;
};

// Pixels clearly darker than the paper (ink), as a 0/255 mask.
cv::Mat dark_mask(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray < 110;
}

// Centroid of a mask in continuous pixel coordinates (pixel (i, j) covers [i, i+1) x [j, j+1)),
// the convention of test_scene::project.
Eigen::Vector2d centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return {m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5};
}

// OpenCV drawing puts pixel centres at integers; fixed point with 4 fractional bits.
cv::Point to_cv(const Eigen::Vector2d& continuous_px) {
  return {static_cast<int>(std::lround((continuous_px.x() - 0.5) * 16)),
          static_cast<int>(std::lround((continuous_px.y() - 0.5) * 16))};
}

void dump(const std::string& name, const cv::Mat& img) {
  if (const char* dir = std::getenv("TESTBED_RENDER_DUMP_DIR")) {
    media_io::write_image(std::string(dir) + "/" + name + ".png", img);
  }
}

Eigen::Vector3d on_paper(double x, double y) { return {x, y, kPaperTopZ}; }

TEST_F(PaperInkTextureTest, FindsTheSheetAndCopiesItsOwnTexels) {
  const auto sheet = PaperInkTexture::find(model_.get());
  ASSERT_TRUE(sheet.has_value());
  EXPECT_EQ(sheet->texture_id(), 1);
  EXPECT_EQ(sheet->image_rgb().cols, 1000);
  EXPECT_EQ(sheet->image_rgb().rows, 600);
  EXPECT_DOUBLE_EQ(sheet->texels_per_m_x(), 5000.0);
  EXPECT_DOUBLE_EQ(sheet->texels_per_m_y(), 5000.0);
  // All white: reading at the wrong tex_adr would copy the grey checker.
  double min_v = 0;
  cv::minMaxLoc(sheet->image_rgb().reshape(1), &min_v);
  EXPECT_EQ(min_v, 255.0);
  EXPECT_TRUE(sheet->dirty_rect().empty());
}

TEST_F(PaperInkTextureTest, TexelOfTheSheetsCornersFollowsTheGeomFrame) {
  const auto sheet = PaperInkTexture::find(model_.get());
  ASSERT_TRUE(sheet.has_value());
  const Eigen::Isometry3d X_W_geom =
      PaperInkTexture::geom_pose_W(model_.get(), data_.get(), sheet->geom_id());
  EXPECT_TRUE(X_W_geom.isApprox(
      PaperInkTexture::geom_pose_W(model_.get(), nullptr, sheet->geom_id()), 1e-9));
  // Geom x is world +y and geom y is world -x (90 degrees about z). Column 0 is the geom's -x
  // edge, row 0 its +y edge: geom (-0.1, 0.06) = world (0.03 - 0.06, -0.02 - 0.1) is texel (0, 0).
  auto texel = [&](double x, double y) { return sheet->texel_of(on_paper(x, y), X_W_geom); };
  EXPECT_LT((texel(-0.03, -0.12) - Eigen::Vector2d(0, 0)).norm(), 1e-9);
  EXPECT_LT((texel(0.09, 0.08) - Eigen::Vector2d(1000, 600)).norm(), 1e-9);
  EXPECT_LT((texel(0.03, -0.02) - Eigen::Vector2d(500, 300)).norm(), 1e-9);
}

// The mapping itself: a dot painted at a known world point shows in the render where the camera,
// projected by hand, sees that point. Three points, none on a symmetry axis of the sheet, so a
// swapped or mirrored texture axis would move at least one of them by centimetres.
TEST_F(PaperInkTextureTest, PaintedDotShowsWhereTheCameraSeesItsWorldPoint) {
  const double scale = px_per_m();
  ASSERT_GT(scale, 1000.0);  // ~1.16 px/mm: a 4 mm dot is ~5 px across
  for (const Eigen::Vector3d& p_W :
       {on_paper(0.06, 0.04), on_paper(-0.01, -0.09), on_paper(0.075, -0.1)}) {
    OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
    ASSERT_TRUE(renderer.has_ink_texture());
    const std::vector<InkSegment> dot{{p_W, p_W, 0.004}};
    renderer.paint_ink(data_.get(), dot);
    const cv::Mat img = renderer.render(data_.get(), "top");
    dump("texture_dot", img);
    const cv::Mat mask = dark_mask(img);
    ASSERT_GT(cv::countNonZero(mask), 5) << "no ink for " << p_W.transpose();
    const Eigen::Vector2d expected = project(p_W);
    EXPECT_LT((centroid(mask) - expected).norm(), 0.5)
        << "dot at " << p_W.transpose() << ": seen at " << centroid(mask).transpose()
        << ", expected " << expected.transpose();
    // All of the ink is the dot: nothing beyond its radius (2 mm) plus 2 px of blur.
    cv::Mat far = mask.clone();
    cv::circle(far, to_cv(expected), static_cast<int>(std::ceil((0.002 * scale + 2) * 16)),
               cv::Scalar(0), cv::FILLED, cv::LINE_8, 4);
    EXPECT_EQ(cv::countNonZero(far), 0) << "ink away from " << p_W.transpose();
  }
}

// The same strokes drawn as decor capsules (the old path) and painted into the texture cover the
// same pixels. The capsules look ~0.5 mm thinner (their antialiased rims stay lighter than the
// threshold) and the texture strokes ~0.3 mm wider than nominal, so the masks are compared with
// a 1 px tolerance. Dots are left out: a zero-length decor capsule does not render.
TEST_F(PaperInkTextureTest, TextureInkMatchesDecorGeomInk) {
  // One stroke per render: a straight stroke's mask centroid is its midpoint on both paths even
  // if their widths differ.
  const std::vector<InkSegment> strokes{
      {on_paper(-0.02, -0.1), on_paper(0.08, -0.06), 0.003},
      {on_paper(0.08, -0.06), on_paper(0.0, 0.06), 0.003},
      {on_paper(-0.02, 0.07), on_paper(0.085, 0.07), 0.003},
  };
  for (const InkSegment& stroke : strokes) {
    const std::span<const InkSegment> ink(&stroke, 1);
    OffscreenRenderer geoms(model_.get(), kWidth, kHeight);
    const cv::Mat by_geoms = geoms.render(data_.get(), "top", ink);
    OffscreenRenderer texture(model_.get(), kWidth, kHeight);
    texture.paint_ink(data_.get(), ink);
    const cv::Mat by_texture = texture.render(data_.get(), "top");
    dump("ink_by_geoms", by_geoms);
    dump("ink_by_texture", by_texture);

    const cv::Mat a = dark_mask(by_geoms), b = dark_mask(by_texture);
    const int inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
    ASSERT_GT(cv::countNonZero(a), 100);
    EXPECT_GT(static_cast<double>(inter) / uni, 0.7) << "IoU of the ink masks";
    // 0.75 px: a 3.5 px stroke along a pixel row may round to 3 or 4 rows on either path.
    EXPECT_LT((centroid(a) - centroid(b)).norm(), 0.75)
        << "geoms " << centroid(a).transpose() << ", texture " << centroid(b).transpose();
    cv::Mat a_grown, b_grown;
    const cv::Mat one_px = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::dilate(a, a_grown, one_px);
    cv::dilate(b, b_grown, one_px);
    EXPECT_EQ(cv::countNonZero(a & ~b_grown), 0) << "geom ink where the texture has none";
    EXPECT_EQ(cv::countNonZero(b & ~a_grown), 0) << "texture ink where the geoms have none";
    // Same colour: blue-black on both paths.
    const cv::Scalar mean_a = cv::mean(by_geoms, a & b), mean_b = cv::mean(by_texture, a & b);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(mean_a[c], mean_b[c], 30.0) << "channel " << c;
    }
    EXPECT_GE(mean_b[0], mean_b[2]) << "texture ink should be blue-black";
  }
}

// Dark pixels appear inside the painted stroke (its projection computed from the camera alone)
// and nowhere else.
TEST_F(PaperInkTextureTest, InkIsSeenWhereItWasPaintedAndNowhereElse) {
  const InkSegment stroke{on_paper(-0.02, -0.1), on_paper(0.08, 0.05), 0.004};
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const cv::Mat blank = renderer.render(data_.get(), "top");
  EXPECT_EQ(cv::countNonZero(dark_mask(blank)), 0);
  renderer.paint_ink(data_.get(), std::span(&stroke, 1));
  const cv::Mat img = renderer.render(data_.get(), "top");
  const cv::Mat seen = dark_mask(img);
  dump("nowhere_else", img);

  // Distance of each pixel centre from the projected segment decides where ink must and must not
  // be: within the stroke's radius minus 1 px (blur, threshold) all dark, beyond it plus 1.5 px
  // none.
  const double radius_px = 0.5 * stroke.width_m * px_per_m();
  const Eigen::Vector2d a = project(stroke.from_W), b = project(stroke.to_W);
  auto distance_px = [&](const Eigen::Vector2d& p) {
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (p - (a + t * (b - a))).norm();
  };
  int inked = 0, core = 0, core_inked = 0, outside = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const bool dark = seen.at<unsigned char>(row, col) != 0;
      const double d = distance_px({col + 0.5, row + 0.5});
      inked += dark;
      if (d < radius_px - 1.0) {
        ++core;
        core_inked += dark;
      }
      outside += dark && d > radius_px + 1.5;
    }
  }
  ASSERT_GT(inked, 100);
  EXPECT_EQ(outside, 0) << "ink outside the stroke";
  EXPECT_EQ(core_inked, core) << "stroke core not inked";
  // Area of the dark pixels against the stroke's: length x width plus the round ends.
  const double area_px = (b - a).norm() * 2 * radius_px + M_PI * radius_px * radius_px;
  EXPECT_NEAR(inked / area_px, 1.0, 0.15);
}

TEST_F(PaperInkTextureTest, PaintingIsIncrementalAndPersistent) {
  OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
  const PaperInkTexture* sheet = renderer.ink_texture();
  ASSERT_NE(sheet, nullptr);
  const Eigen::Isometry3d X_W_geom =
      PaperInkTexture::geom_pose_W(model_.get(), data_.get(), sheet->geom_id());

  const InkSegment first{on_paper(-0.02, -0.08), on_paper(0.04, -0.08), 0.002};
  renderer.paint_ink(data_.get(), std::span(&first, 1));
  // Texels of the first stroke: geom x = world y, so a 6 cm world-x stroke spans 300 rows of one
  // column band 10 texels (2 mm) wide.
  const Eigen::Vector2d f0 = sheet->texel_of(first.from_W, X_W_geom);
  const Eigen::Vector2d f1 = sheet->texel_of(first.to_W, X_W_geom);
  const cv::Rect d1 = sheet->dirty_rect();
  EXPECT_NEAR(d1.height, std::abs(f1.y() - f0.y()) + 10 + 4, 2.0);
  EXPECT_NEAR(d1.width, 10 + 4, 2.0);
  EXPECT_TRUE(d1.contains(cv::Point(std::lround(f0.x()), std::lround(f0.y()))));

  const cv::Mat one = renderer.render(data_.get(), "top");
  EXPECT_TRUE(sheet->dirty_rect().empty()) << "render() uploads and clears";

  const InkSegment second{on_paper(0.07, 0.02), on_paper(0.07, 0.02), 0.003};
  renderer.paint_ink(data_.get(), std::span(&second, 1));
  const cv::Rect d2 = sheet->dirty_rect();
  EXPECT_LE(d2.area(), 20 * 20) << "only the new dot is dirty: " << d2;
  EXPECT_EQ((d2 & d1).area(), 0);
  const cv::Mat two = renderer.render(data_.get(), "top");
  dump("incremental", two);

  // The first stroke is still there (painted once, never handed in again) and the dot is new.
  const Eigen::Vector2d mid = project(0.5 * (first.from_W + first.to_W));
  const Eigen::Vector2d dot = project(second.from_W);
  const cv::Mat seen_one = dark_mask(one), seen_two = dark_mask(two);
  EXPECT_EQ(seen_two.at<unsigned char>(std::lround(mid.y()), std::lround(mid.x())), 255);
  EXPECT_EQ(seen_one.at<unsigned char>(std::lround(dot.y()), std::lround(dot.x())), 0);
  EXPECT_EQ(seen_two.at<unsigned char>(std::lround(dot.y()), std::lround(dot.x())), 255);
  // Nothing else changed.
  EXPECT_GE(cv::countNonZero(seen_two), cv::countNonZero(seen_one));
  EXPECT_EQ(cv::countNonZero(seen_one & ~seen_two), 0);
}

TEST_F(PaperInkTextureTest, MinifiedViewStillShowsTheInkWithEitherMipmapPolicy) {
  // From 2.5 m the 1000-texel sheet covers ~115 px: the texture is minified ~9x, where stale mip
  // levels would hide the ink entirely.
  const std::string far_xml =
      std::string(kSheetXml).replace(std::string(kSheetXml).find("0.511"), 5, "2.511");
  const ModelPtr far = test_scene::load_model_from_string(far_xml);
  const DataPtr far_data(mj_makeData(far.get()));
  mj_forward(far.get(), far_data.get());
  std::vector<InkSegment> fill;  // a 4 x 4 cm patch of 1 mm strokes
  for (int i = 0; i <= 40; ++i) {
    fill.push_back({on_paper(0.0, -0.04 + 0.001 * i), on_paper(0.04, -0.04 + 0.001 * i), 0.0012});
  }
  for (const MipmapPolicy policy : {MipmapPolicy::kRegenerate, MipmapPolicy::kDisable}) {
    OffscreenRenderer renderer(far.get(), kWidth, kHeight);
    renderer.set_ink_mipmaps(policy);
    const cv::Mat blank = renderer.render(far_data.get(), "top");
    renderer.paint_ink(far_data.get(), fill);
    const cv::Mat inked = renderer.render(far_data.get(), "top");
    dump(policy == MipmapPolicy::kRegenerate ? "far_mipmaps" : "far_linear", inked);
    const Eigen::Vector2d c = test_scene::project(far.get(), far_data.get(), "top",
                                                  on_paper(0.02, -0.02), kWidth, kHeight);
    cv::Mat gray_blank, gray_inked;
    cv::cvtColor(blank, gray_blank, cv::COLOR_BGR2GRAY);
    cv::cvtColor(inked, gray_inked, cv::COLOR_BGR2GRAY);
    const int px = std::lround(c.x()), py = std::lround(c.y());
    EXPECT_LT(gray_inked.at<unsigned char>(py, px) + 60, gray_blank.at<unsigned char>(py, px))
        << "policy " << static_cast<int>(policy);
  }
}

// Why mipmaps are regenerated by default: from 2.5 m a pixel spans ~4.3 mm (21 texels), so a
// 1 mm stroke covers ~23% of the pixels along it. With mipmaps every one of them darkens by about
// that fraction; GL_LINEAR samples 2 x 2 texels per pixel and misses the stroke in most columns.
TEST_F(PaperInkTextureTest, ThinStrokeSeenFromFarDarkensEveryPixelAlongItWithMipmaps) {
  const std::string far_xml =
      std::string(kSheetXml).replace(std::string(kSheetXml).find("0.511"), 5, "2.511");
  const ModelPtr far = test_scene::load_model_from_string(far_xml);
  const DataPtr far_data(mj_makeData(far.get()));
  mj_forward(far.get(), far_data.get());
  const InkSegment stroke{on_paper(-0.02, 0.05), on_paper(0.08, 0.05), 0.001};
  auto column_darkening = [&](MipmapPolicy policy) {
    OffscreenRenderer renderer(far.get(), kWidth, kHeight);
    renderer.set_ink_mipmaps(policy);
    cv::Mat blank, inked;
    cv::cvtColor(renderer.render(far_data.get(), "top"), blank, cv::COLOR_BGR2GRAY);
    renderer.paint_ink(far_data.get(), std::span(&stroke, 1));
    cv::cvtColor(renderer.render(far_data.get(), "top"), inked, cv::COLOR_BGR2GRAY);
    const Eigen::Vector2d a =
        test_scene::project(far.get(), far_data.get(), "top", stroke.from_W, kWidth, kHeight);
    const Eigen::Vector2d b =
        test_scene::project(far.get(), far_data.get(), "top", stroke.to_W, kWidth, kHeight);
    // Sum over the 3 rows around the stroke (it may straddle two), per column, ends excluded.
    std::vector<int> darkening;
    const int row = static_cast<int>(std::floor(a.y()));
    for (int col = static_cast<int>(a.x()) + 2; col <= static_cast<int>(b.x()) - 2; ++col) {
      int sum = 0;
      for (int r = row - 1; r <= row + 1; ++r) {
        sum += blank.at<unsigned char>(r, col) - inked.at<unsigned char>(r, col);
      }
      darkening.push_back(sum);
    }
    return darkening;
  };
  const std::vector<int> mip = column_darkening(MipmapPolicy::kRegenerate);
  ASSERT_GT(mip.size(), 15u);
  for (std::size_t i = 0; i < mip.size(); ++i) {
    EXPECT_GT(mip[i], 20) << "column " << i;
    EXPECT_LT(mip[i], 90) << "column " << i;
  }
  const std::vector<int> linear = column_darkening(MipmapPolicy::kDisable);
  const auto missed = std::count_if(linear.begin(), linear.end(), [](int d) { return d < 10; });
  RecordProperty("linear_columns_missed", static_cast<int>(missed));
  std::printf("GL_LINEAR: the stroke is missed in %d of %zu columns\n", static_cast<int>(missed),
              linear.size());
}

TEST(PaperInkTextureFind, ModelsWithoutATexturedSheetFallBackToDecorGeoms) {
  const ModelPtr model = test_scene::load_model_from_string(test_scene::kSceneXml);
  EXPECT_FALSE(PaperInkTexture::find(model.get()).has_value());
  OffscreenRenderer renderer(model.get(), 160, 120);
  EXPECT_FALSE(renderer.has_ink_texture());
  EXPECT_EQ(renderer.ink_texture(), nullptr);
  const DataPtr data(mj_makeData(model.get()));
  EXPECT_THROW(renderer.paint_ink(data.get(), {}), std::runtime_error);
}

TEST(PaperInkTextureFind, TiledTextureIsRefusedWithTheReason) {
  std::string xml = kSheetXml;
  const std::string one = R"(texture="paper" texrepeat="1 1")";
  xml.replace(xml.find(one), one.size(), R"(texture="paper" texrepeat="2 2")");
  const ModelPtr model = test_scene::load_model_from_string(xml);
  try {
    PaperInkTexture::find(model.get());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("texrepeat=\"2 2\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::render
