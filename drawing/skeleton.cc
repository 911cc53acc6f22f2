#include "drawing/skeleton.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

namespace testbed::drawing {

namespace {

// The 8 neighbours in ring order (each next to the one before it).
const std::array<cv::Point, 8> kRing = {cv::Point{1, 0},  cv::Point{1, 1},  cv::Point{0, 1},
                                        cv::Point{-1, 1}, cv::Point{-1, 0}, cv::Point{-1, -1},
                                        cv::Point{0, -1}, cv::Point{1, -1}};

bool set_at(const cv::Mat& m, int r, int c) {
  return r >= 0 && c >= 0 && r < m.rows && c < m.cols && m.at<unsigned char>(r, c) != 0;
}

// A pixel is redundant when its skeleton neighbours stay connected to each other without it
// (the corner of a staircase step, or a pixel inside a 2-pixel-thick spot). Zhang-Suen and
// Guo-Hall leave such pixels; removing them makes neighbour counts mean end/line/junction.
bool redundant(const cv::Mat& m, int r, int c) {
  std::array<bool, 8> on{};
  int count = 0;
  for (size_t i = 0; i < 8; ++i) {
    on[i] = set_at(m, r + kRing[i].y, c + kRing[i].x);
    count += on[i];
  }
  if (count < 2) return false;  // an end point or an isolated pixel: keep
  // Neighbours a and b are adjacent when their offsets differ by at most 1 in x and y.
  std::array<int, 8> component{};
  component.fill(-1);
  int components = 0;
  for (size_t i = 0; i < 8; ++i) {
    if (!on[i] || component[i] >= 0) continue;
    // Flood fill over the ring's set neighbours (at most 8: a fixed, small loop).
    std::array<size_t, 8> stack{};
    size_t top = 0;
    stack[top++] = i;
    component[i] = components;
    while (top > 0) {
      const size_t a = stack[--top];
      for (size_t b = 0; b < 8; ++b) {
        if (!on[b] || component[b] >= 0) continue;
        if (std::abs(kRing[a].x - kRing[b].x) <= 1 && std::abs(kRing[a].y - kRing[b].y) <= 1) {
          component[b] = components;
          stack[top++] = b;
        }
      }
    }
    ++components;
  }
  return components == 1;
}

}  // namespace

Thinning thinning_from_name(const std::string& name) {
  if (name == "zhang_suen") return Thinning::kZhangSuen;
  if (name == "guo_hall") return Thinning::kGuoHall;
  throw std::invalid_argument(fmt::format("thinning '{}': use zhang_suen or guo_hall", name));
}

int skeleton_neighbours(const cv::Mat& skeleton, int row, int col) {
  int n = 0;
  for (const cv::Point& d : kRing) n += set_at(skeleton, row + d.y, col + d.x);
  return n;
}

cv::Mat skeletonize(const cv::Mat& mask, Thinning method) {
  cv::Mat skeleton = media_io::thin(mask, method);
  // One raster pass, removing in place, so each decision sees the removals before it; every
  // removal keeps the neighbours connected, so the skeleton's connectivity never changes.
  for (int r = 0; r < skeleton.rows; ++r) {
    for (int c = 0; c < skeleton.cols; ++c) {
      if (skeleton.at<unsigned char>(r, c) != 0 && redundant(skeleton, r, c)) {
        skeleton.at<unsigned char>(r, c) = 0;
      }
    }
  }
  return skeleton;
}

}  // namespace testbed::drawing
