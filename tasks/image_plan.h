#pragma once
// Seed 1's extra task as a motion plan: an image file drawn on the paper (drawing/ makes the
// strokes and their order). Pen-down chains at paper height, transfers at lift height, every
// move within the scenario's speed and acceleration limits; the pen stops only at sharp corners.
#include <filesystem>

#include "drawing/drawing_plan.h"
#include "tasks/motion_plan.h"

namespace testbed::tasks {

struct ImageTarget {
  std::filesystem::path image_file;
  drawing::DrawingPlan drawing;
  // Duration of the robot path (s) for the strokes in their input order, the greedy tour and
  // the final tour, from the same path builder the robot runs.
  double path_s_input = 0.0, path_s_greedy = 0.0, path_s_final = 0.0;
  int pen_down_chains = 0;  // pen-down stretches (strokes joined pen-down count once)
};

// image_file: resolved already (scenario-relative paths are the caller's). Throws
// std::invalid_argument for a bad image (see drawing::plan_drawing) and for a drawing off the
// paper or out of the robot's reach.
MotionPlan plan_draw_image(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                           const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad,
                           const std::filesystem::path& image_file);

}  // namespace testbed::tasks
