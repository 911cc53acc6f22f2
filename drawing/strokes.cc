#include "drawing/strokes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace testbed::drawing {

namespace {

// A branch end: branch index and which end (0: its first pixel, 1: its last).
struct End {
  int branch = -1;
  int side = 0;
};

cv::Point2d direction_leaving(const SkeletonBranch& b, int side, double probe_px) {
  const auto n = static_cast<long>(b.pixels.size());
  const long k = std::min<long>(n - 1, static_cast<long>(std::ceil(probe_px)));
  const cv::Point2d from = side == 0 ? cv::Point2d(b.pixels.front()) : cv::Point2d(b.pixels.back());
  const cv::Point2d to = side == 0 ? cv::Point2d(b.pixels[static_cast<size_t>(k)])
                                   : cv::Point2d(b.pixels[static_cast<size_t>(n - 1 - k)]);
  const cv::Point2d d = to - from;
  const double len = std::hypot(d.x, d.y);
  return len > 0 ? d / len : cv::Point2d(0, 0);
}

}  // namespace

double stroke_length(const PixelStroke& stroke) {
  double l = 0.0;
  for (size_t i = 1; i < stroke.size(); ++i) l += cv::norm(stroke[i] - stroke[i - 1]);
  return l;
}

std::vector<PixelStroke> strokes_from_graph(const SkeletonGraph& g, const StrokeOptions& options) {
  const size_t nb = g.branches.size();
  // link[b][side]: the branch end this end continues into at its node, if any.
  std::vector<std::array<End, 2>> link(nb);
  std::vector<std::vector<End>> ends_at(g.nodes.size());
  for (size_t b = 0; b < nb; ++b) {
    const SkeletonBranch& br = g.branches[b];
    if (br.closed()) continue;
    ends_at[static_cast<size_t>(br.from_node)].push_back({static_cast<int>(b), 0});
    ends_at[static_cast<size_t>(br.to_node)].push_back({static_cast<int>(b), 1});
  }
  const double min_cos = -std::cos(options.max_join_turn_deg * std::numbers::pi / 180.0);
  for (const std::vector<End>& ends : ends_at) {
    if (ends.size() < 2) continue;
    std::vector<cv::Point2d> dir;
    for (const End& e : ends) {
      dir.push_back(direction_leaving(g.branches[static_cast<size_t>(e.branch)], e.side,
                                      options.direction_probe_px));
    }
    // Greedy pairing, straightest continuation first (outgoing directions most opposite).
    std::vector<bool> used(ends.size(), false);
    for (size_t round = 0; round < ends.size() / 2; ++round) {
      double best = min_cos;
      size_t bi = 0, bj = 0;
      bool found = false;
      for (size_t i = 0; i < ends.size(); ++i) {
        for (size_t j = i + 1; j < ends.size(); ++j) {
          if (used[i] || used[j]) continue;
          const double c = dir[i].dot(dir[j]);
          // A loop's two ends at the same node are also a valid continuation.
          if (c <= best) {
            best = c;
            bi = i;
            bj = j;
            found = true;
          }
        }
      }
      if (!found) break;
      used[bi] = used[bj] = true;
      link[static_cast<size_t>(ends[bi].branch)][static_cast<size_t>(ends[bi].side)] = ends[bj];
      link[static_cast<size_t>(ends[bj].branch)][static_cast<size_t>(ends[bj].side)] = ends[bi];
    }
  }
  // Walk the chains: from every end without a link first (open strokes), then the cycles.
  std::vector<bool> taken(nb, false);
  std::vector<PixelStroke> strokes;
  const auto walk = [&](End start) {
    PixelStroke s;
    End at = start;
    // Each step takes one branch not taken before: bounded by the branch count.
    for (size_t guard = 0; guard <= nb && at.branch >= 0 && !taken[static_cast<size_t>(at.branch)];
         ++guard) {
      const auto b = static_cast<size_t>(at.branch);
      taken[b] = true;
      std::vector<cv::Point> px = g.branches[b].pixels;
      if (at.side == 1) std::reverse(px.begin(), px.end());
      for (size_t i = s.empty() ? 0 : 1; i < px.size(); ++i) s.emplace_back(px[i]);
      at = link[b][static_cast<size_t>(1 - at.side)];
    }
    if (s.size() >= 2) strokes.push_back(std::move(s));
  };
  for (size_t b = 0; b < nb; ++b) {
    if (g.branches[b].closed() || taken[b]) continue;
    for (int side = 0; side < 2; ++side) {
      if (link[b][static_cast<size_t>(side)].branch < 0 && !taken[b])
        walk({static_cast<int>(b), side});
    }
  }
  for (size_t b = 0; b < nb; ++b) {
    if (!taken[b]) walk({static_cast<int>(b), 0});  // closed loops and cycles of links
  }
  return strokes;
}

std::vector<PixelStroke> smooth_strokes(const std::vector<PixelStroke>& strokes, int half_window) {
  std::vector<PixelStroke> out;
  out.reserve(strokes.size());
  for (const PixelStroke& s : strokes) {
    const bool closed = s.size() > 3 && cv::norm(s.front() - s.back()) < 1e-9;
    const long n = static_cast<long>(closed ? s.size() - 1 : s.size());
    PixelStroke p(s.size());
    for (long i = 0; i < n; ++i) {
      // Open strokes: the window shrinks near an end so the end itself stays where it is.
      const long k = closed ? half_window : std::min<long>({half_window, i, n - 1 - i});
      cv::Point2d sum(0, 0);
      for (long j = i - k; j <= i + k; ++j) sum += s[static_cast<size_t>(((j % n) + n) % n)];
      p[static_cast<size_t>(i)] = sum / static_cast<double>(2 * k + 1);
    }
    if (closed) p.back() = p.front();
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<PixelStroke> simplify_strokes(const std::vector<PixelStroke>& strokes,
                                          double tolerance_px) {
  std::vector<PixelStroke> out;
  out.reserve(strokes.size());
  for (const PixelStroke& s : strokes) {
    std::vector<cv::Point2f> in(s.begin(), s.end()), simple;
    const bool closed = s.size() > 2 && cv::norm(s.front() - s.back()) < 1e-9;
    if (closed) in.pop_back();
    cv::approxPolyDP(in, simple, tolerance_px, closed);
    PixelStroke p(simple.begin(), simple.end());
    if (closed && !p.empty()) {
      // approxPolyDP may start a closed curve anywhere on it; start and end where we began.
      const auto start = std::min_element(p.begin(), p.end(), [&](const auto& a, const auto& b) {
        return cv::norm(a - cv::Point2d(in.front())) < cv::norm(b - cv::Point2d(in.front()));
      });
      std::rotate(p.begin(), start, p.end());
      p.push_back(p.front());
    }
    if (p.size() < 2) p = {s.front(), s.back()};
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace testbed::drawing
