#include "tasks/line_metrics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace testbed::tasks {

LineFit fit_line(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) throw std::invalid_argument("fit_line: needs at least 2 points");
  LineFit fit;
  fit.samples = static_cast<long>(points.size());
  for (const auto& p : points) fit.centroid += p;
  fit.centroid /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - fit.centroid) * (p - fit.centroid).transpose();
  // Total least squares: the line runs along the scatter's largest eigenvector.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  fit.direction = eig.eigenvectors().col(1).normalized();
  if (fit.direction.dot(points.back() - points.front()) < 0) fit.direction = -fit.direction;
  const Eigen::Vector2d normal(-fit.direction.y(), fit.direction.x());
  double lo = 0.0, hi = 0.0;
  for (const auto& p : points) {
    const double along = (p - fit.centroid).dot(fit.direction);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
    fit.straightness_m = std::max(fit.straightness_m, std::abs((p - fit.centroid).dot(normal)));
  }
  fit.length_m = hi - lo;
  fit.first = points.front();
  fit.last = points.back();
  return fit;
}

TwoLinesMetrics measure_two_lines(const std::vector<outputs::Stroke>& strokes,
                                  const Eigen::Vector2d& taught_start,
                                  const Eigen::Vector2d& taught_end) {
  std::vector<size_t> order;
  for (size_t i = 0; i < strokes.size(); ++i) {
    if (strokes[i].size() >= 2) order.push_back(i);
  }
  if (order.size() < 2) {
    throw std::invalid_argument("the ink has fewer than two strokes: no pair of lines to measure");
  }
  // The two longest strokes, kept in drawing order.
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return strokes[a].size() > strokes[b].size(); });
  order.resize(2);
  std::sort(order.begin(), order.end());

  TwoLinesMetrics m;
  m.strokes = static_cast<int>(strokes.size());
  m.line1 = fit_line(strokes[order[0]]);
  m.line2 = fit_line(strokes[order[1]]);
  const auto distance_from = [](const LineFit& line, const Eigen::Vector2d& p) {
    const Eigen::Vector2d n(-line.direction.y(), line.direction.x());
    return std::abs((p - line.centroid).dot(n));
  };
  m.spacing_m =
      0.5 * (distance_from(m.line1, m.line2.centroid) + distance_from(m.line2, m.line1.centroid));
  const double cos_angle = std::clamp(std::abs(m.line1.direction.dot(m.line2.direction)), 0.0, 1.0);
  m.angle_deg = std::acos(cos_angle) * 180.0 / std::numbers::pi;
  m.start_error_m = (m.line1.first - taught_start).norm();
  m.end_error_m = (m.line2.last - taught_end).norm();
  return m;
}

}  // namespace testbed::tasks
