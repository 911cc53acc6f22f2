#pragma once
// A task as a sequence of phases: joint-space moves, Cartesian tool paths, holds. Built from
// the scenario before anything moves, so bad geometry is an error before motion.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/cartesian_path.h"
#include "kinematics/robots.h"
#include "scenario/scenario.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

struct Phase {
  enum class Kind { joint_move, tool_path, hold };
  std::string name;
  Kind kind = Kind::hold;
  Eigen::VectorXd q_goal_rad;                        // joint_move
  std::vector<controllers::PathWaypoint> waypoints;  // tool_path (waypoints[0] = start)
  double hold_s = 0.0;                               // hold
  // tool_path: how its moves are timed; `{}` so a phase written as a brace list may leave it out.
  controllers::PathLimits path_limits{};
};

// What the lines task aimed for, to measure the ink against (paper frame, m).
struct LinesTarget {
  Eigen::Vector2d taught_start, taught_end;
  double length_m = 0.0, spacing_m = 0.0;
};

struct ImageTarget;  // tasks/image_plan.h

struct MotionPlan {
  std::vector<Phase> phases;
  std::optional<LinesTarget> lines;
  std::shared_ptr<const ImageTarget> image;  // draw_image: the plan and what to measure against
  double expected_duration_s = 0.0;          // for progress display; the run may take a bit longer
};

// The square of the demo: home, down onto the paper, four sides, up, home.
MotionPlan plan_draw_square(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                            const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad);

// Move home and hold there.
MotionPlan plan_hold(const scenario::Scenario& s, const Eigen::VectorXd& home_q_rad);

// Seed 1: two parallel lines from the taught points (section 3.3): home, the 8 points (4 line
// ends on the paper, 4 lift-off points above them), home.
MotionPlan plan_parallel_lines(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                               const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad);

// Lifts the pen straight up by lift_m from where the teaching left it, before the plan's moves
// (the arm was moved by hand: a joint move from there could drag the pen over the paper).
void prepend_lift(MotionPlan& plan, const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                  const Eigen::VectorXd& q_now_rad, double lift_m, double speed_m_s);

// Pose of the paper frame (origin at the sheet's centre, z up) in the base frame.
Eigen::Isometry3d paper_pose_base(const scenario::PaperConfig& paper);

// Pen perpendicular to the paper (tool z straight down), keeping the heading of a given pose so
// the wrist does not spin on the way down.
Eigen::Matrix3d pen_down_orientation(const Eigen::Matrix3d& R_base_tool_home);

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p);

}  // namespace testbed::tasks
