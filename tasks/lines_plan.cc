// Seed 1's parallel-lines task as a motion plan (section 3.3).
#include <fmt/format.h>

#include <stdexcept>

#include "kinematics/ur5_ik.h"
#include "tasks/motion_plan.h"
#include "tasks/parallel_lines.h"

namespace testbed::tasks {

namespace {

// A taught configuration as a point on the paper: its pen tip projected onto the sheet.
Eigen::Vector2d taught_point(const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                             const Eigen::Isometry3d& X_base_paper, const std::vector<double>& q) {
  const Eigen::VectorXd q_rad = Eigen::Map<const Eigen::VectorXd>(q.data(), 6);
  const Eigen::Vector3d p_base = robot.chain.tool_pose(q_rad, tool.X_tool0_tip).translation();
  return (X_base_paper.inverse() * p_base).head<2>();
}

void check_on_paper(const scenario::Scenario& s, const char* what, const Eigen::Vector2d& p) {
  if (std::abs(p.x()) > s.paper.size_m[0] / 2 || std::abs(p.y()) > s.paper.size_m[1] / 2) {
    throw std::invalid_argument(
        fmt::format("lines: {} ({:.1f}, {:.1f}) mm lies off the paper ({:.0f} x {:.0f} mm)", what,
                    p.x() * 1e3, p.y() * 1e3, s.paper.size_m[0] * 1e3, s.paper.size_m[1] * 1e3));
  }
}

}  // namespace

MotionPlan plan_parallel_lines(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                               const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad) {
  const scenario::LinesConfig& cfg = s.task.lines;
  const Eigen::Isometry3d X_base_paper = paper_pose_base(s.paper);
  Eigen::Vector2d start(cfg.start_on_paper_m[0], cfg.start_on_paper_m[1]);
  Eigen::Vector2d end(cfg.end_on_paper_m[0], cfg.end_on_paper_m[1]);
  if (!cfg.start_q_rad.empty()) {
    start = taught_point(robot, tool, X_base_paper, cfg.start_q_rad);
    end = taught_point(robot, tool, X_base_paper, cfg.end_q_rad);
  }
  const ParallelLines lines = parallel_lines(start, end, cfg.length_m, cfg.spacing_m);
  const std::pair<const char*, Eigen::Vector2d> ends[] = {{"the start point", lines.p1},
                                                          {"the end of line 1", lines.p2},
                                                          {"the start of line 2", lines.p3},
                                                          {"the end point", lines.p4}};
  for (const auto& [what, p] : ends) check_on_paper(s, what, p);

  const Eigen::Isometry3d X_base_home = robot.chain.tool_pose(home_q_rad, tool.X_tool0_tip);
  const Eigen::Matrix3d R_down = pen_down_orientation(X_base_home.linear());
  const auto on_paper = [&](const Eigen::Vector2d& p, double height_m) {
    return pose(R_down, X_base_paper * Eigen::Vector3d(p.x(), p.y(), height_m));
  };
  const double press = -cfg.compression_m;

  // Every pen-down and lift-off pose must be reachable with the pen perpendicular to the paper.
  const kinematics::Ur5Ik ik;
  const Eigen::Isometry3d X_tip_tool0 = tool.X_tool0_tip.inverse();
  for (const auto& [what, p] : ends) {
    for (const double h : {press, cfg.lift_m}) {
      const auto result = ik.solve(on_paper(p, h) * X_tip_tool0, home_q_rad);
      if (result.solutions().empty()) {
        throw std::invalid_argument(
            fmt::format("lines: {} ({:.1f}, {:.1f}) mm on the paper is out of the robot's reach",
                        what, p.x() * 1e3, p.y() * 1e3));
      }
    }
  }

  const double draw = cfg.draw_speed_m_s, travel = cfg.travel_speed_m_s;
  std::vector<controllers::PathWaypoint> wp;
  wp.push_back({X_base_home, travel, false});
  wp.push_back({on_paper(lines.p1, cfg.lift_m), travel, false});  // lift-off point above 1
  wp.push_back({on_paper(lines.p1, press), draw, false});         // 1: pen down
  wp.push_back({on_paper(lines.p2, press), draw, true});          // 2: line 1 drawn
  wp.push_back({on_paper(lines.p2, cfg.lift_m), draw, false});    // lift
  wp.push_back({on_paper(lines.p3, cfg.lift_m), travel, false});  // transfer above 3
  wp.push_back({on_paper(lines.p3, press), draw, false});         // 3: pen down
  wp.push_back({on_paper(lines.p4, press), draw, true});          // 4: line 2 drawn
  wp.push_back({on_paper(lines.p4, cfg.lift_m), draw, false});    // lift
  wp.push_back({X_base_home, travel, false});

  MotionPlan plan;
  plan.phases = {{"move_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0},
                 {"draw_lines", Phase::Kind::tool_path, {}, wp, 0.0},
                 {"return_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0},
                 {"settle", Phase::Kind::hold, {}, {}, 0.5}};
  plan.expected_duration_s = controllers::CartesianPath(wp).duration_s() + 0.5;
  plan.lines = LinesTarget{start, end, cfg.length_m, cfg.spacing_m};
  return plan;
}

void prepend_lift(MotionPlan& plan, const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                  const Eigen::VectorXd& q_now_rad, double lift_m, double speed_m_s) {
  const Eigen::Isometry3d X_now = robot.chain.tool_pose(q_now_rad, tool.X_tool0_tip);
  Eigen::Isometry3d X_up = X_now;
  X_up.translation().z() += lift_m;
  Phase lift{"lift",
             Phase::Kind::tool_path,
             {},
             {{X_now, speed_m_s, false}, {X_up, speed_m_s, false}},
             0.0};
  plan.phases.insert(plan.phases.begin(), lift);
  plan.expected_duration_s += controllers::CartesianPath(lift.waypoints).duration_s();
}

}  // namespace testbed::tasks
