#pragma once
// The drawing tasks' sections of a scenario (task.square, task.lines, task.image), beside the
// plans that use them. Header-only, the schema's way (scenario/scenario.h aggregates them).
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::tasks {

struct SquareConfig {
  std::vector<double> center_on_paper_m = {0.0, 0.0};  // paper frame, from the paper centre
  double side_m = 0.05;
  double draw_speed_m_s = 0.02;
  double travel_speed_m_s = 0.05;
  double lift_m = 0.01;          // pen-up height above the paper
  double compression_m = 0.002;  // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("center_on_paper_m", center_on_paper_m, scenario::checks::size_is(2));
    v.field("side_m", side_m, scenario::checks::in_range(0.001, 0.2));
    v.field("draw_speed_m_s", draw_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("lift_m", lift_m, scenario::checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, scenario::checks::non_negative());
  }
};

// Seed 1's task: two parallel lines from a taught start point and end point.
struct LinesConfig {
  // Taught points on the paper (paper frame, m): line 1 starts at the start point, line 2 ends
  // at the end point.
  std::vector<double> start_on_paper_m = {-0.06, -0.04};
  std::vector<double> end_on_paper_m = {0.06, 0.04};
  // Or as a teach pendant records them: joint configurations whose pen tip (projected onto the
  // paper) is the point. When given they replace the points above.
  std::vector<double> start_q_rad;
  std::vector<double> end_q_rad;
  // On hardware: freedrive teach mode, the user moves the arm and presses Enter (twice).
  bool teach_in_freedrive = false;
  double length_m = 0.05;
  double spacing_m = 0.10;
  double draw_speed_m_s = 0.02;
  double travel_speed_m_s = 0.05;
  double lift_m = 0.02;          // lift-off points this far above the line ends
  double compression_m = 0.002;  // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("start_on_paper_m", start_on_paper_m, scenario::checks::size_is(2));
    v.field("end_on_paper_m", end_on_paper_m, scenario::checks::size_is(2));
    v.field("start_q_rad", start_q_rad);
    v.field("end_q_rad", end_q_rad);
    v.field("teach_in_freedrive", teach_in_freedrive);
    v.field("length_m", length_m, scenario::checks::in_range(0.001, 0.3));
    v.field("spacing_m", spacing_m, scenario::checks::in_range(0.001, 0.3));
    v.field("draw_speed_m_s", draw_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("lift_m", lift_m, scenario::checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, scenario::checks::non_negative());
  }
};

// Seed 1's extra task (section 6): draw a black-and-white image. Lengths are on the paper.
struct ImageConfig {
  std::string path;       // PNG, JPEG or BMP; absolute, or relative to the scenario file
  double width_m = 0.15;  // the image's width on the paper; its height follows the aspect
  std::vector<double> center_on_paper_m = {0.0, 0.0};  // paper frame, from the sheet's centre
  int threshold = -1;               // grey level below which a pixel is ink; -1: Otsu's threshold
  bool invert = false;              // light lines on a dark ground
  double min_speck_area_mm2 = 0.5;  // ink blobs smaller than this are dirt, not lines
  double max_megapixels = 40.0;     // a larger image (by its header) is refused before decoding
  std::string thinning = "zhang_suen";  // zhang_suen | guo_hall
  double spur_length_mm = 2.0;          // skeleton branches shorter than this into a free end go
  double simplify_tolerance_mm = 0.05;  // Douglas-Peucker on the strokes
  double join_cutoff_mm = 1.5;          // closer strokes may be joined pen-down, if the join is ink
  double max_join_turn_deg = 45.0;      // a line goes on through a junction when it turns less
  double corner_angle_deg = 20.0;       // the pen stops at corners sharper than this
  double tour_time_limit_s = 5.0;       // safety net for the tour search (it converges first)
  double draw_speed_m_s = 0.03;
  double travel_speed_m_s = 0.10;
  double max_acceleration_m_s2 = 1.0;  // of the tool, within the UR5's
  double lift_m = 0.005;               // pen-up height above the paper
  double compression_m = 0.002;        // pen compression while drawing
  template <class V>
  void visit(V& v) {
    v.field("path", path);
    v.field("width_m", width_m, scenario::checks::in_range(0.005, 0.5));
    v.field("center_on_paper_m", center_on_paper_m, scenario::checks::size_is(2));
    v.field("threshold", threshold, scenario::checks::int_in_range(-1, 255));
    v.field("invert", invert);
    v.field("min_speck_area_mm2", min_speck_area_mm2, scenario::checks::non_negative());
    v.field("max_megapixels", max_megapixels, scenario::checks::in_range(0.01, 400.0));
    v.field("thinning", thinning, scenario::checks::one_of({"zhang_suen", "guo_hall"}));
    v.field("spur_length_mm", spur_length_mm, scenario::checks::non_negative());
    v.field("simplify_tolerance_mm", simplify_tolerance_mm, scenario::checks::in_range(0.0, 5.0));
    v.field("join_cutoff_mm", join_cutoff_mm, scenario::checks::non_negative());
    v.field("max_join_turn_deg", max_join_turn_deg, scenario::checks::in_range(0.0, 90.0));
    v.field("corner_angle_deg", corner_angle_deg, scenario::checks::in_range(0.0, 180.0));
    v.field("tour_time_limit_s", tour_time_limit_s, scenario::checks::in_range(0.0, 600.0));
    v.field("draw_speed_m_s", draw_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("travel_speed_m_s", travel_speed_m_s, scenario::checks::in_range(1e-4, 0.5));
    v.field("max_acceleration_m_s2", max_acceleration_m_s2, scenario::checks::in_range(0.01, 15.0));
    v.field("lift_m", lift_m, scenario::checks::in_range(0.001, 0.2));
    v.field("compression_m", compression_m, scenario::checks::non_negative());
  }
};

}  // namespace testbed::tasks
