#include "drawing/chamfer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "analysis/statistics.h"

namespace testbed::drawing {

namespace {

// Exact nearest-neighbour distances through a uniform grid of buckets. Written here rather
// than with OpenCV's FLANN because FLANN's default search is approximate, and a fidelity
// figure must be exact; the grid is exact and linear in the point count for line drawings.
class NearestPoint {
 public:
  NearestPoint(const std::vector<Eigen::Vector2d>& points, double cell_m)
      : points_(points), cell_(cell_m) {
    lo_ = hi_ = points.front();
    for (size_t i = 0; i < points.size(); ++i) {
      cells_[key(cell_of(points[i]))].push_back(i);
      lo_ = lo_.cwiseMin(points[i]);
      hi_ = hi_.cwiseMax(points[i]);
    }
  }

  double distance(const Eigen::Vector2d& q) const {
    const auto [cx, cy] = cell_of(q);
    double best = std::numeric_limits<double>::infinity();
    // Rings of cells around q; a point in ring r is at least (r - 1) cells away, so the search
    // stops once that passes the best distance. By max_ring every cell of the set is searched.
    const double reach = (q - lo_).norm() + (hi_ - lo_).norm();
    const long max_ring = 2 + static_cast<long>(std::ceil(reach / cell_));
    for (long r = 0; r <= max_ring; ++r) {
      if (std::isfinite(best) && static_cast<double>(r - 1) * cell_ > best) break;
      for (long dx = -r; dx <= r; ++dx) {
        // Only the ring's border: the top and bottom rows, and the two side cells between.
        const long step = (dx == -r || dx == r) ? 1 : 2 * r;
        for (long dy = -r; dy <= r; dy += std::max(1L, step)) {
          const auto it = cells_.find(key({cx + dx, cy + dy}));
          if (it == cells_.end()) continue;
          for (const size_t i : it->second) best = std::min(best, (points_[i] - q).norm());
        }
      }
    }
    return best;
  }

 private:
  std::pair<long, long> cell_of(const Eigen::Vector2d& p) const {
    return {static_cast<long>(std::floor(p.x() / cell_)),
            static_cast<long>(std::floor(p.y() / cell_))};
  }
  static long long key(std::pair<long, long> c) {
    return (static_cast<long long>(c.first) << 32) ^
           (static_cast<long long>(c.second) & 0xffffffffLL);
  }
  const std::vector<Eigen::Vector2d>& points_;
  double cell_;
  Eigen::Vector2d lo_, hi_;  // the set's bounding box
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

}  // namespace

std::vector<Eigen::Vector2d> resample(const std::vector<PaperStroke>& polylines, double step_m) {
  std::vector<Eigen::Vector2d> out;
  for (const PaperStroke& s : polylines) {
    if (s.empty()) continue;
    out.push_back(s.front());
    for (size_t i = 1; i < s.size(); ++i) {
      const Eigen::Vector2d d = s[i] - s[i - 1];
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step_m)));
      for (int k = 1; k <= n; ++k) out.push_back(s[i - 1] + d * (static_cast<double>(k) / n));
    }
  }
  return out;
}

ChamferResult chamfer_distance(const std::vector<PaperStroke>& ink,
                               const std::vector<PaperStroke>& target, double sample_step_m,
                               double coverage_radius_m) {
  const std::vector<Eigen::Vector2d> a = resample(ink, sample_step_m);
  const std::vector<Eigen::Vector2d> b = resample(target, sample_step_m);
  if (a.empty() || b.empty()) {
    throw std::invalid_argument("chamfer_distance: needs ink and a target");
  }
  const double cell = std::max(4.0 * sample_step_m, 1e-4);
  NearestPoint near_b(b, cell), near_a(a, cell);
  std::vector<double> ab, ba, all;
  ab.reserve(a.size());
  ba.reserve(b.size());
  for (const auto& p : a) ab.push_back(near_b.distance(p));
  ChamferResult r;
  size_t covered = 0;
  for (const auto& p : b) {
    ba.push_back(near_a.distance(p));
    covered += ba.back() <= coverage_radius_m;
  }
  all = ab;
  all.insert(all.end(), ba.begin(), ba.end());
  std::sort(all.begin(), all.end());
  r.ink_to_target_mean_m = analysis::mean(ab);
  r.target_to_ink_mean_m = analysis::mean(ba);
  r.mean_m = 0.5 * (r.ink_to_target_mean_m + r.target_to_ink_mean_m);
  r.p95_m = all[std::min(all.size() - 1, static_cast<size_t>(std::ceil(0.95 * all.size())) - 1)];
  r.max_m = all.back();
  r.target_covered_fraction = static_cast<double>(covered) / static_cast<double>(b.size());
  r.ink_samples = a.size();
  r.target_samples = b.size();
  return r;
}

}  // namespace testbed::drawing
