#include "render/paper_ink_texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace testbed::render {
namespace {

// cv::line takes fixed-point coordinates with this many fractional bits, so strokes are placed to
// 1/16 texel instead of being rounded to texel centres.
constexpr int kShiftBits = 4;
constexpr double kOne = 1 << kShiftBits;

std::string geom_label(const mjModel* model, int geom_id) {
  const char* name = mj_id2name(model, mjOBJ_GEOM, geom_id);
  return name != nullptr ? fmt::format("\"{}\"", name) : fmt::format("#{}", geom_id);
}

// OpenCV puts texel (i, j)'s centre at integer (i, j); continuous texel coordinates put it at
// (i + 0.5, j + 0.5).
cv::Point to_cv_fixed_point(const Eigen::Vector2d& texel) {
  return {static_cast<int>(std::lround((texel.x() - 0.5) * kOne)),
          static_cast<int>(std::lround((texel.y() - 0.5) * kOne))};
}

}  // namespace

std::optional<PaperInkTexture> PaperInkTexture::find(const mjModel* model,
                                                     const std::string& geom_name) {
  const int geom_id = mj_name2id(model, mjOBJ_GEOM, geom_name.c_str());
  if (geom_id < 0) {
    return std::nullopt;
  }
  const int mat_id = model->geom_matid[geom_id];
  const int tex_id = mat_id < 0 ? -1 : model->mat_texid[mat_id];
  if (tex_id < 0 || model->tex_type[tex_id] != mjTEXTURE_2D) {
    return std::nullopt;
  }
  const std::string label = geom_label(model, geom_id);
  if (model->geom_type[geom_id] != mjGEOM_BOX) {
    throw std::runtime_error(fmt::format(
        "PaperInkTexture: geom {} has a 2D texture but is not a box; ink is mapped onto boxes "
        "only",
        label));
  }
  const float* repeat = model->mat_texrepeat + 2 * mat_id;
  if (repeat[0] != 1.0f || repeat[1] != 1.0f || model->mat_texuniform[mat_id] != 0) {
    throw std::runtime_error(fmt::format(
        "PaperInkTexture: the material of geom {} has texrepeat=\"{} {}\" texuniform=\"{}\"; an "
        "ink sheet needs texrepeat=\"1 1\" texuniform=\"false\" (one copy of the texture over "
        "the whole box)",
        label, repeat[0], repeat[1], model->mat_texuniform[mat_id] != 0));
  }
  for (int g = 0; g < model->ngeom; ++g) {
    const int m = model->geom_matid[g];
    if (g != geom_id && m >= 0 && model->mat_texid[m] == tex_id) {
      throw std::runtime_error(fmt::format(
          "PaperInkTexture: the texture of geom {} is also used by geom {}; the ink would show "
          "there too, give the sheet its own texture",
          label, geom_label(model, g)));
    }
  }
  return PaperInkTexture(model, geom_id, tex_id);
}

PaperInkTexture::PaperInkTexture(const mjModel* model, int geom_id, int texture_id)
    : geom_id_(geom_id),
      texture_id_(texture_id),
      half_size_m_(model->geom_size[3 * geom_id], model->geom_size[3 * geom_id + 1]) {
  const int width = model->tex_width[texture_id];
  const int height = model->tex_height[texture_id];
  // MuJoCo 2.2: tex_adr is a byte offset into tex_rgb, 3 bytes (RGB) per texel.
  const std::size_t bytes = 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (static_cast<std::size_t>(model->tex_adr[texture_id]) + bytes >
      static_cast<std::size_t>(model->ntexdata)) {
    throw std::runtime_error(fmt::format("PaperInkTexture: texture {} ({}x{}) lies outside tex_rgb",
                                         texture_id, width, height));
  }
  image_.create(height, width, CV_8UC3);
  std::memcpy(image_.data, model->tex_rgb + model->tex_adr[texture_id], bytes);
}

Eigen::Isometry3d PaperInkTexture::geom_pose_W(const mjModel* model, const mjData* data,
                                               int geom_id) {
  Eigen::Isometry3d X_W_geom = Eigen::Isometry3d::Identity();
  if (data != nullptr) {
    // geom_xmat is row-major.
    X_W_geom.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
        data->geom_xmat + 9 * geom_id);
    X_W_geom.translation() = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * geom_id);
    return X_W_geom;
  }
  if (model->geom_bodyid[geom_id] != 0) {
    throw std::runtime_error(
        fmt::format("PaperInkTexture: geom {} moves with its body; its pose needs mjData",
                    geom_label(model, geom_id)));
  }
  const mjtNum* q = model->geom_quat + 4 * geom_id;  // w, x, y, z
  X_W_geom.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X_W_geom.translation() = Eigen::Map<const Eigen::Vector3d>(model->geom_pos + 3 * geom_id);
  return X_W_geom;
}

Eigen::Vector2d PaperInkTexture::texel_of(const Eigen::Vector3d& p_W,
                                          const Eigen::Isometry3d& X_W_geom) const {
  const Eigen::Vector3d p_G = X_W_geom.inverse() * p_W;
  return {(p_G.x() / half_size_m_.x() + 1.0) * 0.5 * image_.cols,
          (1.0 - p_G.y() / half_size_m_.y()) * 0.5 * image_.rows};
}

void PaperInkTexture::paint(std::span<const InkSegment> segments_W,
                            const Eigen::Isometry3d& X_W_geom) {
  const cv::Scalar ink_rgb(255.0 * kInkRgba[0], 255.0 * kInkRgba[1], 255.0 * kInkRgba[2]);
  const double texels_per_m = 0.5 * (texels_per_m_x() + texels_per_m_y());
  const cv::Rect whole(0, 0, image_.cols, image_.rows);
  for (const InkSegment& segment : segments_W) {
    // Same rounding as outputs/paper_image.cc, so paper.png and the video agree on stroke width.
    const int thickness =
        std::max(1, static_cast<int>(std::lround(segment.width_m * texels_per_m)));
    const Eigen::Vector2d a = texel_of(segment.from_W, X_W_geom);
    const Eigen::Vector2d b = texel_of(segment.to_W, X_W_geom);
    // A zero-length line is a round dot: OpenCV draws thick lines with round caps.
    cv::line(image_, to_cv_fixed_point(a), to_cv_fixed_point(b), ink_rgb, thickness, cv::LINE_AA,
             kShiftBits);
    // Bounding box of the stroke plus its radius and the antialiasing fringe.
    const double margin = 0.5 * thickness + 2.0;
    const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) - margin));
    const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) - margin));
    const int x1 = static_cast<int>(std::ceil(std::max(a.x(), b.x()) + margin));
    const int y1 = static_cast<int>(std::ceil(std::max(a.y(), b.y()) + margin));
    const cv::Rect touched = cv::Rect(x0, y0, x1 - x0, y1 - y0) & whole;
    if (touched.empty()) {
      continue;  // off the sheet
    }
    dirty_ = dirty_.empty() ? touched : (dirty_ | touched);
  }
}

}  // namespace testbed::render
