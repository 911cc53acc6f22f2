#pragma once
// The whole pipeline, image to ordered pen strokes on the paper: binarize, skeleton, spur
// pruning, strokes, simplification, placement, tour, pen joins. Every length is given on the
// paper (metres) and converted to pixels with the placement's scale.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "drawing/image_input.h"
#include "drawing/placement.h"
#include "drawing/skeleton.h"
#include "drawing/stroke_tour.h"
#include "drawing/strokes.h"

namespace testbed::drawing {

struct DrawingOptions {
  double width_m = 0.15;
  Eigen::Vector2d center_on_paper_m{0.0, 0.0};
  int threshold = -1;  // -1: Otsu
  bool invert = false;
  double min_speck_area_m2 = 0.5e-6;
  Thinning thinning = Thinning::kZhangSuen;
  double spur_length_m = 2e-3;
  int smooth_half_window_px = 2;  // smooth_strokes(); 0: the skeleton's pixels as they are
  double simplify_tolerance_m = 0.05e-3;
  double join_cutoff_m = 1.5e-3;
  double max_join_turn_deg = 45.0;
  // What a pen lift (up and down again) costs the tour, as pen-up travel of the same time: the
  // tour then prefers gaps the pen crosses inked. 0: the tour minimises pen-up travel alone.
  double lift_cost_m = 0.0;
  TourImproveOptions tour;
};

struct OrderCost {
  double pen_up_m = 0.0;
  int pen_lifts = 0;
};

struct DrawingPlan {
  ImagePlacement placement;
  cv::Mat ink_mask;  // 255 = ink, image pixels
  cv::Mat skeleton;  // the pruned skeleton, image pixels
  // The target to measure the ink against: the pruned skeleton's branches on the paper.
  std::vector<PaperStroke> target;
  std::vector<PaperStroke> strokes;  // simplified, paper frame, in the order found
  Tour tour;                         // the drawing order (final)
  Tour tour_input, tour_greedy;      // the orders it is compared with
  std::vector<bool> pen_stays_down;  // per tour entry: joined to the one before, pen down
  std::vector<PaperStroke> drawn;    // the strokes in tour order and direction
  OrderCost input_order, greedy, final_order;
  TourImproveStats improve;
  int spurs_removed = 0;
  double pen_down_m = 0.0;
  double planning_s = 0.0;  // wall time of this function
};

// start_on_paper_m: where the pen starts (above the paper), for the first pen-up move.
// Throws std::invalid_argument for an image with nothing to draw (see binarize; also when no
// stroke is left after pruning) or a placement off the sheet (sheet_m: the sheet's size).
DrawingPlan plan_drawing(const cv::Mat& grey, const DrawingOptions& options,
                         const Eigen::Vector2d& sheet_m, const Eigen::Vector2d& start_on_paper_m);

}  // namespace testbed::drawing
