#include "tasks/pose_task_metrics.h"

#include <cmath>

namespace testbed::tasks {

nlohmann::json tracking_json(const RunMetrics& run) {
  return {{"path_position_error_max_mm", run.path_position_error_max_m * 1e3},
          {"path_rotation_error_max_deg", run.path_rotation_error_max_rad * 180.0 / M_PI},
          {"final_position_error_cm", run.path_final_position_error_m * 1e2},
          {"draw_tip_error_max_mm", run.draw_tracking_error_max_m * 1e3},
          {"draw_tip_error_rms_mm", run.draw_tracking_error_rms_m * 1e3},
          {"draw_samples", run.draw_samples}};
}

nlohmann::json force_json(const RunMetrics& run) {
  return {{"tool_force_max_N", run.tool_force_max_N},
          {"tool_force_mean_drawing_N", run.tool_force_mean_drawing_N}};
}

nlohmann::json ink_json(const InkMetrics& ink) {
  return {{"strokes", ink.strokes},
          {"samples", ink.samples},
          {"single_sample_dropouts", ink.single_sample_dropouts},
          {"length_mm", ink.length_m * 1e3},
          {"extent_x_mm", ink.extent_x_m * 1e3},
          {"extent_y_mm", ink.extent_y_m * 1e3},
          {"center_on_paper_mm", {ink.center_x_m * 1e3, ink.center_y_m * 1e3}},
          {"force_mean_N", ink.force_mean_N},
          {"force_max_N", ink.force_max_N},
          {"z_mean_base_mm", ink.z_mean_base_m * 1e3}};
}

nlohmann::json square_json(double commanded_side_m, const InkMetrics& ink) {
  // Measured on the tip centre line (the ink samples), so the pen width is not included.
  const double side_mm = commanded_side_m * 1e3;
  return {{"commanded_side_mm", side_mm},
          {"side_x_mm", ink.extent_x_m * 1e3},
          {"side_y_mm", ink.extent_y_m * 1e3},
          {"side_x_error_mm", ink.extent_x_m * 1e3 - side_mm},
          {"side_y_error_mm", ink.extent_y_m * 1e3 - side_mm},
          {"perimeter_mm", ink.length_m * 1e3},
          {"perimeter_error_mm", ink.length_m * 1e3 - 4 * side_mm}};
}

nlohmann::json lines_json(const TwoLinesMetrics& m, const LinesTarget& target) {
  const auto mm = [](double m_value) { return m_value * 1e3; };
  return {{"strokes", m.strokes},
          {"target_length_mm", mm(target.length_m)},
          {"target_spacing_mm", mm(target.spacing_m)},
          {"line1_length_mm", mm(m.line1.length_m)},
          {"line2_length_mm", mm(m.line2.length_m)},
          {"spacing_mm", mm(m.spacing_m)},
          {"angle_deg", m.angle_deg},
          {"line1_straightness_mm", mm(m.line1.straightness_m)},
          {"line2_straightness_mm", mm(m.line2.straightness_m)},
          {"start_point_error_mm", mm(m.start_error_m)},
          {"end_point_error_mm", mm(m.end_error_m)},
          {"taught_start_on_paper_mm", {mm(target.taught_start.x()), mm(target.taught_start.y())}},
          {"taught_end_on_paper_mm", {mm(target.taught_end.x()), mm(target.taught_end.y())}}};
}

}  // namespace testbed::tasks
