#pragma once
// Stage 6: the order the strokes are drawn in. A tour is an open path over every stroke, each
// drawn forward or reversed, from the pen's start point; its cost is the pen-up travel (the
// straight gaps from one stroke's end to the next one's start). Greedy nearest neighbour, then
// 2-opt (reverse a run of the tour, flipping its strokes) and Or-opt (move a chain of 1-3
// strokes elsewhere, either way round) until no move gains.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace testbed::drawing {

struct StrokeEnds {
  Eigen::Vector2d start, end;  // paper frame, m
};

struct OrientedStroke {
  int stroke = 0;
  bool reversed = false;
};
using Tour = std::vector<OrientedStroke>;

// What a gap between two strokes costs the tour (symmetric in its ends). Empty: its length.
// A drawing adds the time of a pen lift, as a length, to gaps the pen cannot cross inked.
using GapCost = std::function<double(const Eigen::Vector2d& from, const Eigen::Vector2d& to)>;

// Pen-up travel of a tour starting at `from` (m).
double pen_up_length(const std::vector<StrokeEnds>& ends, const Tour& tour,
                     const Eigen::Vector2d& from);

// The strokes as found, each forward.
Tour input_order_tour(int stroke_count);

// Nearest stroke end next, from `from`.
Tour greedy_tour(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from,
                 const GapCost& cost = {});

struct TourImproveOptions {
  // Safety net: a tour normally converges long before. Hitting it makes the result depend on
  // the machine's speed (a run is then no longer bit-reproducible); the stats say so.
  double time_limit_s = 5.0;
  int max_passes = 10000;
};

struct TourImproveStats {
  int passes = 0;
  int two_opt_moves = 0;
  int or_opt_moves = 0;
  bool converged = false;  // a full pass found no gain
  bool hit_time_limit = false;
};

TourImproveStats improve_tour(const std::vector<StrokeEnds>& ends, const Eigen::Vector2d& from,
                              Tour& tour, const TourImproveOptions& options,
                              const GapCost& cost = {});

}  // namespace testbed::drawing
