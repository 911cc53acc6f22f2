#include "drawing/drawing_plan.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "drawing/pen_joins.h"
#include "drawing/skeleton_graph.h"

namespace testbed::drawing {

namespace {

std::vector<StrokeEnds> ends_of(const std::vector<PaperStroke>& strokes) {
  std::vector<StrokeEnds> e;
  e.reserve(strokes.size());
  for (const PaperStroke& s : strokes) e.push_back({s.front(), s.back()});
  return e;
}

OrderCost cost_of(const DrawingPlan& plan, const std::vector<StrokeEnds>& ends, const Tour& tour,
                  const Eigen::Vector2d& from, const DrawingOptions& options) {
  OrderCost c;
  const std::vector<bool> down =
      pen_stays_down(plan.strokes, tour, plan.ink_mask, plan.placement, options.join_cutoff_m);
  Eigen::Vector2d at = from;
  for (size_t k = 0; k < tour.size(); ++k) {
    const StrokeEnds& e = ends[static_cast<size_t>(tour[k].stroke)];
    const Eigen::Vector2d& head = tour[k].reversed ? e.end : e.start;
    if (!down[k]) {
      c.pen_up_m += (head - at).norm();
      ++c.pen_lifts;
    }
    at = tour[k].reversed ? e.start : e.end;
  }
  return c;
}

}  // namespace

DrawingPlan plan_drawing(const cv::Mat& grey, const DrawingOptions& options,
                         const Eigen::Vector2d& sheet_m, const Eigen::Vector2d& start_on_paper_m) {
  const auto t0 = std::chrono::steady_clock::now();
  DrawingPlan plan;
  plan.placement = {grey.size(), options.width_m, options.center_on_paper_m};
  check_on_sheet(plan.placement, sheet_m);
  const double m_per_px = plan.placement.metres_per_px();

  BinarizeOptions b;
  b.threshold = options.threshold;
  b.invert = options.invert;
  b.min_speck_area_px =
      static_cast<int>(std::lround(options.min_speck_area_m2 / (m_per_px * m_per_px)));
  plan.ink_mask = binarize(grey, b);

  SkeletonGraph graph = build_skeleton_graph(skeletonize(plan.ink_mask, options.thinning));
  plan.spurs_removed = prune_spurs(graph, options.spur_length_m / m_per_px).spurs_removed;
  plan.skeleton = rasterize(graph, grey.size());
  for (const SkeletonBranch& br : graph.branches) {
    PaperStroke t;
    for (const cv::Point& p : br.pixels) t.push_back(plan.placement.to_paper(cv::Point2d(p)));
    plan.target.push_back(std::move(t));
  }

  StrokeOptions so;
  so.max_join_turn_deg = options.max_join_turn_deg;
  const std::vector<PixelStroke> pixel_strokes =
      simplify_strokes(smooth_strokes(strokes_from_graph(graph, so), options.smooth_half_window_px),
                       options.simplify_tolerance_m / m_per_px);
  plan.strokes = place_on_paper(pixel_strokes, plan.placement);
  if (plan.strokes.empty()) {
    throw std::invalid_argument("no strokes are left after skeleton and spur pruning");
  }
  for (const PaperStroke& s : plan.strokes) {
    for (size_t i = 1; i < s.size(); ++i) plan.pen_down_m += (s[i] - s[i - 1]).norm();
  }

  const std::vector<StrokeEnds> ends = ends_of(plan.strokes);
  const Tour input = input_order_tour(static_cast<int>(plan.strokes.size()));
  // A gap costs its length, plus a lift where the pen cannot stay down (short and on ink).
  const GapCost cost = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double d = (b - a).norm();
    if (options.lift_cost_m <= 0.0) return d;
    const bool inked =
        d < options.join_cutoff_m && join_on_ink(a, b, plan.ink_mask, plan.placement);
    return inked ? d : d + options.lift_cost_m;
  };
  // The baseline: plain nearest neighbour by distance, as the name says.
  const Tour greedy = greedy_tour(ends, start_on_paper_m);
  plan.tour = greedy;
  plan.tour_input = input;
  plan.tour_greedy = greedy;
  plan.improve = improve_tour(ends, start_on_paper_m, plan.tour, options.tour, cost);
  plan.input_order = cost_of(plan, ends, input, start_on_paper_m, options);
  plan.greedy = cost_of(plan, ends, greedy, start_on_paper_m, options);
  plan.final_order = cost_of(plan, ends, plan.tour, start_on_paper_m, options);
  plan.pen_stays_down =
      pen_stays_down(plan.strokes, plan.tour, plan.ink_mask, plan.placement, options.join_cutoff_m);
  for (const OrientedStroke& o : plan.tour) {
    PaperStroke s = plan.strokes[static_cast<size_t>(o.stroke)];
    if (o.reversed) std::reverse(s.begin(), s.end());
    plan.drawn.push_back(std::move(s));
  }
  plan.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return plan;
}

}  // namespace testbed::drawing
