#include "tasks/parallel_lines.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace testbed::tasks {

ParallelLines parallel_lines(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                             double length_m, double spacing_m) {
  if (!(length_m > 0.0) || !(spacing_m > 0.0)) {
    throw std::invalid_argument("line length and spacing must be > 0");
  }
  const Eigen::Vector2d d_vec = end - start;
  const double d = d_vec.norm();
  if (d < spacing_m) {
    throw std::invalid_argument(fmt::format(
        "the taught points are {:.1f} mm apart, closer than the line spacing ({:.1f} mm)", d * 1e3,
        spacing_m * 1e3));
  }
  const Eigen::Vector2d w = d_vec / d;
  const Eigen::Vector2d w_perp(-w.y(), w.x());
  const double a = std::sqrt(std::max(0.0, d * d - spacing_m * spacing_m));
  ParallelLines lines;
  lines.direction = (a * w - spacing_m * w_perp) / d;
  lines.normal = Eigen::Vector2d(-lines.direction.y(), lines.direction.x());
  lines.p1 = start;
  lines.p2 = start + length_m * lines.direction;
  lines.p3 = end - length_m * lines.direction;
  lines.p4 = end;
  return lines;
}

}  // namespace testbed::tasks
