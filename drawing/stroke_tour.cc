#include "drawing/stroke_tour.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace testbed::drawing {

namespace {

// Gains below this (1 nm) are rounding, not improvement: they would let a pass loop forever.
constexpr double kMinGain_m = 1e-9;

struct View {
  const std::vector<StrokeEnds>& ends;
  const Tour& tour;
  const Eigen::Vector2d& from;
  const Eigen::Vector2d& head(size_t k) const {  // where tour[k] starts
    const StrokeEnds& e = ends[static_cast<size_t>(tour[k].stroke)];
    return tour[k].reversed ? e.end : e.start;
  }
  const Eigen::Vector2d& tail(size_t k) const {  // where tour[k] ends
    const StrokeEnds& e = ends[static_cast<size_t>(tour[k].stroke)];
    return tour[k].reversed ? e.start : e.end;
  }
  // The pen's position before tour[k]: the end of tour[k-1], or the start point.
  const Eigen::Vector2d& before(size_t k) const { return k == 0 ? from : tail(k - 1); }
};

double dist(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm(); }

GapCost or_length(const GapCost& cost) {
  return cost ? cost : GapCost([](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return dist(a, b);
  });
}

// One pass of 2-opt, first improvement; returns the moves made.
int two_opt_pass(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from, Tour& tour,
                 const GapCost& cost) {
  int moves = 0;
  const size_t n = tour.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i; j < n; ++j) {
      const View v{ends, tour, from};
      const Eigen::Vector2d& a = v.before(i);
      const bool has_next = j + 1 < n;
      double old_cost = cost(a, v.head(i));
      double new_cost = cost(a, v.tail(j));
      if (has_next) {
        old_cost += cost(v.tail(j), v.head(j + 1));
        new_cost += cost(v.head(i), v.head(j + 1));
      }
      if (new_cost < old_cost - kMinGain_m) {
        std::reverse(tour.begin() + static_cast<long>(i), tour.begin() + static_cast<long>(j) + 1);
        for (size_t k = i; k <= j; ++k) tour[k].reversed = !tour[k].reversed;
        ++moves;
      }
    }
  }
  return moves;
}

// One pass of Or-opt: move tour[i..i+len-1] between two other neighbours, forward or reversed.
int or_opt_pass(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from, Tour& tour,
                const GapCost& cost) {
  int moves = 0;
  const size_t n = tour.size();
  for (size_t len = 1; len <= 3 && len < n; ++len) {
    for (size_t i = 0; i + len <= n; ++i) {
      const View v{ends, tour, from};
      const size_t last = i + len - 1;
      const Eigen::Vector2d& a = v.before(i);
      const bool has_next = last + 1 < n;
      // Taking the chain out joins a directly to what follows it.
      const double removed_gain =
          cost(a, v.head(i)) +
          (has_next ? cost(v.tail(last), v.head(last + 1)) - cost(a, v.head(last + 1)) : 0.0);
      double best_gain = kMinGain_m;
      size_t best_p = 0;
      bool best_reversed = false, found = false;
      for (size_t q = 0; q <= n; ++q) {
        // q: insert before the element now at position q (q == n: at the end).
        if (q >= i && q <= last + 1) continue;  // where it already is
        const Eigen::Vector2d& x = v.before(q);
        const bool has_y = q < n;
        for (const bool reversed : {false, true}) {
          const Eigen::Vector2d& cs = reversed ? v.tail(last) : v.head(i);
          const Eigen::Vector2d& ce = reversed ? v.head(i) : v.tail(last);
          const double added =
              cost(x, cs) + (has_y ? cost(ce, v.head(q)) - cost(x, v.head(q)) : 0.0);
          const double gain = removed_gain - added;
          if (gain > best_gain) {
            best_gain = gain;
            best_p = q;
            best_reversed = reversed;
            found = true;
          }
        }
      }
      if (!found) continue;
      Tour chain(tour.begin() + static_cast<long>(i), tour.begin() + static_cast<long>(last) + 1);
      if (best_reversed) {
        std::reverse(chain.begin(), chain.end());
        for (OrientedStroke& s : chain) s.reversed = !s.reversed;
      }
      tour.erase(tour.begin() + static_cast<long>(i), tour.begin() + static_cast<long>(last) + 1);
      const size_t insert_at = best_p > last ? best_p - len : best_p;
      tour.insert(tour.begin() + static_cast<long>(insert_at), chain.begin(), chain.end());
      ++moves;
    }
  }
  return moves;
}

}  // namespace

double pen_up_length(const std::vector<StrokeEnds>& ends, const Tour& tour,
                     const Eigen::Vector2d& from) {
  const View v{ends, tour, from};
  double total = 0.0;
  for (size_t k = 0; k < tour.size(); ++k) total += dist(v.before(k), v.head(k));
  return total;
}

Tour input_order_tour(int stroke_count) {
  Tour t;
  for (int i = 0; i < stroke_count; ++i) t.push_back({i, false});
  return t;
}

Tour greedy_tour(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from,
                 const GapCost& gap_cost) {
  const GapCost cost = or_length(gap_cost);
  Tour t;
  std::vector<bool> used(ends.size(), false);
  Eigen::Vector2d at = from;
  for (size_t step = 0; step < ends.size(); ++step) {
    double best = std::numeric_limits<double>::infinity();
    OrientedStroke pick;
    for (size_t s = 0; s < ends.size(); ++s) {
      if (used[s]) continue;
      const double ds = cost(at, ends[s].start), de = cost(at, ends[s].end);
      if (ds < best) best = ds, pick = {static_cast<int>(s), false};
      if (de < best) best = de, pick = {static_cast<int>(s), true};
    }
    used[static_cast<size_t>(pick.stroke)] = true;
    t.push_back(pick);
    const StrokeEnds& e = ends[static_cast<size_t>(pick.stroke)];
    at = pick.reversed ? e.start : e.end;
  }
  return t;
}

TourImproveStats improve_tour(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from,
                              Tour& tour, const TourImproveOptions& options,
                              const GapCost& gap_cost) {
  const GapCost cost = or_length(gap_cost);
  TourImproveStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  for (int pass = 0; pass < options.max_passes; ++pass) {
    const int two = two_opt_pass(ends, from, tour, cost);
    const int orr = or_opt_pass(ends, from, tour, cost);
    stats.two_opt_moves += two;
    stats.or_opt_moves += orr;
    ++stats.passes;
    if (two + orr == 0) {
      stats.converged = true;
      break;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed > options.time_limit_s) {
      stats.hit_time_limit = true;
      break;
    }
  }
  return stats;
}

}  // namespace testbed::drawing
