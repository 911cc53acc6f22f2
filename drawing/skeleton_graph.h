#pragma once
// Stage 3: the skeleton as a graph. Nodes are end points (1 neighbour) and junctions (3+
// neighbours, touching junction pixels are one node); branches are the one-pixel chains
// between them; closed loops have no node. Spur pruning removes short branches that hang off a
// junction into a free end (the seed's spur step) and rejoins what is left at the junction, so
// a real line is never cut into pieces by the spurs it lost.
#include <opencv2/core.hpp>
#include <vector>

namespace testbed::drawing {

struct SkeletonNode {
  std::vector<cv::Point> pixels;  // x = column, y = row
  cv::Point2d center_px;
};

struct SkeletonBranch {
  int from_node = -1, to_node = -1;  // -1 at both ends: a closed loop
  std::vector<cv::Point> pixels;     // in order, from_node's pixel to to_node's pixel
  bool closed() const { return from_node < 0; }
  double length_px() const;
};

struct SkeletonGraph {
  std::vector<SkeletonNode> nodes;
  std::vector<SkeletonBranch> branches;
  // Branches that touch the node (a loop at a node counts twice).
  int degree(int node) const;
};

// skeleton: CV_8U, non-zero on skeleton pixels (from skeletonize()).
SkeletonGraph build_skeleton_graph(const cv::Mat& skeleton);

struct PruneStats {
  int spurs_removed = 0;
  int branches_joined = 0;  // joins at junctions left with two branches
};

// Removes branches shorter than min_length_px that run from a junction to a free end, until
// none is left; then joins the two branches of every node left with exactly two into one.
PruneStats prune_spurs(SkeletonGraph& graph, double min_length_px);

// The graph's pixels as a mask (for the fidelity target and for tests).
cv::Mat rasterize(const SkeletonGraph& graph, cv::Size size);

}  // namespace testbed::drawing
