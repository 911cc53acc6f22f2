#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <string>

#include "render/ink.h"

namespace testbed::render {

// Pen ink painted into the 2D texture of the paper geom, so a frame costs the same with 10 or
// 10^6 ink segments (one decor geom per segment costs a draw call each). CPU side only: keeps a
// copy of the texture, paints segments into it and tracks which texels changed since the last
// upload; OffscreenRenderer uploads that rectangle (GlContext::update_texture_rgb).
//
// Texel mapping (MuJoCo 2.2 maps a 2D texture on a box with glTexGen in the box's unit object
// coordinates, s = 0.5 x - 0.5, t = -0.5 y - 0.5, GL_REPEAT, for texrepeat "1 1", texuniform
// false), for a point p_G in the geom frame G, metres, half-sizes size[0], size[1]:
//   column = (p_G.x / size[0] + 1) / 2 * tex_width      (0 at the geom's -x edge)
//   row    = (1 - p_G.y / size[1]) / 2 * tex_height     (0 at the geom's +y edge)
// in continuous texel units: texel (i, j) covers [i, i+1) x [j, j+1). Rows are in the order of
// mjModel::tex_rgb, i.e. row 0 is GL's t = 0. tests/render/paper_ink_texture_test.cc checks the
// mapping against renders.
//
// Only the top face (+z of G) is meant to be seen: ink is projected along G's z onto it.
class PaperInkTexture {
 public:
  // The texture of geom `geom_name`, or nullopt when the model has no such geom or its material
  // has no 2D texture (cells without an ink sheet). Throws std::runtime_error when the geom has a
  // texture that cannot hold ink: not a box, texrepeat other than "1 1", texuniform, or the
  // texture shared with another geom (the ink would show there too).
  static std::optional<PaperInkTexture> find(const mjModel* model,
                                             const std::string& geom_name = "paper");

  // Pose of geom geom_id in the world frame W: from data when given (moving geoms), else from
  // the model (correct for geoms fixed to the world body).
  static Eigen::Isometry3d geom_pose_W(const mjModel* model, const mjData* data, int geom_id);

  // Paints segments (world frame W, metres) with the geom at pose X_W_geom; antialiased lines
  // of the segment's width, round ends, in the ink colour of make_ink_geom. Grows dirty_rect().
  void paint(std::span<const InkSegment> segments_W, const Eigen::Isometry3d& X_W_geom);

  // Continuous texel coordinates (column, row) of world point p_W, see the class comment.
  Eigen::Vector2d texel_of(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_W_geom) const;

  // Texels per metre of the sheet along the geom's x and y.
  double texels_per_m_x() const { return image_.cols / (2.0 * half_size_m_.x()); }
  double texels_per_m_y() const { return image_.rows / (2.0 * half_size_m_.y()); }

  // The CPU copy: tex_height x tex_width CV_8UC3 in RGB order (as tex_rgb), row 0 first.
  const cv::Mat& image_rgb() const { return image_; }

  // Texels changed since the last clear_dirty() (empty: nothing to upload).
  const cv::Rect& dirty_rect() const { return dirty_; }
  void clear_dirty() { dirty_ = cv::Rect(); }

  int geom_id() const { return geom_id_; }
  int texture_id() const { return texture_id_; }

 private:
  PaperInkTexture(const mjModel* model, int geom_id, int texture_id);

  int geom_id_;
  int texture_id_;
  Eigen::Vector2d half_size_m_;
  cv::Mat image_;
  cv::Rect dirty_;
};

}  // namespace testbed::render
