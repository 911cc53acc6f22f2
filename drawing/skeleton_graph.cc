#include "drawing/skeleton_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "drawing/skeleton.h"

namespace testbed::drawing {

namespace {

const std::array<cv::Point, 8> kNeighbours = {cv::Point{1, 0},  cv::Point{1, 1},  cv::Point{0, 1},
                                              cv::Point{-1, 1}, cv::Point{-1, 0}, cv::Point{-1, -1},
                                              cv::Point{0, -1}, cv::Point{1, -1}};

bool on(const cv::Mat& m, cv::Point p) {
  return p.x >= 0 && p.y >= 0 && p.x < m.cols && p.y < m.rows && m.at<unsigned char>(p) != 0;
}

// The pixels in a branch list run from one end to the other; orient one to end at `node`.
std::vector<cv::Point> ending_at(const SkeletonBranch& b, int node) {
  std::vector<cv::Point> p = b.pixels;
  if (b.to_node != node) std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace

double SkeletonBranch::length_px() const {
  double l = 0.0;
  for (size_t i = 1; i < pixels.size(); ++i) l += cv::norm(pixels[i] - pixels[i - 1]);
  return l;
}

int SkeletonGraph::degree(int node) const {
  int d = 0;
  for (const SkeletonBranch& b : branches) d += (b.from_node == node) + (b.to_node == node);
  return d;
}

SkeletonGraph build_skeleton_graph(const cv::Mat& skeleton) {
  SkeletonGraph g;
  // node_of: node id of each node pixel, -1 for line pixels, -2 for background.
  cv::Mat node_of(skeleton.size(), CV_32S, cv::Scalar(-2));
  std::vector<cv::Point> node_pixels;
  for (int r = 0; r < skeleton.rows; ++r) {
    for (int c = 0; c < skeleton.cols; ++c) {
      if (skeleton.at<unsigned char>(r, c) == 0) continue;
      const int n = skeleton_neighbours(skeleton, r, c);
      node_of.at<int>(r, c) = -1;
      if (n != 2) node_pixels.emplace_back(c, r);
    }
  }
  // Touching node pixels (a junction spread over 2-4 pixels) form one node.
  for (const cv::Point& seed : node_pixels) {
    if (node_of.at<int>(seed) >= 0) continue;
    const int id = static_cast<int>(g.nodes.size());
    SkeletonNode node;
    std::vector<cv::Point> stack = {seed};
    node_of.at<int>(seed) = id;
    while (!stack.empty()) {
      const cv::Point p = stack.back();
      stack.pop_back();
      node.pixels.push_back(p);
      const bool p_is_junction = skeleton_neighbours(skeleton, p.y, p.x) >= 3;
      for (const cv::Point& d : kNeighbours) {
        const cv::Point q = p + d;
        if (!on(skeleton, q) || node_of.at<int>(q) != -1) continue;
        const int nq = skeleton_neighbours(skeleton, q.y, q.x);
        // Only junction pixels merge (two end points side by side stay two nodes).
        if (nq >= 3 && p_is_junction) {
          node_of.at<int>(q) = id;
          stack.push_back(q);
        }
      }
    }
    cv::Point2d sum(0, 0);
    for (const cv::Point& p : node.pixels) sum += cv::Point2d(p);
    node.center_px = sum / static_cast<double>(node.pixels.size());
    g.nodes.push_back(std::move(node));
  }
  // Branches: walk from every node pixel along each neighbour through line pixels.
  cv::Mat visited = cv::Mat::zeros(skeleton.size(), CV_8U);
  std::map<std::pair<int, int>, int> direct_links;  // node-node adjacencies already taken
  for (int id = 0; id < static_cast<int>(g.nodes.size()); ++id) {
    for (const cv::Point& start : g.nodes[static_cast<size_t>(id)].pixels) {
      for (const cv::Point& d : kNeighbours) {
        const cv::Point first = start + d;
        if (!on(skeleton, first)) continue;
        const int first_node = node_of.at<int>(first);
        if (first_node == id) continue;
        if (first_node >= 0) {
          // Two nodes touching: a branch of two pixels, taken once per pixel pair.
          const auto key = std::make_pair(std::min(id, first_node), std::max(id, first_node));
          if (direct_links.count(key) != 0) continue;
          direct_links[key] = 1;
          g.branches.push_back({id, first_node, {start, first}});
          continue;
        }
        if (visited.at<unsigned char>(first) != 0) continue;
        SkeletonBranch b;
        b.from_node = id;
        b.pixels = {start, first};
        visited.at<unsigned char>(first) = 1;
        cv::Point prev = start, cur = first;
        // A chain visits each line pixel once: bounded by the pixel count.
        for (int guard = skeleton.rows * skeleton.cols; guard > 0; --guard) {
          cv::Point next(-1, -1);
          int next_node = -1;
          for (const cv::Point& e : kNeighbours) {
            const cv::Point q = cur + e;
            if (!on(skeleton, q) || q == prev) continue;
            const int qn = node_of.at<int>(q);
            if (qn >= 0) {
              // Reaching a node ends the chain (a node pixel next to the start counts too,
              // unless it is the start itself).
              if (!(qn == id && q == start && b.pixels.size() <= 2)) {
                next = q;
                next_node = qn;
              }
              break;
            }
            if (visited.at<unsigned char>(q) == 0) next = q;
          }
          if (next.x < 0) break;  // a dead end without a node: cannot happen on a clean skeleton
          b.pixels.push_back(next);
          if (next_node >= 0) {
            b.to_node = next_node;
            break;
          }
          visited.at<unsigned char>(next) = 1;
          prev = cur;
          cur = next;
        }
        if (b.to_node < 0) b.to_node = b.from_node;  // ran out: treat as a loop at its node
        g.branches.push_back(std::move(b));
      }
    }
  }
  // Closed loops without any node: what is left of the line pixels.
  for (int r = 0; r < skeleton.rows; ++r) {
    for (int c = 0; c < skeleton.cols; ++c) {
      if (node_of.at<int>(r, c) != -1 || visited.at<unsigned char>(r, c) != 0) continue;
      SkeletonBranch loop;
      cv::Point cur(c, r);
      visited.at<unsigned char>(cur) = 1;
      loop.pixels.push_back(cur);
      for (int guard = skeleton.rows * skeleton.cols; guard > 0; --guard) {
        cv::Point next(-1, -1);
        for (const cv::Point& e : kNeighbours) {
          const cv::Point q = cur + e;
          if (on(skeleton, q) && visited.at<unsigned char>(q) == 0 && node_of.at<int>(q) == -1) {
            next = q;
            break;
          }
        }
        if (next.x < 0) break;
        visited.at<unsigned char>(next) = 1;
        loop.pixels.push_back(next);
        cur = next;
      }
      loop.pixels.push_back(loop.pixels.front());  // close it
      g.branches.push_back(std::move(loop));
    }
  }
  return g;
}

PruneStats prune_spurs(SkeletonGraph& g, double min_length_px) {
  PruneStats stats;
  // Each round removes at least one branch or stops: bounded by the branch count.
  for (size_t round = 0; round <= g.branches.size() + 1; ++round) {
    std::vector<int> degree(g.nodes.size(), 0);
    for (const SkeletonBranch& b : g.branches) {
      if (b.from_node >= 0) ++degree[static_cast<size_t>(b.from_node)];
      if (b.to_node >= 0) ++degree[static_cast<size_t>(b.to_node)];
    }
    std::vector<SkeletonBranch> kept;
    bool removed = false;
    for (SkeletonBranch& b : g.branches) {
      if (!b.closed() && b.from_node != b.to_node && b.length_px() < min_length_px) {
        const int da = degree[static_cast<size_t>(b.from_node)];
        const int db = degree[static_cast<size_t>(b.to_node)];
        if ((da == 1 && db >= 3) || (db == 1 && da >= 3)) {
          // Its junction loses one branch; do not take a second spur of the same junction in
          // this round if that would leave it a plain line point (it is rejoined below).
          --degree[static_cast<size_t>(da == 1 ? b.to_node : b.from_node)];
          ++stats.spurs_removed;
          removed = true;
          continue;
        }
      }
      kept.push_back(std::move(b));
    }
    g.branches = std::move(kept);
    if (!removed) break;
  }
  // Join the two branches at every node of degree 2 (a junction that lost its spur).
  for (int node = 0; node < static_cast<int>(g.nodes.size()); ++node) {
    std::vector<size_t> at;
    for (size_t i = 0; i < g.branches.size(); ++i) {
      const SkeletonBranch& b = g.branches[i];
      if (b.from_node == node) at.push_back(i);
      if (b.to_node == node) at.push_back(i);
    }
    if (at.size() != 2) continue;
    if (at[0] == at[1]) {
      // A loop through this node only: it becomes a closed loop.
      g.branches[at[0]].from_node = g.branches[at[0]].to_node = -1;
      ++stats.branches_joined;
      continue;
    }
    SkeletonBranch& a = g.branches[at[0]];
    const SkeletonBranch& b = g.branches[at[1]];
    std::vector<cv::Point> joined = ending_at(a, node);
    std::vector<cv::Point> rest = ending_at(b, node);
    std::reverse(rest.begin(), rest.end());  // now starts at the node
    joined.insert(joined.end(), rest.begin() + 1, rest.end());
    const int a_far = a.to_node == node ? a.from_node : a.to_node;
    const int b_far = b.from_node == node ? b.to_node : b.from_node;
    a.pixels = std::move(joined);
    a.from_node = a_far;
    a.to_node = b_far;
    g.branches.erase(g.branches.begin() + static_cast<long>(at[1]));
    ++stats.branches_joined;
  }
  return stats;
}

cv::Mat rasterize(const SkeletonGraph& graph, cv::Size size) {
  cv::Mat m = cv::Mat::zeros(size, CV_8U);
  for (const SkeletonBranch& b : graph.branches) {
    for (const cv::Point& p : b.pixels) m.at<unsigned char>(p) = 255;
  }
  return m;
}

}  // namespace testbed::drawing
