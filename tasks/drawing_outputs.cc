#include "tasks/drawing_outputs.h"

#include "drawing/chamfer.h"
#include "drawing/stroke_svg.h"
#include "outputs/paper_image.h"

namespace testbed::tasks {

namespace {
constexpr double kSampleStep_m = 0.05e-3;     // both curves sampled every 0.05 mm
constexpr double kCoverageRadius_m = 0.5e-3;  // "skeleton within 0.5 mm of ink"
}  // namespace

nlohmann::json make_drawing_json(const ImageTarget& target,
                                 const std::vector<outputs::Stroke>& ink_on_paper,
                                 const std::vector<PhaseRecord>& phases) {
  const drawing::DrawingPlan& d = target.drawing;
  const auto mm = [](double m) { return m * 1e3; };
  nlohmann::json j = {
      {"image", target.image_file.string()},
      {"image_px", {d.placement.image_px.width, d.placement.image_px.height}},
      {"size_on_paper_mm", {mm(d.placement.width_m), mm(d.placement.height_m())}},
      {"strokes", d.strokes.size()},
      {"pen_down_chains", target.pen_down_chains},
      {"spurs_removed", d.spurs_removed},
      {"pen_down_mm", mm(d.pen_down_m)},
      {"pen_up_mm",
       {{"input", mm(d.input_order.pen_up_m)},
        {"greedy", mm(d.greedy.pen_up_m)},
        {"final", mm(d.final_order.pen_up_m)}}},
      {"pen_lifts",
       {{"input", d.input_order.pen_lifts},
        {"greedy", d.greedy.pen_lifts},
        {"final", d.final_order.pen_lifts}}},
      {"path_time_s",
       {{"input", target.path_s_input},
        {"greedy", target.path_s_greedy},
        {"final", target.path_s_final}}},
      {"tour",
       {{"passes", d.improve.passes},
        {"two_opt_moves", d.improve.two_opt_moves},
        {"or_opt_moves", d.improve.or_opt_moves},
        {"converged", d.improve.converged},
        {"hit_time_limit", d.improve.hit_time_limit}}},
      {"planning_s", d.planning_s},
  };
  for (const PhaseRecord& p : phases) {
    if (p.name == "draw_image") j["drawing_time_s"] = p.t_end_s - p.t_start_s;
  }
  std::vector<drawing::PaperStroke> ink(ink_on_paper.begin(), ink_on_paper.end());
  if (ink.empty()) {
    j["fidelity"] = {{"error", "no ink on the paper"}};
    return j;
  }
  const drawing::ChamferResult c =
      drawing::chamfer_distance(ink, d.target, kSampleStep_m, kCoverageRadius_m);
  j["fidelity"] = {{"chamfer_mean_mm", mm(c.mean_m)},
                   {"chamfer_p95_mm", mm(c.p95_m)},
                   {"chamfer_max_mm", mm(c.max_m)},
                   {"ink_to_skeleton_mean_mm", mm(c.ink_to_target_mean_m)},
                   {"skeleton_to_ink_mean_mm", mm(c.target_to_ink_mean_m)},
                   {"skeleton_within_0_5mm_percent", 100.0 * c.target_covered_fraction},
                   {"samples_ink", c.ink_samples},
                   {"samples_skeleton", c.target_samples}};
  return j;
}

void write_drawing_files(const std::filesystem::path& out_dir, const ImageTarget& target,
                         const outputs::PaperGeometry& paper, double pen_width_m) {
  drawing::write_strokes_svg(out_dir / "strokes.svg", target.drawing.drawn,
                             {paper.width_m, paper.height_m}, pen_width_m);
  // The picture as the planner saw it: black ink on white, whatever the file's colours.
  cv::Mat shown;
  cv::bitwise_not(target.drawing.ink_mask, shown);
  outputs::write_png(out_dir / "image.png", shown);
}

}  // namespace testbed::tasks
